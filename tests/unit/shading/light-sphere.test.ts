// The light's handle on lab 7: dragging across the image swings the light on a
// sphere about the body's centre — from the eye at the image centre, from the side half-way to
// the corner, from behind at the corner — so side and back lighting are reachable by mouse.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { lightHandle, lightAtHandle } from '../../../src/shading/light-sphere.ts';
import { expectClose } from '../../test-utils.ts';

const eye = [2.2, 1.4, 2.6],
  gaze = [0, 0, 0];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cosTo = (a: number[], b: number[]) => dot(a, b) / Math.hypot(...a) / Math.hypot(...b);

describe('light handle', () => {
  it('the image centre puts the light between the body and the eye, at the radius asked', () => {
    const L = lightAtHandle(eye, gaze, [0, 0], 3)!;
    expect(Math.hypot(...L)).toBeCloseTo(3, 9);
    expect(cosTo(L, eye)).toBeCloseTo(1, 9);
  });
  it('half-way to the edge of the handle the light is at the side (90° from the eye); at the corner, behind the body', () => {
    const side = lightAtHandle(eye, gaze, [0.5, 0], 3)!;
    expect(cosTo(side, eye)).toBeCloseTo(0, 9);
    const corner = lightAtHandle(eye, gaze, [Math.SQRT1_2, -Math.SQRT1_2], 3)!;
    expect(cosTo(corner, eye)).toBeCloseTo(-1, 9);
    const beyond = lightAtHandle(eye, gaze, [2, 2], 3)!; // clamped: straight behind
    expect(cosTo(beyond, eye)).toBeCloseTo(-1, 9);
  });
  it('right on the handle is right in the image: the light moves towards the eye system’s x, up towards its y', () => {
    const r = lightAtHandle(eye, gaze, [0.2, 0], 3)!,
      u = lightAtHandle(eye, gaze, [0, 0.2], 3)!;
    // the eye system's x axis is horizontal (z = 0) and points right seen from the eye
    const right = [-eye[1], eye[0], 0];
    expect(dot(r, right)).toBeGreaterThan(0);
    expect(u[2]).toBeGreaterThan((Math.hypot(...u) * eye[2]) / Math.hypot(...eye));
  });
  it('the handle of a light is where dragging it there puts it (round trip, fast-check)', () => {
    const coord = fc.double({ min: -5, max: 5, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(coord, coord, coord), ([x, y, z]) => {
        fc.pre(Math.hypot(x, y, z) > 1e-3);
        const h = lightHandle(eye, gaze, [x, y, z])!;
        expect(Math.hypot(h[0], h[1])).toBeLessThanOrEqual(1 + 1e-12);
        const back = lightAtHandle(eye, gaze, h, Math.hypot(x, y, z))!;
        expectClose(back, [x, y, z], 1e-6);
      }),
    );
  });
  it('an undefined view (eye at the gaze) gives no handle', () => {
    expect(lightHandle([0, 0, 0], [0, 0, 0], [1, 1, 1])).toBeNull();
    expect(lightAtHandle([0, 0, 0], [0, 0, 0], [0, 0], 2)).toBeNull();
  });
});
