// WebGL's placement (gl-matrix, Float32) at the edges: a scene a millionth across, where
// gl-matrix's lookAt would give up (eye and centre within its EPSILON of 1e-6), and a point in the
// eye's plane, which WebGL clips at the near plane.
import { describe, it, expect } from 'vitest';
import { glMatrices, glPixel } from '../../../src/view/gl-matrices.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { projectScenePoints } from '../../../src/view/project.ts';
import { makeViewport, toPixel } from '../../../src/view/viewport.ts';

const POINTS = [
  [0, 0, 0],
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
  [0.3, -0.7, 0.2],
];

describe('glMatrices and glPixel at the edges', () => {
  it('a scene 1e-7 … 1e-30 across: WebGL places every vertex within half a pixel of ours', () => {
    for (const s of [1e-5, 1e-7, 1e-12, 1e-30]) {
      const eye = [s, 2 * s, 3 * s],
        gaze = [0, 0, 0];
      const v = viewTransform(eye, gaze);
      if (!v.ok) throw new Error(v.error);
      const vp = makeViewport(400, 340, 1.5 * s);
      const glm = glMatrices(eye, gaze, v.H, vp);
      const pts = POINTS.map((p) => p.map((c) => c * s));
      const ours = projectScenePoints(pts, v.T, v.H, eye);
      pts.forEach((p, i) => {
        const gp = glPixel(glm, vp, p[0], p[1], p[2]);
        const px = toPixel(vp, ours[i]![0], ours[i]![1], [0, 0]);
        expect(gp, `scale ${s}, point ${i}`).not.toBeNull();
        expect(Math.hypot(px[0] - gp![0], px[1] - gp![1]), `scale ${s}, point ${i}`).toBeLessThan(0.5);
      });
    }
  });
  it("a point in the eye's plane is not placed by WebGL (it is behind the near plane), as ours is null", () => {
    const eye = [-3, 0, 4],
      gaze = [-2, 5, 0];
    const v = viewTransform(eye, gaze);
    if (!v.ok) throw new Error(v.error);
    const vp = makeViewport(400, 340, 2);
    expect(glPixel(glMatrices(eye, gaze, v.H, vp), vp, 20, -15, -9)).toBeNull();
    expect(glPixel(glMatrices(eye, gaze, v.H, vp), vp, -2, 5, 0)).not.toBeNull();
  });
});
