// The steps of barycentric() (section 1.3) for #/vectors' step-through: the matrix
// [A B C] and the right side T, its determinant, the row replaced by t1 + t2 + t3 = 1 when it is
// singular, the inverse by Gauss–Jordan one pivot at a time (as mat.invert computes it: the same
// pivots, the same operations in the same order, so the same bits) and t = inverse · T term by term.
import * as mat from './mat.ts';
import { barycentric, replaceRowByOne, type BarycentricResult } from './barycentric.ts';

/** One pivot of Gauss–Jordan on [M | I], as mat.invert does it: [M | I] after it, as rows. */
export interface GaussJordanPivot extends Omit<mat.PivotStep, 'm' | 'inv'> {
  left: number[][];
  right: number[][];
}

export interface InvertTrace {
  pivots: GaussJordanPivot[];
  /** The column where no usable pivot was found (|pivot| ≤ SINGULAR_TOLERANCE × the largest entry), or null. */
  singularAt: number | null;
  /** The inverse, or null exactly when mat.invert returns null. */
  inverse: number[][] | null;
}

const rowsOf = (m: ArrayLike<number>, n: number) => Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => m[i * n + j]));

/** mat.invert's Gauss–Jordan elimination (mat.gaussJordan), recording [M | I] after each pivot. */
export function invertTrace(a: mat.ReadonlyMat): InvertTrace {
  const n = mat.order(a);
  const pivots: GaussJordanPivot[] = [];
  const r = mat.gaussJordan(a, ({ m, inv, ...p }) => pivots.push({ ...p, left: rowsOf(m, n), right: rowsOf(inv, n) }));
  return { pivots, singularAt: r.singularAt, inverse: r.inv ? rowsOf(r.inv, n) : null };
}

/** The row replacement of section 1.3 as barycentric() makes it. */
export interface RowReplacement {
  /** The equation's scale: k t1 + k t2 + k t3 = k, k a power of two near the largest |entry| (1 for coordinates near 1). */
  k: number;
  /** |det| of the matrix with row 0, 1, 2 replaced; the largest wins (the first of equals). */
  dets: number[];
  row: number;
  matrix: number[][];
  rhs: number[];
}

export interface BarycentricTrace {
  /** barycentric()'s own answer: the walk's numbers end on it. */
  result: Extract<BarycentricResult, { ok: true }>;
  /** [Ax Bx Cx; Ay By Cy; Az Bz Cz] and T. */
  matrix: number[][];
  rhs: number[];
  /** mat.determinant of the matrix. */
  det: number;
  /** Gauss–Jordan on the matrix itself (it stops at singularAt when the matrix is singular). */
  first: InvertTrace;
  replacement: RowReplacement | null;
  /** Gauss–Jordan on the matrix that is inverted: the replaced one, else `first`. */
  solved: InvertTrace;
  inverse: number[][];
  /** t_i = Σ_j inverse[i][j] · rhs_j: terms[i][j] the products, in the order timesColumn adds them. */
  terms: number[][];
  t: number[];
  /** t1 + t2 + t3. */
  sum: number;
}

/** The trace of barycentric(A, B, C, T), or null when it gives no coordinates (a degenerate triangle, overflow). */
export function barycentricTrace(
  A: readonly number[],
  B: readonly number[],
  C: readonly number[],
  T: readonly number[],
): BarycentricTrace | null {
  const result = barycentric(A, B, C, T);
  if (!result.ok) return null;
  const matrix = [0, 1, 2].map((i) => [A[i], B[i], C[i]]);
  const rhs = [T[0], T[1], T[2]];
  const m = mat.fromRows(matrix);
  const first = invertTrace(m);
  let replacement: RowReplacement | null = null;
  let solved = first;
  let usedRhs = rhs;
  if (!first.inverse) {
    const rep = replaceRowByOne(m, rhs);
    usedRhs = rep.rhs;
    replacement = { k: rep.k, dets: rep.dets, row: rep.row, matrix: rowsOf(rep.matrix, 3), rhs: usedRhs };
    const used = rep.matrix;
    solved = invertTrace(used);
  }
  const inverse = solved.inverse!;
  const terms = inverse.map((r) => r.map((x, j) => x * usedRhs[j]));
  const t = terms.map((r) => r.reduce((s, x) => s + x, 0));
  return { result, matrix, rhs, det: mat.determinant(m), first, replacement, solved, inverse, terms, t, sum: t[0] + t[1] + t[2] };
}
