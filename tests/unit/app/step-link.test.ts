// The walk's step in the link (src/app/step-link.ts): each step is written through the kit, a link's
// step is handed over once, and while Play runs the link is written at most every PLAY_SAVE_MS with
// the latest step saved at the end.
import { describe, it, expect, vi, afterEach } from 'vitest';
import { stepLink, PLAY_SAVE_MS } from '../../../src/app/step-link.ts';

function fakeKit(step = -1) {
  const hooks: (() => void)[] = [];
  const saved: number[] = [];
  const abort = new AbortController();
  const kit = {
    p: { step },
    signal: abort.signal,
    changed: () => saved.push(kit.p.step),
    onLink: (fn: () => void) => hooks.push(fn),
  };
  const link = (q: number) => {
    kit.p.step = q;
    hooks.forEach((fn) => fn());
  };
  return { kit, saved, link, abort };
}

afterEach(() => vi.useRealTimers());

describe('stepLink', () => {
  it('hands over the link’s step once, at the start and after each link change', () => {
    const { kit, link } = fakeKit(4);
    const l = stepLink(kit, 'step', () => false);
    expect(l.take()).toBe(4);
    expect(l.take()).toBeNull();
    link(-1);
    expect(l.take()).toBe(-1);
    expect(l.take()).toBeNull();
  });

  it('writes every step through the kit when not playing, and nothing when the step is unchanged', () => {
    const { kit, saved } = fakeKit(4);
    const l = stepLink(kit, 'step', () => false);
    l.moved(4); // the link's own step shown: nothing to write
    expect(saved).toEqual([]);
    l.moved(5);
    l.moved(6);
    l.moved(-1);
    expect(saved).toEqual([5, 6, -1]);
    expect(kit.p.step).toBe(-1);
  });

  it('while playing: at most one write per PLAY_SAVE_MS, and the last step is written when it ends', () => {
    vi.useFakeTimers();
    const { kit, saved } = fakeKit();
    const l = stepLink(kit, 'step', () => true);
    const perStep = 1000 / 30; // 30 steps per second for 3 s
    for (let i = 0; i < 90; i++) {
      l.moved(i);
      vi.advanceTimersByTime(perStep);
    }
    vi.advanceTimersByTime(PLAY_SAVE_MS);
    expect(saved.length).toBeLessThanOrEqual(Math.ceil(3000 / PLAY_SAVE_MS) + 1);
    expect(saved.length).toBeGreaterThan(1);
    expect(saved.at(-1)).toBe(89);
    for (let k = 1; k < saved.length; k++) expect(saved[k]).toBeGreaterThan(saved[k - 1]);
  });

  it('a step taken by hand after Play is written at once; nothing is written after the page is left', () => {
    vi.useFakeTimers();
    const { kit, saved, abort } = fakeKit();
    let playing = true;
    const l = stepLink(kit, 'step', () => playing);
    l.moved(0);
    l.moved(1); // within PLAY_SAVE_MS: waits
    expect(saved).toEqual([0]);
    playing = false;
    l.moved(2);
    expect(saved).toEqual([0, 2]);
    playing = true;
    l.moved(3); // within PLAY_SAVE_MS of the last write: waits, then the page is left
    abort.abort();
    vi.advanceTimersByTime(2 * PLAY_SAVE_MS);
    expect(saved).toEqual([0, 2]); // step 1's waiting write was called off by step 2, step 3's by leaving
  });
});
