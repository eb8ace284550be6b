// Lab 7's checks: backFacing, the rear-polygon test of 7.1 for one triangle, and intensity, the
// ambient and diffuse intensity of (7.7). Expected answers come from src/view/backface.ts (the side
// of the face's plane, 4.9, with the plane of src/geometry/body.ts facePlane) and
// src/shading/illumination.ts illuminate (no specular or distance term, grey).
//
// An eye in the triangle's plane sees it edge-on: 4.9 counts that as not visible (true), and the
// check accepts false too, with a note (the angle test of 7.1 is 90° there, rounding decides).
// The generated cases keep the eye off the plane; the examples have one such eye.
import type { Arbitrary } from 'fast-check';
import type { CheckSpec } from '../types.ts';
import { facePlane } from '../../geometry/body.ts';
import { visibleFacesByPlane } from '../../view/backface.ts';
import { illuminate, defaultLighting } from '../../shading/illumination.ts';
import { boolean, closeNumber, fail, number, pass, valueOf } from '../compare.ts';

type V3 = [number, number, number];
type FaceCase = [V3, V3, V3, V3];
type Material = { Ia: number; ka: number; Ii: number; kd: number };
/** The case: N and L as small integer vectors, ka and kd in hundredths (all shrink to readable values); args() makes them what the function gets. */
type LightCase = [V3, V3, Material];

const ints = (fc: typeof import('fast-check'), r: number): Arbitrary<V3> => {
  const c = fc.integer({ min: -r, max: r });
  return fc.tuple(c, c, c);
};

/** The plane A B C D of triangle a b c (4.10; (A, B, C) = (b − a) × (c − a), out of a counter-clockwise face). */
function planeOf(a: V3, b: V3, c: V3): Float64Array | null {
  const out = new Float64Array(4);
  return facePlane([...a, ...b, ...c], [0, 1, 2], 0, out, 0) ? out : null;
}

/** O·R of (4.9) and whether it is zero up to rounding (the eye in the plane). */
function side(a: V3, b: V3, c: V3, eye: V3) {
  const p = planeOf(a, b, c)!;
  const r = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3];
  const terms = Math.abs(p[0] * eye[0]) + Math.abs(p[1] * eye[1]) + Math.abs(p[2] * eye[2]) + Math.abs(p[3]);
  return { p, r, edgeOn: Math.abs(r) <= 1e-9 * terms };
}

const rear = (a: V3, b: V3, c: V3, eye: V3) => visibleFacesByPlane(side(a, b, c, eye).p, eye)[0] === 0;

const backFacing: CheckSpec<FaceCase> = {
  name: 'backFacing',
  lab: 7,
  route: 'shading',
  signature: 'backFacing(a, b, c, eye)',
  starter: `// Lab 7: removing rear polygons (7.1).
// a, b, c are the vertices [x, y, z] of a triangle, counter-clockwise seen from outside the body
// (as the body files of 4.6 are written); eye is the eye O [x, y, z].
// Return true when the eye sees the triangle's back (a rear polygon), false when it sees its front:
// by the angle between the normal and the vector towards the eye (7.1), or by the side of the
// triangle's plane the eye is on (4.9; zero: not visible).
function backFacing(a, b, c, eye) {
  return false;
}
`,
  style: 'value',
  arbitrary: (fc) =>
    fc
      .tuple(ints(fc, 10), ints(fc, 10), ints(fc, 10), ints(fc, 20))
      .filter(([a, b, c, eye]) => !!planeOf(a, b, c) && !side(a, b, c, eye).edgeOn),
  examples: [
    // faces of the cube in (−1, 1) and the assignment's eye (1, 1, 3) of 5.3
    [
      [-1, -1, 1],
      [1, -1, 1],
      [1, 1, 1],
      [1, 1, 3],
    ], // the top, seen from above: front
    [
      [-1, -1, -1],
      [-1, 1, -1],
      [1, 1, -1],
      [1, 1, 3],
    ], // the bottom: back
    [
      [1, -1, -1],
      [1, 1, -1],
      [1, 1, 1],
      [1, 1, 3],
    ], // the side x = 1, the eye in its plane: edge-on
    // the eye below a plane that does not pass through the origin: O − a, not O alone
    [
      [-1, -1, 2],
      [1, -1, 2],
      [1, 1, 2],
      [0, 0, 1],
    ],
    [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
    ],
    [
      [0, 0, 0],
      [0, 1, 0],
      [1, 0, 0],
      [0, 0, -1],
    ], // the same triangle, clockwise order: front from below
  ],
  expected: ([a, b, c, eye]) => rear(a, b, c, eye),
  judge([a, b, c, eye], o) {
    const got = valueOf(o);
    const g = boolean(got);
    if (typeof g === 'string') return fail(g, got);
    const want = rear(a, b, c, eye);
    if (g === want) return pass(got);
    const s = side(a, b, c, eye);
    if (s.edgeOn)
      return pass(
        got,
        'An eye in the triangle’s plane sees it edge-on: 4.9 counts that as not visible (true), and false is accepted there too.',
      );
    const n = `n = (b − a) × (c − a) = (${s.p[0]}, ${s.p[1]}, ${s.p[2]})`;
    return fail(
      want
        ? `the eye is behind the triangle's plane (n·(O − a) = ${s.r} < 0, ${n} points out of the body): expected true`
        : `the eye is in front of the triangle's plane (n·(O − a) = ${s.r} > 0, ${n} points out of the body): expected false`,
      got,
    );
  },
};

