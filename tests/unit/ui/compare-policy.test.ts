// The comparison view's DOM-free half: the three diff policies, the difference image, and the
// rest gate that keeps a drag from reading WebGL's pixels back on every move.
import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba, WHITE } from '../../../src/raster/color.ts';
import {
  diffByPolicy,
  policyLegend,
  RestGate,
  MARK,
  BOTH,
  OURS_ONLY,
  GL_ONLY,
  REST_MS,
  type Timers,
} from '../../../src/ui/compare-policy.ts';

const grey = (v: number) => rgba(v, v, v);

function pair(): [Framebuffer, Framebuffer] {
  const a = new Framebuffer(4, 3).clear(grey(100)),
    b = new Framebuffer(4, 3).clear(grey(100));
  b.setPixel(1, 0, grey(102)); // 2/255 off
  b.setPixel(2, 2, grey(110)); // 10/255 off
  return [a, b];
}

describe('diffByPolicy', () => {
  it('exact: every pixel with another RGB differs, marked magenta in the difference image', () => {
    const [a, b] = pair();
    const out = new Framebuffer(4, 3);
    const d = diffByPolicy(a, b, { kind: 'exact' }, out);
    expect(d.count).toBe(2);
    expect(d.maxDelta).toBe(10);
    expect(d.share).toBeCloseTo(2 / 12);
    expect(d.pixels).toEqual([
      [2, 2],
      [1, 0],
    ]);
    expect(out.getPixel(1, 0)).toBe(MARK);
    expect(out.getPixel(0, 0)).not.toBe(MARK);
  });

  it('tolerance: a channel must differ by more than perChannel', () => {
    const [a, b] = pair();
    expect(diffByPolicy(a, b, { kind: 'tolerance', perChannel: 2 }).pixels).toEqual([[2, 2]]);
    expect(diffByPolicy(a, b, { kind: 'tolerance', perChannel: 10 }).count).toBe(0);
  });

  it('coverage: which drawn pixels only ours has and which only WebGL has, in red and blue', () => {
    const ours = new Framebuffer(5, 2),
      gl = new Framebuffer(5, 2);
    for (const x of [0, 1, 2]) ours.setPixel(x, 0, WHITE);
    for (const x of [1, 2, 3]) gl.setPixel(x, 0, WHITE);
    const out = new Framebuffer(5, 2);
    const d = diffByPolicy(ours, gl, { kind: 'coverage' }, out);
    expect(d.count).toBe(2);
    expect(d.oursOnly).toEqual([[0, 0]]);
    expect(d.glOnly).toEqual([[3, 0]]);
    expect([0, 1, 3, 4].map((x) => out.getPixel(x, 0))).toEqual([OURS_ONLY, BOTH, GL_ONLY, WHITE]);
  });

  it('coverage ignores colour: only whether a pixel is drawn (alpha over half) counts', () => {
    const ours = new Framebuffer(2, 1),
      gl = new Framebuffer(2, 1);
    ours.setPixel(0, 0, rgba(255, 255, 255, 200));
    gl.setPixel(0, 0, rgba(255, 255, 255, 255));
    expect(diffByPolicy(ours, gl, { kind: 'coverage' }).count).toBe(0);
  });

  it('the list of differing pixels stops at the limit, the count does not', () => {
    const a = new Framebuffer(10, 10),
      b = new Framebuffer(10, 10).clear(WHITE);
    const d = diffByPolicy(a, b, { kind: 'exact' }, undefined, 5);
    expect(d.count).toBe(100);
    expect(d.pixels).toHaveLength(5);
  });

  it('each policy has a legend for the difference caption', () => {
    expect(policyLegend({ kind: 'tolerance', perChannel: 2 })).toContain('> 2/255');
    expect(policyLegend({ kind: 'coverage' })).toContain('only WebGL');
    expect(policyLegend({ kind: 'exact' })).toContain('magenta');
  });
});

/** Timers the test moves by hand. */
function fakeTimers(): Timers & { now: number; advance(ms: number): void } {
  let next = 1;
  const due = new Map<number, [number, () => void]>();
  const t = {
    now: 0,
    set(fn: () => void, ms: number) {
      due.set(next, [t.now + ms, fn]);
      return next++;
    },
    clear(id: unknown) {
      due.delete(id as number);
    },
    advance(ms: number) {
      t.now += ms;
      for (const [id, [at, fn]] of [...due])
        if (at <= t.now) {
          due.delete(id);
          fn();
        }
    },
  };
  return t;
}

describe('RestGate', () => {
  it('a drag of 40 moves 10 ms apart compares once, when the pointer has rested', () => {
    const timers = fakeTimers();
    let readBacks = 0;
    const gate = new RestGate(() => readBacks++, REST_MS, timers);
    gate.moved(); // pressed
    for (let i = 0; i < 40; i++) {
      gate.moved();
      gate.request(); // the page drew the moved picture
      timers.advance(10);
    }
    expect(readBacks).toBe(0);
    expect(gate.waiting).toBe(true);
    timers.advance(REST_MS);
    expect(readBacks).toBe(1);
    expect(gate.live).toBe(false);
  });

  it('the release compares at once; nothing waits afterwards', () => {
    const timers = fakeTimers();
    let readBacks = 0;
    const gate = new RestGate(() => readBacks++, REST_MS, timers);
    gate.moved();
    gate.request();
    expect(readBacks).toBe(0);
    gate.released();
    expect(readBacks).toBe(1);
    timers.advance(1000);
    expect(readBacks).toBe(1);
  });

  it('without a drag (keys, fields, a link) every picture is compared at once', () => {
    let readBacks = 0;
    const gate = new RestGate(() => readBacks++, REST_MS, fakeTimers());
    expect(gate.request()).toBe(true);
    expect(gate.request()).toBe(true);
    expect(readBacks).toBe(2);
  });

  it('a release with nothing waiting reads nothing back; stop drops a waiting comparison', () => {
    const timers = fakeTimers();
    let readBacks = 0;
    const gate = new RestGate(() => readBacks++, REST_MS, timers);
    gate.moved();
    gate.released();
    expect(readBacks).toBe(0);
    gate.moved();
    gate.request();
    gate.stop();
    timers.advance(1000);
    expect(readBacks).toBe(0);
  });
});
