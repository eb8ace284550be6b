// The keyboard of #/projection: orbiting the eye with the arrows and + / −.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { orbitEye, orbitKey, KEY_ANGLE } from '../../../src/view/orbit.ts';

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
