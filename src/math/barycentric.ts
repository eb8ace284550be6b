// Barycentric coordinates of T in triangle ABC by the matrix inverse of section 1.3.
import * as mat from './mat.ts';
import * as vec3 from './vec3.ts';

export type BarycentricResult =
  | {
      ok: true;
      t: [number, number, number];
      /** Which row of the matrix was replaced by t1 + t2 + t3 = 1 (0 = x, 1 = y, 2 = z), or null. */
      replacedRow: number | null;
      /** T lies in the plane of the triangle. */
      inPlane: boolean;
      /** T lies in the plane and inside the triangle (or on its border). */
      inside: boolean;
    }
  | {
      ok: false;
      error: string;
      /** Why: a degenerate triangle, or numbers that overflow or underflow float64 on the way. */
      reason: BarycentricFailure;
    };

export type BarycentricFailure = 'degenerate' | 'overflow' | 'underflow';

const TOL = 1e-9;
/** The smallest normal double: below it a product has lost its precision. */
const MIN_NORMAL = 2 ** -1022;
const TOO_LARGE = 'the coordinates are too large to compute with: the products of section 1.3 overflow float64';
const TOO_SMALL = 'the coordinates are too small to compute with: the products of section 1.3 underflow float64';
const fail = (reason: BarycentricFailure, error: string): BarycentricResult => ({ ok: false, reason, error });
const allFinite = (v: ArrayLike<number>) => Array.prototype.every.call(v, Number.isFinite) as boolean;

/**
 * The assignment's fallback for a singular [A B C]: replace the problematic row by t1 + t2 + t3 = 1.
 * The row to replace is the one whose replacement leaves the best-conditioned matrix (largest |det|;
 * `dets` has each row's). The equation is written k t1 + k t2 + k t3 = k with k a power of two at
 * the coordinates' scale (exact, the same equation), so a triangle 1e-50 across is not singular next
 * to the 1s.
 */
export function replaceRowByOne(
  m: mat.ReadonlyMat,
  rhs: readonly number[],
): { k: number; dets: number[]; row: number; matrix: Float64Array; rhs: number[] } {
  const big = Math.max(...Array.from(m, Math.abs));
  const k = big > 0 ? 2 ** Math.round(Math.log2(big)) : 1;
  const dets: number[] = [];
  let best = -1,
    row = 0,
    matrix = Float64Array.from(m);
  for (let r = 0; r < 3; r++) {
    const cand = Float64Array.from(m);
    cand[r * 3] = k;
    cand[r * 3 + 1] = k;
    cand[r * 3 + 2] = k;
    const d = Math.abs(mat.determinant(cand));
    dets.push(d);
    if (d > best) {
      best = d;
      row = r;
      matrix = cand;
    }
  }
  const out = rhs.slice();
  out[row] = k;
  return { k, dets, row, matrix, rhs: out };
}

export function barycentric(A: vec3.ReadonlyVec3, B: vec3.ReadonlyVec3, C: vec3.ReadonlyVec3, T: vec3.ReadonlyVec3): BarycentricResult {
  const e1 = vec3.subtract(vec3.create(), B, A);
  const e2 = vec3.subtract(vec3.create(), C, A);
  const n = vec3.cross(vec3.create(), e1, e2);
  const size = Math.max(vec3.length(e1), vec3.length(e2));
  if (![A, B, C, T].every(allFinite)) return fail('overflow', 'the coordinates must be finite numbers');
  // Overflow and underflow first: they make every triangle look degenerate (n = 0 or ∞).
  if (!allFinite(e1) || !allFinite(e2) || !allFinite(n) || !Number.isFinite(size * size)) return fail('overflow', TOO_LARGE);
  if (size > 0 && 1e-12 * size * size < MIN_NORMAL) return fail('underflow', TOO_SMALL);
  if (!(size > 0) || vec3.length(n) <= 1e-12 * size * size)
    return fail('degenerate', 'the triangle is degenerate: its vertices lie on one line');
  // The matrix [Ax Bx Cx; Ay By Cy; Az Bz Cz] of section 1.3.
  const m = mat.fromRows([
    [A[0], B[0], C[0]],
    [A[1], B[1], C[1]],
    [A[2], B[2], C[2]],
  ]);
  const rhs = [T[0], T[1], T[2]];
  let inv = mat.invert(mat.create(3), m);
  let replacedRow: number | null = null;
  let used = m;
  let usedRhs = rhs;
  if (!inv) {
    const rep = replaceRowByOne(m, rhs);
    replacedRow = rep.row;
    used = rep.matrix;
    usedRhs = rep.rhs;
    inv = mat.invert(mat.create(3), used);
    if (!inv) return fail('degenerate', 'the triangle is degenerate: no row replacement makes the system solvable');
  }
  const t = mat.timesColumn([0, 0, 0], inv, usedRhs) as number[];
  if (!allFinite(t) || !allFinite(inv)) return fail('overflow', TOO_LARGE);
  // Does t1 A + t2 B + t3 C = T with t1 + t2 + t3 = 1 hold? Then T is in the plane.
  const back = [0, 1, 2].map((i) => t[0] * A[i] + t[1] * B[i] + t[2] * C[i]);
  // relative to the points' own size (a triangle 1e-50 across is judged at its scale, not at 1)
  const scaleT = Math.max(vec3.length(A), vec3.length(B), vec3.length(C), vec3.length(T), size);
  const residual = Math.hypot(back[0] - T[0], back[1] - T[1], back[2] - T[2]);
  const inPlane = Math.abs(t[0] + t[1] + t[2] - 1) <= 1e-7 && residual <= 1e-7 * scaleT;
  const inside = inPlane && t.every((x) => x >= -TOL);
  return { ok: true, t: [t[0], t[1], t[2]], replacedRow, inPlane, inside };
}
