// Lab 5's checks: viewMatrix, the view transformation T = T1 T2 T3 T4 T5 (5.2–5.6), and project,
// a scene point through T and the perspective division (5.9). Expected answers come from
// src/view/transform.ts and src/view/project.ts.
//
// Where the assignment leaves the answer open, the check accepts every answer it allows:
// - the eye straight above or below the gaze (x_g1 = y_g1 = 0): α of 5.3 is 0/0. We take α = 0;
//   any T that is a view transform for that eye passes (the eye to the origin, the gaze onto +z at
//   distance H, an orthonormal rotation with ours' handedness, det −1 because of T5), with a note.
//   For `project` the answer is then fixed only up to a turn about the view axis: a point at the
//   same distance from the centre of the projection plane as ours passes, with a note.
// - a point in the plane z_o = 0 through the eye (exactly, but rounding can put it on either side):
//   null or a finite answer pass.
import type { Arbitrary } from 'fast-check';
import type { CheckSpec } from '../types.ts';
import { matrixRows, viewTransform } from '../../view/transform.ts';
import { projectScenePoints } from '../../view/project.ts';
import {
  acceptPrinted,
  closeNumber,
  describe,
  fail,
  firstDifference,
  matrix,
  numberList,
  pass,
  REL,
  valueOf,
  withinPrinted,
} from '../compare.ts';

type V3 = [number, number, number];
type ViewCase = [V3, V3];
type ProjectCase = [V3, V3, V3];

/**
 * Coordinates: mostly small integers (cases shrink to readable ones), sometimes any number in
 * −10..10 at least 1e-3 from a whole number: no square of 1e-162 that underflows to 0, and no eye
 * 1e-14 off the vertical through the gaze (fast-check likes the bounds, 9.99999999999998).
 */
function vec(fc: typeof import('fast-check')): Arbitrary<V3> {
  const c = fc.oneof(
    { arbitrary: fc.integer({ min: -10, max: 10 }), weight: 3 },
    {
      arbitrary: fc.double({ min: -10, max: 10, noNaN: true }).filter((x) => Number.isInteger(x) || Math.abs(x - Math.round(x)) >= 1e-3),
      weight: 1,
    },
  );
  return fc.tuple(c, c, c);
}

const view = (eye: V3, gaze: V3) => {
  const v = viewTransform(eye, gaze);
  if (!v.ok) throw new Error(v.error); // the cases never have eye = gaze
  return v;
};
const sub = (a: readonly number[], b: readonly number[]): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: readonly number[]) => Math.hypot(a[0], a[1], a[2]);
const scaleOf = (...vs: readonly number[][]) => Math.max(1, ...vs.flat().map(Math.abs));

/** [x y z 1] M for a 4×4 of rows. */
const apply = (p: readonly number[], M: number[][]) => [0, 1, 2, 3].map((j) => p[0] * M[0][j] + p[1] * M[1][j] + p[2] * M[2][j] + M[3][j]);

/** Whether M is a view transform for this eye and gaze as the assignment defines one (any α). */
function isViewTransform(M: number[][], eye: V3, gaze: V3, H: number): boolean {
  const s = scaleOf(eye, gaze);
  const near = (a: number, b: number, k = 1) => closeNumber(a, b, REL, 1e-9 * k);
  if (![0, 1, 2].every((i) => near(M[i][3], 0)) || !near(M[3][3], 1)) return false;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) if (!near(dot(M[i].slice(0, 3), M[j].slice(0, 3)), i === j ? 1 : 0)) return false;
  const [a, b, c] = [M[0], M[1], M[2]];
  const det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  const o = apply(eye, M),
    g = apply(gaze, M);
  return near(det, -1) && [0, 1, 2].every((i) => near(o[i], 0, s)) && near(g[0], 0, s) && near(g[1], 0, s) && near(g[2], H, s);
}

