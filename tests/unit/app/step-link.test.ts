// The walk's step in the link (src/app/step-link.ts): each step is written through the kit, a link's
// step is handed over once, and a step Play takes is a live change (the kit's save rate:
// tests/unit/app/page-kit.test.ts).
import { describe, it, expect } from 'vitest';
import { stepLink } from '../../../src/app/step-link.ts';

function fakeKit(step = -1) {
  const hooks: (() => void)[] = [];
  const saved: number[] = [];
  const live: boolean[] = [];
  const abort = new AbortController();
  const kit = {
    p: { step },
    signal: abort.signal,
    changed: (o?: { live?: boolean }) => (saved.push(kit.p.step), live.push(!!o?.live)),
    onLink: (fn: () => void) => hooks.push(fn),
  };
  const link = (q: number) => {
    kit.p.step = q;
    hooks.forEach((fn) => fn());
  };
  return { kit, saved, live, link, abort };
}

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

  it('a step Play takes is a live change, one taken by hand a plain one; nothing is written after the page is left', () => {
    const { kit, saved, live, abort } = fakeKit();
    let playing = true;
    const l = stepLink(kit, 'step', () => playing);
    l.moved(0);
    l.moved(1);
    playing = false;
    l.moved(2);
    expect(saved).toEqual([0, 1, 2]);
    expect(live).toEqual([true, true, false]);
    abort.abort();
    l.moved(3);
    expect(saved).toEqual([0, 1, 2]);
  });
});
