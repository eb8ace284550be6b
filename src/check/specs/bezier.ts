// Lab 6's check: bezier, the curve's point at t by formulas (4) and (5) (or by (1) and (3), or de
// Casteljau: all give the same point). The expected answer is src/geometry/bezier.ts bezierPoint.
// Numbers are compared with a relative 1e-9 of the control polygon's size (the Bernstein weights
// are a convex combination, so rounding is relative to the largest coordinate, not to the point).
import type { Arbitrary } from 'fast-check';
import type { CheckSpec } from '../types.ts';
import { bezierPoint, tValues } from '../../geometry/bezier.ts';
import { ABS, acceptPrinted, closeNumber, fail, kindOf, numberList, pass, REL, valueOf } from '../compare.ts';

type V3 = [number, number, number];
type BezierCase = [V3[], number];

function point(fc: typeof import('fast-check')): Arbitrary<V3> {
  const c = fc.oneof(
    { arbitrary: fc.integer({ min: -100, max: 100 }), weight: 3 },
    { arbitrary: fc.double({ min: -100, max: 100, noNaN: true }), weight: 1 },
  );
  return fc.tuple(c, c, c);
}

/** Steps of t from 0.5: t = 0.5 + k / 2000 (k = −1000 … 1000), so a failing t shrinks to 0.5 or to a short decimal near it. */
const T_STEPS = 1000;
function tValue(fc: typeof import('fast-check')): Arbitrary<number> {
  const steps = fc.integer({ min: -T_STEPS, max: T_STEPS }).map(
    (k) => (T_STEPS + k) / (2 * T_STEPS),
    (t) => {
      const k = Math.round((t as number) * 2 * T_STEPS) - T_STEPS;
      if (typeof t !== 'number' || (T_STEPS + k) / (2 * T_STEPS) !== t) throw new Error('not a step of t');
      return k;
    },
  );
  return fc.oneof({ arbitrary: fc.constantFrom(0.5, 0, 1), weight: 1 }, { arbitrary: steps, weight: 4 });
}

const size = (points: readonly V3[]) => Math.max(0, ...points.flat().map(Math.abs));

const bezier: CheckSpec<BezierCase> = {
  name: 'bezier',
  lab: 6,
  route: 'bezier',
  signature: 'bezier(points, t)',
  starter: `// Lab 6: a point of the Bezier curve (6.2).
// points are the n + 1 control points [[x, y, z], ...] (n = points.length - 1, the degree),
// t is a number from 0 to 1.
// Return p(t) = sum of r_i b_i,n(t) for i = 0..n (4), as [x, y, z], with the Bernstein polynomials
//   b_i,n(t) = n! / (i! (n - i)!) t^i (1 - t)^(n - i)   (5)
// (or by the weight functions f_i,n of (1) and (3): the same point).
function bezier(points, t) {
  return points[0];
}
`,
  style: 'value',
  arbitrary: (fc) => fc.tuple(fc.array(point(fc), { minLength: 2, maxLength: 9 }), tValue(fc)),
  examples: [
    // a cubic as in Figure 1 of 6.2, at the assignment's steps of t (6.3)
    [
      [
        [0, 0, 0],
        [1, 3, 0],
        [3, 3, 1],
        [4, 0, 2],
      ],
      0.01,
    ],
    [
      [
        [0, 0, 0],
        [1, 3, 0],
        [3, 3, 1],
        [4, 0, 2],
      ],
      0.5,
    ],
    // the ends: p(0) = r_0, p(1) = r_n (0^0 = 1)
    [
      [
        [0, 0, 0],
        [1, 3, 0],
        [3, 3, 1],
        [4, 0, 2],
      ],
      0,
    ],
    [
      [
        [0, 0, 0],
        [1, 3, 0],
        [3, 3, 1],
        [4, 0, 2],
      ],
      1,
    ],
    // degree 1: the segment
    [
      [
        [1, 2, 3],
        [5, -2, 7],
      ],
      0.25,
    ],
    // degree 4 and 8: binomials that are not n (C(4, 2) = 6, C(8, 4) = 70)
    [
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 5, 0],
        [0, 0, 1],
        [2, 2, 2],
      ],
      0.3,
    ],
    [
      [
        [0, 0, 0],
        [1, 1, 0],
        [2, 0, 1],
        [3, 1, 0],
        [4, 10, 0],
        [5, 1, 1],
        [6, 0, 0],
        [7, 1, 1],
        [8, 0, 0],
      ],
      0.6,
    ],
  ],
  expected: ([points, t]) => bezierPoint(points, t),
  judge([points, t], o) {
    const got = valueOf(o);
    const xyz = numberList(got, 3, 'a point [x, y, z]');
    if (typeof xyz === 'string') return fail(xyz, got);
    const want = bezierPoint(points, t);
    const s = size(points);
    const at = [0, 1, 2].findIndex((i) => !closeNumber(xyz[i], want[i], REL, ABS, s));
    if (at < 0) return pass(got);
    let why = `${'xyz'[at]} is ${xyz[at]}, expected ${want[at]}`;
    if (t === 0) why += ': p(0) is the first control point (0^0 = 1 in (5))';
    else if (t === 1) why += ': p(1) is the last control point (0^0 = 1 in (5))';
    else why += ` (degree n = ${points.length - 1}, ${points.length} control points)`;
    return fail(why, got);
  },
};