const unit = (v: readonly number[]): V3 => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
};
const material = (m: Material): Material => ({ Ia: m.Ia, ka: m.ka / 100, Ii: m.Ii, kd: m.kd / 100 });
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Ours: illuminate at the origin with the light at L (so the unit vector towards it is L), ambient and diffuse only. */
function ourIntensity(N: V3, L: V3, m: Material): number {
  const out = [0, 0, 0];
  illuminate(out, { ...defaultLighting(L, [0, 0, 1]), ...m, specular: false, distance: false }, 0, 0, 0, N[0], N[1], N[2]);
  return out[0];
}

const intensity: CheckSpec<LightCase> = {
  name: 'intensity',
  lab: 7,
  route: 'shading',
  signature: 'intensity(N, L, {Ia, ka, Ii, kd})',
  starter: `// Lab 7: the intensity of a point by the ambient and diffuse parts of Phong's model (7.4).
// N is the unit normal of the surface, L the unit vector towards the light, both [x, y, z].
// Ia (0-255) and ka (0-1) are the ambient intensity and coefficient (7.5), Ii (0-255) and kd
// (0-1) the light's intensity and the diffuse coefficient (7.6).
// Return I = Ia ka + Ii kd (L.N) (7.7), the diffuse part 0 when L.N < 0 (the light is behind),
// and a result above 255 given 255 ("the maximum value is associated to that result").
function intensity(N, L, {Ia, ka, Ii, kd}) {
  return 0;
}
`,
  style: 'value',
  arbitrary: (fc) =>
    fc.tuple(
      ints(fc, 5).filter((v) => dot(v, v) > 0),
      ints(fc, 5).filter((v) => dot(v, v) > 0),
      fc.record({
        Ia: fc.integer({ min: 0, max: 255 }),
        ka: fc.integer({ min: 0, max: 100 }),
        Ii: fc.integer({ min: 0, max: 255 }),
        kd: fc.integer({ min: 0, max: 100 }),
      }),
    ),
  examples: [
    // the page's defaults: Ia = Ii = 255, ka = 0.2, kd = 0.8
    [[0, 0, 1], [0, 0, 1], { Ia: 255, ka: 20, Ii: 255, kd: 80 }], // the light along the normal: 255
    [[0, 0, 1], [1, 0, 1], { Ia: 255, ka: 20, Ii: 255, kd: 80 }], // 45°
    [[0, 0, 1], [1, 0, 0], { Ia: 255, ka: 20, Ii: 255, kd: 80 }], // 90°: ambient only
    [[0, 0, 1], [1, 0, -1], { Ia: 255, ka: 20, Ii: 255, kd: 80 }], // the light behind (L·N < 0): ambient only
    [[0, 1, 0], [0, -1, 0], { Ia: 100, ka: 50, Ii: 200, kd: 100 }],
    [[1, 1, 1], [1, 1, 1], { Ia: 255, ka: 100, Ii: 255, kd: 100 }], // 510: clamped to 255
    [[0, 0, 1], [0, 1, 1], { Ia: 0, ka: 0, Ii: 0, kd: 0 }],
  ],
  args: ([N, L, m]) => [unit(N), unit(L), material(m)],
  expected: ([N, L, m]) => ourIntensity(unit(N), unit(L), material(m)),
  judge([N, L, hundredths], o) {
    const m = material(hundredths);
    const got = valueOf(o);
    const g = number(got);
    if (typeof g === 'string') return fail(g, got);
    const [n, l] = [unit(N), unit(L)];
    const want = ourIntensity(n, l, m);
    if (closeNumber(g, want)) return pass(got);
    const ln = dot(n, l);
    const raw = m.Ia * m.ka + m.Ii * m.kd * ln;
    let why = `returned ${g}, expected ${want}`;
    if (g > 255) why += ': above 255 the result is 255 (7.4)';
    else if (ln < 0 && closeNumber(g, raw)) why += `: L·N = ${ln} < 0, the light is behind the surface and the diffuse part is 0 (7.6)`;
    else if (g === Math.round(want)) why += ': rounded; return I unrounded';
    return fail(why, got);
  },
};

export const specs: CheckSpec[] = [backFacing, intensity];