const viewMatrix: CheckSpec<ViewCase> = {
  name: 'viewMatrix',
  lab: 5,
  route: 'projection',
  signature: 'viewMatrix(eye, gaze)',
  starter: `// Lab 5: the view transformation (5.1 to 5.6).
// eye O and gaze G are points [x, y, z] of the scene system (G is not O).
// Return T = T1 T2 T3 T4 T5 (5.6) as 4 rows of 4 numbers, for row vectors: A_o = A_s T (5.1).
//   T1 moves the origin to O (5.2), T2 turns by alpha about z (5.3), T3 by beta about y (5.4),
//   T4 by 90 degrees about z and T5 changes the sign of x (5.5).
// With the eye straight above or below the gaze, alpha of 5.3 is 0/0: take any alpha (we take 0).
function viewMatrix(eye, gaze) {
  return [
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
}
`,
  style: 'value',
  arbitrary: (fc) => fc.tuple(vec(fc), vec(fc)).filter(([e, g]) => viewTransform(e, g).ok),
  examples: [
    [
      [1, 1, 3],
      [0, 0, 0],
    ], // the assignment's eye for a body in (−1, 1), 5.3
    [
      [0, 0, 5],
      [0, 0, 0],
    ], // straight above the gaze: α undefined
    [
      [0, 0, -4],
      [0, 0, 1],
    ], // straight below
    [
      [3, -2, 1],
      [-1, 4, 2],
    ],
    [
      [0, -3, 0],
      [0, 0, 0],
    ], // x_g1 = 0: α = 90°
    [
      [-2, 0, 0],
      [0, 0, 0],
    ], // α = 180°
  ],
  expected: ([eye, gaze]) => matrixRows(view(eye, gaze).T),
  judge([eye, gaze], o) {
    const got = valueOf(o);
    const M = matrix(got, 4, 4, '4 rows of 4 numbers (T of 5.6)');
    if (typeof M === 'string') {
      const flat = Array.isArray(got) && got.length === 16 ? ': give T as 4 rows [[…], […], […], […]], not 16 numbers' : '';
      const straight = viewTransform(eye, gaze);
      const vertical =
        straight.ok && straight.vertical ? ' (the eye is straight above or below the gaze: α of 5.3 is 0/0 there, take any α, e.g. 0)' : '';
      return fail(M + flat + vertical, got);
    }
    const v = view(eye, gaze);
    const want = matrixRows(v.T);
    const at = firstDifference(M.flat(), want.flat());
    if (at < 0) return pass(got);
    if (v.vertical && isViewTransform(M, eye, gaze, v.H))
      return pass(
        got,
        'With the eye straight above or below the gaze, 5.3 leaves α undefined (0/0): your T takes another α than ours (α = 0) and is accepted, since it maps the eye to the origin and the gaze to (0 0 H) with the same handedness.',
      );
    const [r, c] = [Math.floor(at / 4), at % 4];
    let why = `T[${r}][${c}] is ${describe(M[r][c])}, expected ${want[r][c]}`;
    const tr = want[0].map((_, j) => want.map((row) => row[j]));
    // a pasted T is held to these answers within the precision it was printed with, as to ours
    const is = (alt: number[][]) =>
      firstDifference((withinPrinted(M, alt, (o.kind === 'value' && o.within) || null) as number[][]).flat(), alt.flat()) < 0;
    if (is(tr)) why += ': your T is transposed (5.1 uses row vectors, A_o = A_s T)';
    else if (is(want.map((row) => [-row[0], ...row.slice(1)]))) why += ': column 0 has the wrong sign; T5 (5.5) changes the sign of x';
    else if (v.vertical)
      why += ' (with the eye straight above or below the gaze any α is accepted, but this T is no view transform for it)';
    return fail(why, got);
  },
};

const inEyePlane = (eye: V3, gaze: V3, p: V3) => {
  const d = sub(p, eye);
  return len(d) > 0 && Math.abs(dot(d, sub(gaze, eye))) <= 1e-9 * len(d) * len(sub(gaze, eye)); // the eye itself is null, no doubt
};

