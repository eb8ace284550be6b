// Lab 5: WebGL's placement of the scene (gl-matrix lookAt + perspective, Float32, as the page
// draws it) agrees with ours (T of 5.6, formula 5.9, the shared viewport) to under half a pixel,
// for every eye — the vertical ones (x_g1 = y_g1 = 0, α undefined) included.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { glMatrices, glPixel } from '../../../src/view/gl-matrices.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { toEye, projectPoint, nearPlane } from '../../../src/view/project.ts';
import { makeViewport, toPixel } from '../../../src/view/viewport.ts';

const CUBE = [-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) => [x * 0.5, y * 0.5, z * 0.5])));
const POINTS = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0.3, -0.7, 0.2], ...CUBE];

/** Largest pixel distance between ours and WebGL's, over the points in front of the near plane. */
function worst(eye: number[], gaze: number[], extent = 1.5): { worst: number; compared: number } {
  const v = viewTransform(eye, gaze);
  if (!v.ok) throw new Error(v.error);
  const vp = makeViewport(400, 340, extent);
  const glm = glMatrices(eye, gaze, v.H, vp);
  const e = [0, 0, 0],
    ours = [0, 0];
  let w = 0,
    compared = 0;
  for (const p of POINTS) {
    const q = [p[0] + gaze[0], p[1] + gaze[1], p[2] + gaze[2]];
    toEye(e, v.T, q[0], q[1], q[2]);
    const pp = projectPoint(e, v.H);
    if (!pp || e[2] < nearPlane(v.H)) continue;
    const gp = glPixel(glm, vp, q[0], q[1], q[2]);
    expect(gp).not.toBeNull();
    toPixel(vp, pp[0], pp[1], ours);
    w = Math.max(w, Math.hypot(ours[0] - gp![0], ours[1] - gp![1]));
    compared++;
  }
  return { worst: w, compared };
}

describe('lab 5: ours and WebGL agree', () => {
  it('the eye straight above the gaze (the top view): under half a pixel', () => {
    const r = worst([0, 0, 4], [0, 0, 0]);
    expect(r.compared).toBe(POINTS.length);
    expect(r.worst).toBeLessThan(0.5);
  });
  it('the eye straight below the gaze: under half a pixel', () => {
    const r = worst([0, 0, -4], [0, 0, 0]);
    expect(r.compared).toBe(POINTS.length);
    expect(r.worst).toBeLessThan(0.5);
  });
  it('vertical eyes over a gaze away from the origin, and nearly vertical ones', () => {
    for (const [eye, gaze] of [
      [
        [2, -3, 9],
        [2, -3, 1],
      ],
      [
        [2, -3, -9],
        [2, -3, 1],
      ],
      [
        [1e-13, 0, 4],
        [0, 0, 0],
      ],
      [
        [0, -1e-9, 4],
        [0, 0, 0],
      ],
      [
        [1e-9, 1e-9, -4],
        [0, 0, 0],
      ],
    ])
      expect(worst(eye, gaze).worst, `eye ${eye} gaze ${gaze}`).toBeLessThan(0.5);
  });
  it('random eyes and gazes (vertical ones mixed in): under half a pixel', () => {
    const c = fc.double({ min: -20, max: 20, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, c, c, fc.boolean(), (ex, ey, ez, gx, gy, gz, vertical) => {
        const gaze = [gx / 4, gy / 4, gz / 4];
        const eye = vertical ? [gaze[0], gaze[1], ez] : [ex, ey, ez];
        const d = Math.hypot(eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]);
        fc.pre(d > 2); // the eye outside the test points (within ±0.5 of the gaze)
        expect(worst(eye, gaze).worst).toBeLessThan(0.5);
      }),
      { numRuns: 300 },
    );
  });
});
