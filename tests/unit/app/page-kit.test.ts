// The page kit's saving (src/app/page-kit.ts) on a stand-in shell: a change is saved once at the
// next animation frame, or after SAVE_AFTER_MS when no frame comes (a hidden tab runs none),
// whichever is first, the other called off; a change made just before leaving is saved on clean-up.
// The animation frames are run by hand and the timers are Vitest's fake ones: nothing waits.
import { describe, it, expect, vi, beforeEach, afterEach } from 'vitest';
import { definePage, SAVE_AFTER_MS, LIVE_SAVE_MS, type Kit } from '../../../src/app/page-kit.ts';
import type { PageContext } from '../../../src/app/types.ts';
import type { Schema } from '../../../src/formats/params.ts';

const schema = { x: { type: 'number', default: 1 } } satisfies Schema;

/** The pending animation frames; `runFrames` runs them as the browser would at its next frame. */
let frames = new Map<number, FrameRequestCallback>();
let nextFrame = 1;
const runFrames = () => {
  const due = [...frames.values()];
  frames = new Map();
  for (const fn of due) fn(0);
};

async function mounted(query = '') {
  const saves: { query: string; push: boolean }[] = [];
  const cleanups: (() => void)[] = [];
  const abort = new AbortController();
  const ctx: PageContext = {
    query: new URLSearchParams(query),
    setQuery: (q, options) => saves.push({ query: q.toString(), push: !!options?.push }),
    onQueryChange: () => {},
    onCleanup: (fn) => cleanups.push(fn),
    notice: () => () => {},
    clearNotices: () => {},
    signal: abort.signal,
  };
  let kit!: Kit<typeof schema>;
  let draws = 0;
  await definePage(schema, (k) => {
    kit = k;
    k.draw(() => draws++);
  }).mount({} as HTMLElement, ctx);
  const leave = () => {
    abort.abort();
    for (const fn of cleanups) fn();
  };
  return { kit, saves, leave, draws: () => draws };
}

