// The pointer-drag helper (src/ui/drag.ts) and the orbit control (src/ui/orbit-control.ts) on a
// stand-in element: capture, pointercancel ending a drag like pointerup, the cursors, the hit
// radius, the keys, the wheel, and clean-up by the signal.
import { describe, it, expect } from 'vitest';
import { attachDrag, nearestHandle } from '../../../src/ui/drag.ts';
import { attachOrbitControl } from '../../../src/ui/orbit-control.ts';
import { orbitEye, KEY_ANGLE, MAX_ELEVATION } from '../../../src/view/orbit.ts';

/** An element at (100, 50) on the page with pointer capture and a style, enough for the helpers. */
function fakeElement() {
  const t = new EventTarget() as EventTarget & Record<string, unknown>;
  const captured = new Set<number>();
  Object.assign(t, {
    style: { cursor: '' },
    captured,
    getBoundingClientRect: () => ({ left: 100, top: 50, width: 200, height: 100 }),
    setPointerCapture: (id: number) => captured.add(id),
    hasPointerCapture: (id: number) => captured.has(id),
    releasePointerCapture: (id: number) => captured.delete(id),
    hasAttribute: () => false,
  });
  return t as unknown as HTMLElement & { captured: Set<number> };
}
const pointer = (type: string, x: number, y: number, more: Record<string, unknown> = {}) =>
  Object.assign(new Event(type, { cancelable: true }), { button: 0, pointerId: 1, clientX: x, clientY: y, ...more });
const key = (k: string, more: Record<string, unknown> = {}) =>
  Object.assign(new Event('keydown', { cancelable: true }), { key: k, ...more });

describe('nearestHandle: the hit radius', () => {
  const dots: [number, number][] = [
    [10, 10],
    [20, 10],
    [10, 10],
  ];
  it('finds the nearest handle within the radius, and none outside it', () => {
    expect(nearestHandle(dots, 18, 11, 5)).toBe(1);
    expect(nearestHandle(dots, 14, 10, 5)).toBe(0);
    expect(nearestHandle(dots, 10, 16, 6)).toBe(0); // on the radius counts
    expect(nearestHandle(dots, 10, 17, 6)).toBe(-1);
    expect(nearestHandle([], 0, 0, 100)).toBe(-1);
  });
  it('ties go to the first, or with last to the one drawn on top', () => {
    expect(nearestHandle(dots, 10, 10, 5)).toBe(0);
    expect(nearestHandle(dots, 10, 10, 5, true)).toBe(2);
  });
});

describe('attachDrag', () => {
  function setUp() {
    const el = fakeElement();
    const ac = new AbortController();
    const log: string[] = [];
    const drag = attachDrag<number>(el, {
      signal: ac.signal,
      cursor: { idle: 'crosshair' },
      over: (x) => x < 50,
      grab: ({ x, y }) => (x < 50 ? Math.round(y) : null),
      move: (h, p) => log.push(`move ${h} ${p.x},${p.y} by ${p.dx},${p.dy}`),
      end: (h, p, cancelled) => log.push(`end ${h} ${p.x},${p.y}${cancelled ? ' cancelled' : ''}`),
      key: (e) => e.key === 'ArrowUp' && !!log.push('up'),
    });
    return { el, ac, log, drag };
  }
  it('a press on a handle captures the pointer, moves report CSS pixels and steps, pointerup ends it', () => {
    const { el, log, drag } = setUp();
    el.dispatchEvent(pointer('pointerdown', 110, 60));
    expect(drag.held).toBe(10);
    expect(el.captured.has(1)).toBe(true);
    expect(el.style.cursor).toBe('grabbing');
    el.dispatchEvent(pointer('pointermove', 115, 62));
    el.dispatchEvent(pointer('pointermove', 125, 62));
    el.dispatchEvent(pointer('pointermove', 130, 70, { pointerId: 2 })); // another pointer: not this drag
    el.dispatchEvent(pointer('pointerup', 125, 62));
    expect(log).toEqual(['move 10 15,12 by 5,2', 'move 10 25,12 by 10,0', 'end 10 25,12']);
    expect(drag.held).toBeNull();
    expect(el.captured.size).toBe(0);
    expect(el.style.cursor).toBe('grab'); // still over a handle
  });
  it('pointercancel ends the drag like pointerup (and says so); later moves do nothing', () => {
    const { el, log, drag } = setUp();
    el.dispatchEvent(pointer('pointerdown', 120, 55));
    el.dispatchEvent(pointer('pointermove', 180, 55));
    el.dispatchEvent(pointer('pointercancel', 180, 55));
    expect(drag.held).toBeNull();
    expect(el.captured.size).toBe(0);
    expect(el.style.cursor).toBe('crosshair'); // not over a handle
    el.dispatchEvent(pointer('pointermove', 190, 55));
    el.dispatchEvent(pointer('pointerup', 190, 55));
    expect(log).toEqual(['move 5 80,5 by 60,0', 'end 5 80,5 cancelled']);
  });
  it('a press that grabs nothing, or with another button, is no drag; hovering sets grab / idle', () => {
    const { el, log, drag } = setUp();
    el.dispatchEvent(pointer('pointerdown', 250, 60));
    el.dispatchEvent(pointer('pointerdown', 110, 60, { button: 2 }));
    expect(drag.held).toBeNull();
    expect(el.captured.size).toBe(0);
    el.dispatchEvent(pointer('pointermove', 110, 60));
    expect(el.style.cursor).toBe('grab');
    el.dispatchEvent(pointer('pointermove', 250, 60));
    expect(el.style.cursor).toBe('crosshair');
    expect(log).toEqual([]);
  });
  it('keys go to the same handles; a used key is prevented, modified keys are left to the browser', () => {
    const { el, log } = setUp();
    const up = key('ArrowUp'),
      other = key('x'),
      ctrl = key('ArrowUp', { ctrlKey: true });
    el.dispatchEvent(up);
    el.dispatchEvent(other);
    el.dispatchEvent(ctrl);
    expect(log).toEqual(['up']);
    expect([up.defaultPrevented, other.defaultPrevented, ctrl.defaultPrevented]).toEqual([true, false, false]);
  });
  it('after the signal aborts nothing is listened to', () => {
    const { el, ac, log, drag } = setUp();
    ac.abort();
    el.dispatchEvent(pointer('pointerdown', 110, 60));
    el.dispatchEvent(key('ArrowUp'));
    expect(drag.held).toBeNull();
    expect(log).toEqual([]);
  });
});

