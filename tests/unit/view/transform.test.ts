import { describe, it, expect } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { viewTransform, perspective, eyeDistance, matrixRows } from '../../../src/view/transform.ts';
import { projectScenePoints, toEye } from '../../../src/view/project.ts';
import { expectClose } from '../../test-utils.ts';

const view = (O: number[], G: number[]) => {
  const r = viewTransform(O, G);
  if (!r.ok) throw new Error(r.error);
  return r;
};
const mul = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  const o = new Float64Array(16);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) o[i * 4 + j] += a[i * 4 + k] * b[k * 4 + j];
  return o;
};
const rowTimes = (v: number[], m: ArrayLike<number>) =>
  [0, 1, 2, 3].map((j) => v[0] * m[j] + v[1] * m[4 + j] + v[2] * m[8 + j] + v[3] * m[12 + j]);
const negZ = (m: ArrayLike<number>) => Array.from(m, (x, i) => (i % 4 === 2 ? -x : x));

const settings: [number[], number[]][] = [
  [
    [1, 1, 3],
    [0, 0, 0],
  ],
  [
    [-4, 2, 0.5],
    [1, -1, 2],
  ],
  [
    [0, -3, 0],
    [0, 0, 0],
  ],
  [
    [10, 0, -2],
    [0.5, 0.5, 0.5],
  ],
];

describe('viewTransform (section 5.1)', () => {
  it('T is T1 T2 T3 T4 T5 multiplied by hand', () => {
    for (const [O, G] of settings) {
      const r = view(O, G);
      expectClose(r.T, mul(mul(mul(mul(r.T1, r.T2), r.T3), r.T4), r.T5));
    }
  });
  it('T1 moves O to the origin; T2, T3 bring G onto +z at distance H (5.2–5.4)', () => {
    for (const [O, G] of settings) {
      const r = view(O, G);
      expectClose(rowTimes([...O, 1], r.T1), [0, 0, 0, 1]);
      const G1 = rowTimes([...G, 1], r.T1),
        G2 = rowTimes(G1, r.T2),
        G3 = rowTimes(G2, r.T3);
      expectClose(G2[1], 0);
      expectClose(G3, [0, 0, eyeDistance(O, G), 1]);
      expect(r.H).toBeCloseTo(Math.hypot(O[0] - G[0], O[1] - G[1], O[2] - G[2]), 12);
    }
  });
  it('T equals gl-matrix lookAt(O, G, (0,0,1)) with z negated (docs/architecture.md)', () => {
    for (const [O, G] of settings) {
      const gl = mat4.lookAt(mat4.create(), O as [number, number, number], G as [number, number, number], [0, 0, 1]);
      expectClose(negZ(view(O, G).T), Array.from(gl), 1e-6);
    }
  });
  it('row-major Float64 T converted to Float32 has gl-matrix memory layout: no transpose', () => {
    const { T } = view([1, 1, 3], [0, 0, 0]);
    const m = Float32Array.from(negZ(T)); // a gl-matrix mat4, as handed to uniformMatrix4fv
    for (const p of [
      [1, 0, 0],
      [0.3, -2, 5],
      [0, 0, 0],
    ]) {
      const ours = rowTimes([...p, 1], T); // v' = v T
      const theirs = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], m as unknown as mat4); // M v, column-major
      expectClose(Array.from(theirs), [ours[0], ours[1], -ours[2], ours[3]], 1e-6);
    }
  });
  it('the eye system is left-handed: x right, y up, z towards the gaze', () => {
    const { T } = view([1, 1, 3], [0, 0, 0]);
    const e = [0, 0, 0];
    toEye(e, T, 0, 0, 1); // up in the scene: up on the screen
    expect(e[1]).toBeGreaterThan(0);
    toEye(e, T, 0, 0, 0);
    expectClose(e, [0, 0, Math.sqrt(11)]);
  });
  it("projects the assignment's setting O = (1 1 3), G = origin by formula 5.9", () => {
    const { T, H } = view([1, 1, 3], [0, 0, 0]);
    const [g, x1, top] = projectScenePoints(
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
      T,
      H,
      [1, 1, 3],
    );
    expectClose(g!, [0, 0]);
    // by hand: right s = (−1 1 0)/√2, up u = (−3 −3 2)/√22, view f = (−1 −1 −3)/√11
    expectClose(x1!, [-11 / (10 * Math.SQRT2), -33 / (10 * Math.sqrt(22))]);
    expectClose(top!, [0, Math.sqrt(22) / 8]); // (0 0 1) − O = (−1 −1 −2): y_o = 2/√22, z_o = 8/√11
  });
  it('P of formula 5.10 gives h = z_o / H, and the division gives formula 5.9', () => {
    const H = 2.5,
      P = perspective(H);
    expect(matrixRows(P)).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 0, 1 / H],
      [0, 0, 0, 0],
    ]);
    const [xp, yp, zp, hp] = rowTimes([0.4, -0.2, 5, 1], P);
    expectClose([xp / hp, yp / hp, zp], [(0.4 / 5) * H, (-0.2 / 5) * H, 0]);
  });
  it('the eye on the gaze is an error with a message', () => {
    const r = viewTransform([1, 2, 3], [1, 2, 3]);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/same point/);
    expect(viewTransform([NaN, 0, 0], [0, 0, 0]).ok).toBe(false);
  });
  it('the eye straight above or below the gaze: α = 0, T finite and still maps G to (0 0 H)', () => {
    for (const [O, G] of [
      [
        [0, 0, 5],
        [0, 0, 0],
      ],
      [
        [1, 2, -3],
        [1, 2, 4],
      ],
    ]) {
      const r = view(O, G);
      for (const x of r.T) expect(Number.isFinite(x)).toBe(true);
      expectClose(r.T2, mat4.create());
      expectClose(rowTimes([...G, 1], r.T), [0, 0, r.H, 1]);
      // the limit from the −x side
      const near = view([O[0] - 1e-7, O[1], O[2]], G);
      expectClose(r.T, near.T, 1e-6);
    }
  });
});