const project: CheckSpec<ProjectCase> = {
  name: 'project',
  lab: 5,
  route: 'projection',
  signature: 'project(eye, gaze, point)',
  starter: `// Lab 5: the perspective projection of one point (5.7 to 5.10).
// eye O, gaze G and point are points [x, y, z] of the scene system (G is not O).
// Take the point to the eye system by T of 5.6 (A_o = A_s T, 5.1), then
//   x_p = x_o H / z_o, y_p = y_o H / z_o (5.9), H = |O - G| (5.8).
// Return [x_p, y_p], or null when the point is at or behind the eye (z_o <= 0).
function project(eye, gaze, point) {
  return [0, 0];
}
`,
  style: 'value',
  arbitrary: (fc) => fc.tuple(vec(fc), vec(fc), vec(fc)).filter(([e, g]) => viewTransform(e, g).ok),
  examples: [
    [
      [1, 1, 3],
      [0, 0, 0],
      [1, -1, 0],
    ], // the assignment's eye and a vertex of a square about the gaze, 5.3
    [
      [1, 1, 3],
      [0, 0, 0],
      [-1, -1, 0],
    ],
    [
      [1, 1, 3],
      [0, 0, 0],
      [0, 0, 0],
    ], // the gaze: the centre of the projection plane
    [
      [1, 1, 3],
      [0, 0, 0],
      [1, 1, 3],
    ], // the eye itself: null
    [
      [1, 1, 3],
      [0, 0, 0],
      [2, 2, 6],
    ], // behind the eye: null
    [
      [0, 0, 5],
      [0, 0, 0],
      [1, 2, 0],
    ], // straight above the gaze
    [
      [2, 0, 0],
      [0, 0, 0],
      [1, 1, 1],
    ], // H = 2
    [
      [0, 0, -3],
      [0, 0, 0],
      [1, 0, 1],
    ], // straight below
  ],
  expected: ([eye, gaze, p]) => {
    const v = view(eye, gaze);
    return projectScenePoints([p], v.T, v.H, eye)[0];
  },
  judge([eye, gaze, p], o) {
    const got = valueOf(o);
    const v = view(eye, gaze);
    const want = projectScenePoints([p], v.T, v.H, eye)[0];
    const edge = inEyePlane(eye, gaze, p);
    const xy = got === null ? null : numberList(got, 2, '[x_p, y_p] or null');
    if (typeof xy === 'string') return fail(xy + (want === null ? ' (the point is at or behind the eye: expected null)' : ''), got);
    if (edge && (xy === null || want === null))
      return xy === want
        ? pass(got)
        : pass(
            got,
            'A point in the plane z_o = 0 through the eye lies on neither side of it but for rounding: null and a number are both accepted there.',
          );
    if (want === null && xy === null) return pass(got);
    if (want === null) return fail('the point is at or behind the eye (z_o ≤ 0): expected null', got);
    if (xy === null) return fail('returned null, but the point is in front of the eye (z_o > 0)', got);
    // x_p = x_o H / z_o: a z_o small against |P − O| |G − O| magnifies rounding (any solution's)
    const d = sub(p, eye),
      g = sub(gaze, eye);
    const cond = (len(d) * len(g)) / Math.abs(dot(d, g));
    if (firstDifference(xy, want, Math.max(REL, 1e-13 * cond)) < 0) return pass(got);
    if (v.vertical && closeNumber(Math.hypot(xy[0], xy[1]), Math.hypot(want[0], want[1])))
      return pass(
        got,
        'With the eye straight above or below the gaze, 5.3 leaves α undefined: the picture is fixed only up to a turn about the view axis, so a point as far from the centre as ours is accepted.',
      );
    let why = `returned [${xy.join(', ')}], expected [${want.join(', ')}]`;
    if (v.H !== 1 && firstDifference(xy, [want[0] / v.H, want[1] / v.H]) < 0) why += ': 5.9 multiplies by H, x_p = x_o H / z_o';
    return fail(why, got);
  },
};

export const specs: CheckSpec[] = [acceptPrinted(viewMatrix), acceptPrinted(project)];