export const specs: CheckSpec[] = [acceptPrinted(bezier)];

type CurveCase = [V3[], number];
const short = (t: number) => String(Number(t.toPrecision(12)));

/**
 * Paste mode of lab 6 (not a check of its own): a program's whole curve, one point a line for
 * t = 0, step, …, 1 at the page's step (6.3), compared point by point with bezierPoint. The case is
 * [control points, step].
 */
export const bezierCurveCheck: CheckSpec<CurveCase> = acceptPrinted<CurveCase>({
  name: 'bezier',
  lab: 6,
  route: 'bezier',
  signature: 'bezier(points, t) for t = 0, step, …, 1',
  starter: bezier.starter,
  style: 'value',
  arbitrary: (fc) => fc.tuple(fc.array(point(fc), { minLength: 2, maxLength: 9 }), fc.constantFrom(0.5, 0.25, 0.1)),
  examples: [],
  call: ([points, step]) => `bezier(${JSON.stringify(points)}, t) for t = 0, ${short(step)}, …, 1`,
  expected: ([points, step]) => tValues(step).reduce<V3[]>((out, t) => (out.push(bezierPoint(points, t)), out), []),
  judge([points, step], o) {
    const got = valueOf(o);
    const ts = tValues(step);
    const n = ts.length;
    const steps = `t = 0, ${short(step)}, …, 1 (the page’s step), one point "x y z" a line`;
    if (!Array.isArray(got)) return fail(`returned ${kindOf(got)}, expected the ${n} points of the curve for ${steps}`, got);
    if (got.length !== n)
      return fail(`${got.length} ${got.length === 1 ? 'point' : 'points'} printed, expected the ${n} of the curve for ${steps}`, got);
    const s = size(points);
    for (let k = 0; k < n; k++) {
      const xyz = numberList(got[k], 3, 'a point [x, y, z]', `line ${k + 1}`);
      if (typeof xyz === 'string') return fail(xyz, got);
      const want = bezierPoint(points, ts[k]);
      const at = [0, 1, 2].findIndex((i) => !closeNumber(xyz[i], want[i], REL, ABS, s));
      if (at >= 0)
        return fail(
          `the point for t = ${short(ts[k])} (line ${k + 1}) is [${xyz.join(', ')}], expected [${want.join(', ')}]: ${'xyz'[at]} differs (degree n = ${points.length - 1}, ${points.length} control points)`,
          got,
        );
    }
    return pass(got);
  },
});
