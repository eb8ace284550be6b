// Bezier curves of any degree n from n + 1 control points in 3D (assignment 6), evaluated three ways
// that agree: Bernstein polynomials (formulas 4 and 5), Bezier weight functions f_{i,n} by the
// recursion (3) over the vectors a_i of the control polygon (formula 1), and de Casteljau.
// No factorials: binomials come from a Pascal row (exact up to n = 56), and beyond n = 500 the
// Bernstein terms are formed in log space, so high degrees neither overflow nor underflow.
export type BezierMethod = 'bernstein' | 'weights' | 'casteljau';
export const BEZIER_METHODS: readonly BezierMethod[] = ['bernstein', 'weights', 'casteljau'];
export const METHOD_LABELS: Record<BezierMethod, string> = {
  bernstein: 'Bernstein polynomials (4), (5)',
  weights: 'weight functions f_i,n (1), (3)',
  casteljau: 'de Casteljau',
};
/** The assignment's step of t (6.3, step 3). */
export const DEFAULT_STEP = 0.01;

/** A control point (x y z); a 2D point [x, y] is read with z = 0. */
export type ControlPoint = readonly number[];

/** Above this degree the Bernstein terms are formed as exp(ln C + i ln t + (n−i) ln(1−t)). */
const LOG_DEGREE = 500;

let pascalN = -1;
let pascal = new Float64Array(0);
let logN = -1;
let logBinom = new Float64Array(0);

/** The binomial coefficients C(n, 0..n) as one row of Pascal's triangle (cached for the last n). */
export function binomialRow(n: number): Float64Array {
  if (!Number.isInteger(n) || n < 0) throw new RangeError(`degree must be a whole number ≥ 0, not ${n}`);
  if (n > 1029) throw new RangeError(`C(${n}, ${n >> 1}) does not fit a double; use logBinomialRow`);
  if (n !== pascalN) {
    const row = new Float64Array(n + 1);
    row[0] = 1;
    for (let k = 1; k <= n; k++) {
      row[k] = 1;
      for (let j = k - 1; j > 0; j--) row[j] += row[j - 1]; // C(k, j) = C(k-1, j) + C(k-1, j-1)
    }
    pascal = row;
    pascalN = n;
  }
  return pascal;
}

/** ln C(n, 0..n) by the multiplicative formula C(n, i) = C(n, i-1) · (n - i + 1) / i, in logs. */
function logBinomialRow(n: number): Float64Array {
  if (n !== logN) {
    logBinom = new Float64Array(n + 1);
    for (let i = 1; i <= n; i++) logBinom[i] = logBinom[i - 1] + Math.log(n - i + 1) - Math.log(i);
    logN = n;
  }
  return logBinom;
}

/** b_{i,n}(t) = n! / (i! (n-i)!) · t^i (1-t)^(n-i), formula (5); 0 outside 0 ≤ i ≤ n. */
export function bernstein(i: number, n: number, t: number): number {
  if (i < 0 || i > n) return 0;
  const out = bernsteinBasis(n, t, new Float64Array(n + 1));
  return out[i];
}

/** All b_{0..n,n}(t) of formula (5) into out (length ≥ n + 1). */
export function bernsteinBasis(n: number, t: number, out: Float64Array): Float64Array {
  const s = 1 - t;
  if (n > LOG_DEGREE) {
    const logC = logBinomialRow(n);
    const lt = Math.log(t),
      ls = Math.log(s);
    for (let i = 0; i <= n; i++) {
      // i·ln t with i = 0 and t = 0 would be 0·(−∞) = NaN: those factors are 1.
      const e = logC[i] + (i > 0 ? i * lt : 0) + (n - i > 0 ? (n - i) * ls : 0);
      out[i] = Math.exp(e);
    }
    return out;
  }
  // out[i] = t^i first, then times (1-t)^(n-i) from the right, then times C(n, i).
  const C = binomialRow(n);
  let p = 1;
  for (let i = 0; i <= n; i++) {
    out[i] = p;
    p *= t;
  }
  let q = 1;
  for (let i = n; i >= 0; i--) {
    out[i] *= q * C[i];
    q *= s;
  }
  return out;
}

