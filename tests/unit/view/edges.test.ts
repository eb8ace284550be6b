// Lab 5 at the edges of the doubles: an eye a hair off the vertical, eye and gaze very close or very
// small, points exactly in the eye's plane.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { viewTransform } from '../../../src/view/transform.ts';
import { projectScenePoints } from '../../../src/view/project.ts';
import { expectClose } from '../../test-utils.ts';

const view = (O: number[], G: number[]) => {
  const r = viewTransform(O, G);
  if (!r.ok) throw new Error(r.error);
  return r;
};
const project = (O: number[], G: number[], pts: number[][]) => {
  const v = view(O, G);
  return projectScenePoints(pts, v.T, v.H, O);
};
/** The rotation part of T (rows 0–2, columns 0–2), which fixes the picture up to the eye's position. */
const rotation = (T: ArrayLike<number>) => [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => T[i]);
const SCENE = [
  [0, 1, 0],
  [1, 0, 0],
  [0.5, -0.25, 0.3],
  [-1, -1, 0],
];

describe('an eye approaching the vertical through the gaze', () => {
  it('gives no flip on the way: from every side the picture changes continuously as the eye comes closer', () => {
    for (let k = 0; k < 12; k++) {
      const phi = (k * Math.PI) / 6;
      let prev: ([number, number] | null)[] | null = null;
      for (let e = -2; e >= -20; e -= 0.25) {
        const r = 10 ** e;
        const p = project([r * Math.cos(phi), r * Math.sin(phi), 3], [0, 0, 0], SCENE);
        // a turn of the picture by about 180° between two eyes 10^0.25 apart in distance from the
        // vertical would move these points by about 2; a continuous picture moves them by ~r
        if (prev) for (let i = 0; i < SCENE.length; i++) expectClose(p[i], prev[i], Math.max(1e-14, 10 * r));
        prev = p;
      }
    }
  });
  it('3e-12 and 1e-11 off the vertical: the same picture (the assignment’s α of 5.3 is defined for both)', () => {
    const a = project([3e-12, 0, 3], [0, 0, 0], [[0, 1, 0]])[0]!;
    const b = project([1e-11, 0, 3], [0, 0, 0], [[0, 1, 0]])[0]!;
    expectClose(a, b, 1e-10);
    expect(view([3e-12, 0, 3], [0, 0, 0]).vertical).toBe(false);
  });
  it('from the −x side the picture converges to the one straight above (α = 0 there), also below the gaze', () => {
    for (const z of [3, -3]) {
      const above = project([0, 0, z], [0, 0, 0], SCENE);
      expect(view([0, 0, z], [0, 0, 0]).vertical).toBe(true);
      for (const r of [1e-6, 1e-9, 1e-12, 1e-15, 1e-100, 1e-300])
        expectClose(project([-r, 0, z], [0, 0, 0], SCENE), above, Math.max(1e-15, 10 * r));
    }
  });
  it('α follows the assignment exactly off the vertical: sin α = y_g1 / r, cos α = x_g1 / r', () => {
    for (const [O, G] of [
      [
        [1e-12, 2e-12, 5],
        [0, 0, 0],
      ],
      [
        [0.5, 0.25, 1 + 1e-14],
        [0.5 + 3e-13, 0.25 - 4e-13, -2],
      ],
    ]) {
      const v = view(O, G);
      const x = G[0] - O[0],
        y = G[1] - O[1],
        r = Math.hypot(x, y);
      expectClose(Array.from(v.T2.subarray(0, 2)), [x / r, -y / r], 1e-15);
    }
  });
});