beforeEach(() => {
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
  frames = new Map();
  vi.stubGlobal('requestAnimationFrame', (fn: FrameRequestCallback) => (frames.set(nextFrame, fn), nextFrame++));
  vi.stubGlobal('cancelAnimationFrame', (id: number) => frames.delete(id));
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('the page kit saves a change at the next frame or after SAVE_AFTER_MS, whichever is first', () => {
  it('at the next frame: once for all the changes before it, and the timer then saves nothing more', async () => {
    const { kit, saves, draws } = await mounted();
    const drawn = draws(); // the first picture, at once
    kit.p.x = 2;
    kit.changed();
    kit.p.x = 3;
    kit.changed();
    expect(saves).toEqual([]);
    runFrames();
    expect(saves).toEqual([{ query: 'x=3', push: false }]);
    expect(draws()).toBe(drawn + 1);
    vi.advanceTimersByTime(10 * SAVE_AFTER_MS);
    expect(saves).toHaveLength(1);
  });

  it('without frames (a hidden tab): after SAVE_AFTER_MS, and the late frame does not save again', async () => {
    const { kit, saves, draws } = await mounted();
    const drawn = draws();
    kit.p.x = 5;
    kit.changed();
    vi.advanceTimersByTime(SAVE_AFTER_MS - 1);
    expect(saves).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(saves).toEqual([{ query: 'x=5', push: false }]);
    expect(draws()).toBe(drawn); // the drawing still waits for a frame
    runFrames();
    expect(saves).toHaveLength(1);
    expect(draws()).toBe(drawn + 1);
  });

  it('a change without a redraw saved by the timer calls off its frame', async () => {
    const { kit, saves } = await mounted();
    kit.p.x = 6;
    kit.changed({ redraw: false });
    expect(frames.size).toBe(1);
    vi.advanceTimersByTime(SAVE_AFTER_MS);
    expect(saves).toEqual([{ query: 'x=6', push: false }]);
    expect(frames.size).toBe(0);
  });

  it('a stream of changes without frames is saved every SAVE_AFTER_MS, not put off by each change', async () => {
    const { kit, saves } = await mounted();
    for (let k = 1; k <= 8; k++) {
      kit.p.x = 10 + k;
      kit.changed();
      vi.advanceTimersByTime(SAVE_AFTER_MS / 3);
    }
    // 8 changes 50 ms apart: saved at 150 ms (x = 13) and 300 ms (x = 16), x = 17 and 18 wait
    expect(saves.map((s) => s.query)).toEqual(['x=13', 'x=16']);
    vi.advanceTimersByTime(SAVE_AFTER_MS);
    expect(saves.map((s) => s.query)).toEqual(['x=13', 'x=16', 'x=18']);
  });

  it('push is asked once for the changes saved together, whichever way they are saved', async () => {
    const { kit, saves } = await mounted();
    kit.changed({ push: true });
    kit.changed();
    runFrames();
    kit.changed();
    vi.advanceTimersByTime(SAVE_AFTER_MS);
    kit.changed({ push: true });
    vi.advanceTimersByTime(SAVE_AFTER_MS);
    expect(saves.map((s) => s.push)).toEqual([true, false, true]);
  });

  it('a change just before leaving is saved on clean-up, once; no frame or timer comes after', async () => {
    const { kit, saves, leave, draws } = await mounted();
    const drawn = draws();
    kit.p.x = 7;
    kit.changed();
    leave();
    expect(saves).toEqual([{ query: 'x=7', push: false }]);
    expect(frames.size).toBe(0);
    vi.advanceTimersByTime(10 * SAVE_AFTER_MS);
    runFrames();
    expect(saves).toHaveLength(1);
    expect(draws()).toBe(drawn);
  });

  it('a link with a bad value is rewritten once with the value used instead (the notice names the bad one)', async () => {
    const { kit, saves } = await mounted('x=abc');
    expect(kit.p.x).toBe(1);
    runFrames();
    vi.advanceTimersByTime(10 * SAVE_AFTER_MS);
    expect(saves).toEqual([{ query: 'x=1', push: false }]);
  });

  it('nothing changed: neither a frame nor the timer saves', async () => {
    const { kit, saves, leave } = await mounted();
    kit.redraw();
    runFrames();
    vi.advanceTimersByTime(10 * SAVE_AFTER_MS);
    leave();
    expect(saves).toEqual([]);
  });
});

describe('live changes (a drag, Play) redraw every frame but save at most every LIVE_SAVE_MS and once at the end', () => {
  it('100 live changes, one per 16 ms frame, are drawn 100 times and saved a few times, the last value at the end', async () => {
    const { kit, saves, draws } = await mounted();
    const drawn = draws();
    for (let k = 1; k <= 100; k++) {
      kit.p.x = 100 + k;
      kit.changed({ live: true });
      runFrames();
      vi.advanceTimersByTime(16);
    }
    expect(draws()).toBe(drawn + 100);
    // 1.6 s of dragging: at most one save per LIVE_SAVE_MS (Chromium drops history writes past 200 in 10 s)
    expect(saves.length).toBeGreaterThanOrEqual(1);
    expect(saves.length).toBeLessThanOrEqual(Math.ceil(1600 / LIVE_SAVE_MS));
    kit.changed(); // the drag ends (pointerup) or Play stops: saved at once, at the next frame
    runFrames();
    expect(saves.at(-1)).toEqual({ query: 'x=200', push: false });
    const n = saves.length;
    vi.advanceTimersByTime(10 * LIVE_SAVE_MS);
    runFrames();
    expect(saves).toHaveLength(n);
  });

  it("a plain change after live ones (a drag's release) is saved at the next frame, not when the live wait runs out", async () => {
    const { kit, saves } = await mounted();
    kit.p.x = 2;
    kit.changed({ live: true });
    runFrames();
    vi.advanceTimersByTime(LIVE_SAVE_MS); // a save during the drag
    expect(saves).toEqual([{ query: 'x=2', push: false }]);
    kit.p.x = 3;
    kit.changed({ live: true });
    runFrames();
    vi.advanceTimersByTime(LIVE_SAVE_MS / 2); // the next live save is not due yet
    kit.p.x = 4;
    kit.changed(); // pointerup
    runFrames();
    expect(saves).toEqual([
      { query: 'x=2', push: false },
      { query: 'x=4', push: false },
    ]);
    vi.advanceTimersByTime(10 * LIVE_SAVE_MS);
    runFrames();
    expect(saves).toHaveLength(2);
  });

  it('a live change never adds a history entry, and a lone one is saved after LIVE_SAVE_MS', async () => {
    const { kit, saves } = await mounted();
    kit.p.x = 9;
    kit.changed({ live: true, push: true });
    runFrames();
    expect(saves).toEqual([]);
    vi.advanceTimersByTime(LIVE_SAVE_MS);
    expect(saves).toEqual([{ query: 'x=9', push: false }]);
  });

  it('a live change just before leaving is saved on clean-up', async () => {
    const { kit, saves, leave } = await mounted();
    kit.p.x = 4;
    kit.changed({ live: true });
    leave();
    expect(saves).toEqual([{ query: 'x=4', push: false }]);
  });
});