/**
 * The Bezier weight functions f_{0..n,n}(t) by the recursion (3):
 * f_{i,n} = (1-t) f_{i,n-1} + t f_{i-1,n-1}, with f_{0,0} = 1, f_{k+1,k} = 0, f_{-1,k} = 1.
 * Built row by row, k = 0..n, in place (each row is a convex combination, so it stays in [0, 1]).
 */
export function weightFunctions(n: number, t: number, out: Float64Array): Float64Array {
  const s = 1 - t;
  out[0] = 1; // f_{0,0}
  for (let k = 1; k <= n; k++) {
    out[k] = 0; // f_{k,k-1} = 0
    for (let i = k; i >= 1; i--) out[i] = s * out[i] + t * out[i - 1];
    out[0] = s * out[0] + t * 1; // f_{-1,k-1} = 1, so f_{0,k} = 1
  }
  return out;
}

/** One weight function f_{i,n}(t), the recursion (3) with its base cases. */
export function weightFunction(i: number, n: number, t: number): number {
  if (i < 0) return 1; // f_{-1,k} = 1 (and every f_{i,k} with i < 0 is 1, since f_{0,k} = 1)
  if (i > n) return 0; // f_{k+1,k} = 0
  return weightFunctions(n, t, new Float64Array(n + 1))[i];
}

/** The vectors a_i of formula (1): a_0 = r_0, a_i = r_i − r_{i−1} (flat xyz, 3(n+1) numbers). */
export function controlVectors(points: readonly ControlPoint[]): Float64Array {
  const a = new Float64Array(points.length * 3);
  for (let i = 0; i < points.length; i++) {
    for (let c = 0; c < 3; c++) {
      const v = points[i][c] ?? 0;
      a[i * 3 + c] = i === 0 ? v : v - (points[i - 1][c] ?? 0);
    }
  }
  return a;
}

/** Flat xyz copy of the control points (2D points get z = 0). */
export function flatPoints(points: readonly ControlPoint[]): Float64Array {
  const r = new Float64Array(points.length * 3);
  for (let i = 0; i < points.length; i++) for (let c = 0; c < 3; c++) r[i * 3 + c] = points[i][c] ?? 0;
  return r;
}

/**
 * A curve ready to evaluate many times: keeps the control points, the vectors a_i and scratch,
 * so that evaluating a point allocates nothing. Call `setPoints` when the control polygon changes.
 */
export class BezierCurve {
  private r: Float64Array = new Float64Array(0);
  private a: Float64Array = new Float64Array(0);
  private w = new Float64Array(0);
  private scratch = new Float64Array(0);
  n = -1;

  constructor(points: readonly ControlPoint[] = []) {
    this.setPoints(points);
  }

  setPoints(points: readonly ControlPoint[]): void {
    this.n = points.length - 1;
    this.r = flatPoints(points);
    this.a = controlVectors(points);
    if (this.w.length < points.length) this.w = new Float64Array(points.length);
    if (this.scratch.length < points.length * 3) this.scratch = new Float64Array(points.length * 3);
  }