describe('eye and gaze close together, or tiny', () => {
  it('two different points are never "the same point", however close', () => {
    const v = view([0.500000000001, 0.25, 1], [0.5, 0.25, 1]);
    expect(v.H).toBe(0.500000000001 - 0.5); // the doubles' own difference, 9.99978e-13
    expectClose(projectScenePoints([[0.5, 0.25, 1]], v.T, v.H, [0.500000000001, 0.25, 1]), [[0, 0]], 1e-24);
    expect(viewTransform([1, 2, 3], [1, 2, 3 + 2 ** -51]).ok).toBe(true);
    // a point below the eye, 1e-12 along the view from its plane: in front, x_p = x_o / z_o · H ≈ −1
    const [below] = projectScenePoints([[0.5, 0.25, 0]], v.T, v.H, [0.500000000001, 0.25, 1]);
    expectClose(below!, [0, -1], 1e-12);
  });
  it('at the 1e-100 scale (and at subnormal sizes) the picture is the one at scale 1, scaled', () => {
    const one = view([1, 2, 3], [0, 0.5, 0]);
    for (const s of [1e-100, 1e-200, 1e-300, 1e-305]) {
      const v = view([s, 2 * s, 3 * s], [0, 0.5 * s, 0]);
      expectClose(rotation(v.T), rotation(one.T), 1e-15);
      expect(v.H / s).toBeCloseTo(one.H, 12);
      const p = projectScenePoints([[0.1 * s, 0.2 * s, 0.3 * s]], v.T, v.H, [s, 2 * s, 3 * s])[0]!;
      const q = projectScenePoints([[0.1, 0.2, 0.3]], one.T, one.H, [1, 2, 3])[0]!;
      expectClose([p[0] / s, p[1] / s], q, 1e-12);
    }
    expectClose(rotation(view([1e-300, 3e-310, 0], [0, 0, 0]).T), rotation(view([1, 3e-10, 0], [0, 0, 0]).T), 1e-15); // 3e-310 is subnormal
  });
  it('equal points are refused, and a distance whose 1/H overflows P (5.10) is refused with a message', () => {
    expect(viewTransform([1e-100, 0, 0], [1e-100, 0, 0])).toMatchObject({ ok: false, error: expect.stringMatching(/same point/) });
    const tiny = viewTransform([5e-324, 0, 0], [0, 0, 0]);
    expect(tiny).toMatchObject({ ok: false, error: expect.stringMatching(/1\/H/) });
  });
});

describe("points in the eye's plane (z_o = 0 through the eye)", () => {
  it('the example of the report: null, not [9.3e16, −6.0e16]', () => {
    expect(project([-3, 0, 4], [-2, 5, 0], [[20, -15, -9]])).toEqual([null]);
  });
  it('every point exactly in the plane is null, one a little in front of it is projected', () => {
    const i = fc.integer({ min: -1000, max: 1000 });
    const v3 = fc.tuple(i, i, i);
    fc.assert(
      fc.property(v3, v3, v3, (O, G, r) => {
        const d = [G[0] - O[0], G[1] - O[1], G[2] - O[2]];
        const c = [d[1] * r[2] - d[2] * r[1], d[2] * r[0] - d[0] * r[2], d[0] * r[1] - d[1] * r[0]]; // ⟂ d, exactly
        fc.pre(d.some((x) => x !== 0) && c.some((x) => x !== 0));
        const v = view(O, G);
        const inPlane = [O[0] + c[0], O[1] + c[1], O[2] + c[2]];
        const k = 1e-6 * Math.hypot(...c); // a little way along the view
        const H = Math.hypot(...d);
        const inFront = inPlane.map((x, j) => x + (k * d[j]) / H);
        const [a, b] = projectScenePoints([inPlane, inFront], v.T, v.H, O);
        expect(a).toBeNull();
        expect(b).not.toBeNull();
      }),
      { numRuns: 2000 },
    );
  });
});

describe('an eye a subnormal distance off the vertical', () => {
  it('T2 is still a rotation (cos² α + sin² α = 1) by the assignment’s α', () => {
    for (const [O, G] of [
      [
        [-1e-323, 1e-323, 0],
        [0, 0, 2],
      ],
      [
        [5e-324, 0, 3],
        [0, 0, 0],
      ],
      [
        [1e-310, -3e-310, 1],
        [0, 0, -1e10],
      ],
    ]) {
      const v = view(O, G);
      const [c, s] = [v.T2[0], v.T2[4]];
      expect(c * c + s * s).toBeCloseTo(1, 15);
      const x = G[0] - O[0],
        y = G[1] - O[1];
      expect(Math.atan2(s, c)).toBeCloseTo(Math.atan2(y, x), 12);
    }
  });
});