describe('attachOrbitControl', () => {
  function setUp(extra: Partial<Parameters<typeof attachOrbitControl>[1]> = {}) {
    const el = fakeElement();
    const s = { eye: [3, 0, 0], gaze: [0, 0, 0] };
    const sets: boolean[] = [];
    attachOrbitControl(el, {
      signal: new AbortController().signal,
      get: () => s,
      set: (eye, dragging) => {
        s.eye = eye;
        sets.push(dragging);
      },
      ...extra,
    });
    return { el, s, sets };
  }
  it('a drag turns the eye about the gaze by 0.01 rad per pixel, keeping its distance; the end is reported', () => {
    const { el, s, sets } = setUp();
    el.dispatchEvent(pointer('pointerdown', 150, 100));
    el.dispatchEvent(pointer('pointermove', 140, 100)); // 10 px left: the eye turns +0.1 rad in azimuth
    expect(s.eye[0]).toBeCloseTo(3 * Math.cos(0.1), 9);
    expect(s.eye[1]).toBeCloseTo(3 * Math.sin(0.1), 9);
    el.dispatchEvent(pointer('pointercancel', 140, 100));
    expect(sets).toEqual([true, false]);
  });
  it('a click without a move leaves the eye where it was, even straight above the gaze', () => {
    const { el, s } = setUp();
    s.eye = [0, 0, 4];
    el.dispatchEvent(pointer('pointerdown', 150, 100));
    el.dispatchEvent(pointer('pointerup', 150, 100));
    expect(s.eye).toEqual([0, 0, 4]);
  });
  it('the arrow keys turn by KEY_ANGLE (Shift: three times), the elevation stops at the page’s limit', () => {
    const { el, s } = setUp({ maxElevation: (85 * Math.PI) / 180 });
    el.dispatchEvent(key('ArrowRight'));
    expect(s.eye).toEqual(orbitEye([3, 0, 0], [0, 0, 0], KEY_ANGLE, 0));
    for (let i = 0; i < 30; i++) el.dispatchEvent(key('ArrowUp', { shiftKey: true }));
    expect(Math.asin(s.eye[2] / 3)).toBeCloseTo((85 * Math.PI) / 180, 6); // the eye is rounded to 10 digits
    expect(Math.asin(s.eye[2] / 3)).toBeLessThan(MAX_ELEVATION);
  });
  it('the wheel moves the eye farther or closer; a page may take the wheel and the keys', () => {
    const a = setUp();
    a.el.dispatchEvent(Object.assign(new Event('wheel', { cancelable: true }), { deltaY: 100 }));
    expect(Math.hypot(...a.s.eye)).toBeCloseTo(3 * Math.exp(0.2), 9);
    const wheels: number[] = [];
    const b = setUp({ keys: false, wheel: (e) => wheels.push(e.deltaY) });
    b.el.dispatchEvent(Object.assign(new Event('wheel', { cancelable: true }), { deltaY: -50 }));
    b.el.dispatchEvent(key('ArrowRight'));
    expect(wheels).toEqual([-50]);
    expect(b.s.eye).toEqual([3, 0, 0]);
  });
  it('a press on the handle drags the handle, not the eye', () => {
    const moved: number[] = [];
    let ended = 0;
    const { el, s } = setUp({ handle: { over: (x) => x < 20, move: (p) => moved.push(p.dx), end: () => ended++ } });
    el.dispatchEvent(pointer('pointerdown', 105, 60));
    el.dispatchEvent(pointer('pointermove', 112, 60));
    el.dispatchEvent(pointer('pointerup', 112, 60));
    expect(moved).toEqual([7]);
    expect(ended).toBe(1);
    expect(s.eye).toEqual([3, 0, 0]);
  });
});