  /** p(t) by the chosen method into out[offset..offset+2]. */
  point(t: number, method: BezierMethod, out: Float64Array | number[], offset = 0): void {
    const n = this.n;
    if (n < 0) throw new RangeError('a Bezier curve needs at least one control point');
    let x = 0,
      y = 0,
      z = 0;
    if (method === 'casteljau') {
      // Repeated linear interpolation of the polygon's legs, one coordinate at a time.
      const q = this.scratch,
        r = this.r,
        s = 1 - t;
      for (let c = 0; c < 3; c++) {
        for (let i = 0; i <= n; i++) q[i] = r[i * 3 + c];
        for (let k = n; k > 0; k--) for (let i = 0; i < k; i++) q[i] = s * q[i] + t * q[i + 1];
        if (c === 0) x = q[0];
        else if (c === 1) y = q[0];
        else z = q[0];
      }
    } else {
      const w = method === 'bernstein' ? bernsteinBasis(n, t, this.w) : weightFunctions(n, t, this.w);
      const v = method === 'bernstein' ? this.r : this.a; // formula (4) sums r_i, formula (1) a_i
      for (let i = 0; i <= n; i++) {
        const wi = w[i],
          j = i * 3;
        x += v[j] * wi;
        y += v[j + 1] * wi;
        z += v[j + 2] * wi;
      }
    }
    out[offset] = x;
    out[offset + 1] = y;
    out[offset + 2] = z;
  }

  /** The curve sampled at `params` (see tValues) as flat xyz. */
  sample(params: Float64Array, method: BezierMethod, out = new Float64Array(params.length * 3)): Float64Array {
    for (let k = 0; k < params.length; k++) this.point(params[k], method, out, k * 3);
    return out;
  }
}

/** The smallest step of t accepted (a million points): a practical limit, not a numerical one. */
export const MIN_STEP = 1e-6;

/** Checks a step of t: it must be a number in (0, 1]; returns a message otherwise. */
export function stepProblem(step: number): string | null {
  if (!Number.isFinite(step) || !(step > 0) || step > 1) return `the step of t must be in (0, 1], not ${step}`;
  if (step < MIN_STEP) return `the step of t must be at least ${MIN_STEP} (at most a million points), not ${step}`;
  return null;
}

/** t = 0, step, 2·step, …, 1: t = 1 is included exactly once (also when 1 is no multiple of step). */
export function tValues(step = DEFAULT_STEP): Float64Array {
  const problem = stepProblem(step);
  if (problem) throw new RangeError(problem);
  const tol = 1e-9;
  const m = Math.floor(1 / step + tol); // the last k with k·step ≤ 1 (up to rounding)
  const lastIsOne = Math.abs(m * step - 1) <= tol;
  const out = new Float64Array(lastIsOne ? m + 1 : m + 2);
  for (let k = 0; k <= m; k++) out[k] = k * step;
  out[out.length - 1] = 1; // exactly 1, never 0.9999999999
  return out;
}

/** p(t) of the curve through these control points by one method (convenience; allocates). */
export function bezierPoint(points: readonly ControlPoint[], t: number, method: BezierMethod = 'bernstein'): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  new BezierCurve(points).point(t, method, out);
  return out;
}

/** The curve for t = 0, step, …, 1 as [x, y, z] rows (what `icg bezier` prints). */
export function bezierCurve(
  points: readonly ControlPoint[],
  step = DEFAULT_STEP,
  method: BezierMethod = 'bernstein',
): [number, number, number][] {
  if (points.length < 2) throw new RangeError('a Bezier curve needs at least two control points');
  const flat = new BezierCurve(points).sample(tValues(step), method);
  const rows: [number, number, number][] = [];
  for (let k = 0; k < flat.length; k += 3) rows.push([flat[k], flat[k + 1], flat[k + 2]]);
  return rows;
}

/**
 * The largest difference between the three methods over the sampled t: the largest |Δx|, |Δy| or
 * |Δz| between any two of them (0 for exact arithmetic; a few ulps in practice).
 */
export function maxMethodDifference(curve: BezierCurve, params: Float64Array): number {
  const p = [new Float64Array(3), new Float64Array(3), new Float64Array(3)];
  let worst = 0;
  for (let k = 0; k < params.length; k++) {
    for (let m = 0; m < 3; m++) curve.point(params[k], BEZIER_METHODS[m], p[m]);
    for (let c = 0; c < 3; c++) {
      worst = Math.max(worst, Math.abs(p[0][c] - p[1][c]), Math.abs(p[0][c] - p[2][c]), Math.abs(p[1][c] - p[2][c]));
    }
  }
  return worst;
}
