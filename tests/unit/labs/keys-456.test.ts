// The keyboard of #/body (moving V), #/projection (orbiting the eye) and #/bezier (the editor keys).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { moveTestPoint, testStep, AXES } from '../../../src/labs/body/keys.ts';
import { orbitKey, KEY_ANGLE } from '../../../src/labs/projection/orbit.ts';
import { orbitEye } from '../../../src/view/orbit.ts';
import { editorKey, nudge } from '../../../src/labs/bezier/keys.ts';

describe('#/body: moving V with the keys', () => {
  it('the step is a power of ten near 1/100 of the body', () => {
    expect(testStep([1, 1, 1])).toBeCloseTo(0.01, 15);
    expect(testStep([2, 0.5, 30])).toBeCloseTo(0.1, 15);
    expect(testStep([0, 0, 0])).toBe(0.01);
  });
  it('arrows move along the drawn axes, Page Up / Down along the dropped one, on the step grid', () => {
    expect(moveTestPoint([0.5, 0.5, 0.5], [1, 0, 0], 'z', 0.01)).toEqual([0.51, 0.5, 0.5]);
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, -10, 0], 'z', 0.01)).toEqual([0.5, 0.4, 0.5]);
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, 1, 0], 'y', 0.01)).toEqual([0.5, 0.5, 0.51]); // y = 0 drawing: up is z
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, 0, 1], 'x', 0.01)).toEqual([0.51, 0.5, 0.5]); // x dropped
    expect(moveTestPoint([0.123, 0, 0], [1, 0, 0], 'z', 0.01)).toEqual([0.13, 0, 0]);
  });
  it('property: n presses then n presses back return to the grid point; the result stays finite', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('x', 'y', 'z') as fc.Arbitrary<'x' | 'y' | 'z'>,
        fc.integer({ min: -500, max: 500 }),
        fc.integer({ min: -50, max: 50 }),
        fc.integer({ min: 0, max: 2 }),
        (axis, start, n, k) => {
          const step = 0.01,
            v = [start * step, start * step, start * step];
          const d: [number, number, number] = [0, 0, 0];
          d[k] = n;
          const there = moveTestPoint(v, d, axis, step);
          expect(there[AXES[axis][k]]).toBeCloseTo((start + n) * step, 12);
          d[k] = -n;
          const back = moveTestPoint(there, d, axis, step);
          back.forEach((x, i) => expect(x).toBeCloseTo(v[i], 12));
        },
      ),
    );
  });
});

describe('#/projection: orbiting with the keys', () => {
  it('arrows turn and tilt by 5° (Shift 15°), + / − scale the distance', () => {
    expect(orbitKey('ArrowRight', false)).toEqual([KEY_ANGLE, 0, 1]);
    expect(orbitKey('ArrowDown', true)).toEqual([0, -3 * KEY_ANGLE, 1]);
    expect(orbitKey('+', false)![2]).toBeLessThan(1);
    expect(orbitKey('-', false)![2]).toBeGreaterThan(1);
    expect(orbitKey('x', false)).toBeNull();
  });
  it('property: any sequence of orbit keys keeps the eye finite, off the gaze, and → ← returns it', () => {
    const key = fc.constantFrom('ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '+', '-', 'PageUp', 'PageDown');
    fc.assert(
      fc.property(fc.array(fc.tuple(key, fc.boolean()), { maxLength: 200 }), (keys) => {
        let eye = [1, 1, 3];
        const gaze = [0, 0, 0];
        for (const [k, s] of keys) {
          const o = orbitKey(k, s)!;
          eye = orbitEye(eye, gaze, o[0], o[1], o[2]);
        }
        expect(eye.every(Number.isFinite)).toBe(true);
        expect(Math.hypot(eye[0], eye[1], eye[2])).toBeGreaterThan(0);
        const r = orbitKey('ArrowRight', false)!,
          l = orbitKey('ArrowLeft', false)!;
        const back = orbitEye(orbitEye(eye, gaze, r[0], r[1], r[2]), gaze, l[0], l[1], l[2]);
        back.forEach((x, i) => expect(x).toBeCloseTo(eye[i], 6));
      }),
    );
  });
});

describe('#/bezier: the editor keys', () => {
  it('[ and ] walk the points and wrap; from none, ] is the first and [ the last; Escape deselects', () => {
    expect(editorKey(']', null, 5)).toEqual({ kind: 'select', index: 0 });
    expect(editorKey('[', null, 5)).toEqual({ kind: 'select', index: 4 });
    expect(editorKey(']', 4, 5)).toEqual({ kind: 'select', index: 0 });
    expect(editorKey('[', 0, 5)).toEqual({ kind: 'select', index: 4 });
    expect(editorKey('Escape', 2, 5)).toEqual({ kind: 'select', index: null });
    expect(editorKey('Escape', null, 5)).toBeNull();
  });
  it('Enter adds, Space plays, Home / End set t', () => {
    expect(editorKey('Enter', null, 3)).toEqual({ kind: 'add' });
    expect(editorKey(' ', 1, 3)).toEqual({ kind: 'play' });
    expect(editorKey('Home', 1, 3)).toEqual({ kind: 't', t: 0 });
    expect(editorKey('End', null, 3)).toEqual({ kind: 't', t: 1 });
    expect(editorKey('q', null, 3)).toBeNull();
  });
  it('nudge moves only the view’s two axes, rounded to 0.01', () => {
    expect(nudge([1, 2, 3], [0, 1], 0.1, -1)).toEqual([1.1, 1, 3]);
    expect(nudge([1, 2, 3], [0, 2], 0, 0.1)).toEqual([1, 2, 3.1]);
  });
});
