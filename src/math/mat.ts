// Square matrices (3x3 and 4x4) stored row-major in Float64Array, for row vectors: v' = v M.
// A row-major M has the same memory layout as gl-matrix's column-major matrix of the same transform.
export type Mat = Float64Array;
export type ReadonlyMat = Readonly<Float64Array> | readonly number[];

/** The order n of an n×n matrix given by its n² entries. */
export function order(m: ArrayLike<number>): number {
  const n = Math.round(Math.sqrt(m.length));
  if (n * n !== m.length) throw new RangeError(`not a square matrix: ${m.length} entries`);
  return n;
}
export function create(n: number): Mat {
  return new Float64Array(n * n);
}
export function identity(n: number): Mat {
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; i++) out[i * n + i] = 1;
  return out;
}
export function fromRows(rows: readonly (readonly number[])[]): Mat {
  const n = rows.length;
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    if (rows[i].length !== n) throw new RangeError(`row ${i + 1} has ${rows[i].length} entries, expected ${n}`);
    for (let j = 0; j < n; j++) out[i * n + j] = rows[i][j];
  }
  return out;
}
export function toRows(m: ArrayLike<number>): number[][] {
  const n = order(m);
  const rows: number[][] = [];
  for (let i = 0; i < n; i++) rows.push(Array.from({ length: n }, (_, j) => m[i * n + j]));
  return rows;
}
export function add(out: Mat, a: ReadonlyMat, b: ReadonlyMat): Mat {
  for (let i = 0; i < a.length; i++) out[i] = a[i] + b[i];
  return out;
}
export function subtract(out: Mat, a: ReadonlyMat, b: ReadonlyMat): Mat {
  for (let i = 0; i < a.length; i++) out[i] = a[i] - b[i];
  return out;
}
export function scale(out: Mat, a: ReadonlyMat, s: number): Mat {
  for (let i = 0; i < a.length; i++) out[i] = a[i] * s;
  return out;
}
export function negate(out: Mat, a: ReadonlyMat): Mat {
  return scale(out, a, -1);
}
const scratch: Record<number, Float64Array> = { 3: new Float64Array(9), 4: new Float64Array(16) };

/** out = a b (out may alias a or b). No allocation for 3x3 and 4x4. */
export function multiply(out: Mat, a: ReadonlyMat, b: ReadonlyMat): Mat {
  const len = a.length;
  const n = len === 16 ? 4 : len === 9 ? 3 : order(a);
  const t = scratch[n] ?? (scratch[n] = new Float64Array(len));
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += a[i * n + k] * b[k * n + j];
      t[i * n + j] = s;
    }
  out.set(t);
  return out;
}
/** The product of several matrices in order: m1 m2 … mk (as T = T1 T2 T3 T4 T5). */
export function product(...ms: ReadonlyMat[]): Mat {
  const out = Float64Array.from(ms[0]);
  for (let i = 1; i < ms.length; i++) multiply(out, out, ms[i]);
  return out;
}
export function transpose(out: Mat, a: ReadonlyMat): Mat {
  const n = order(a);
  const t = new Float64Array(n * n);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) t[j * n + i] = a[i * n + j];
  out.set(t);
  return out;
}

/** Gaussian elimination with partial pivoting on a copy; returns the determinant. */
export function determinant(a: ReadonlyMat): number {
  const n = order(a);
  const m = Float64Array.from(a);
  let det = 1;
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r * n + c]) > Math.abs(m[p * n + c])) p = r;
    const pivot = m[p * n + c];
    if (pivot === 0) return 0;
    if (p !== c) {
      for (let j = 0; j < n; j++) {
        const t = m[c * n + j];
        m[c * n + j] = m[p * n + j];
        m[p * n + j] = t;
      }
      det = -det;
    }
    det *= pivot;
    for (let r = c + 1; r < n; r++) {
      const f = m[r * n + c] / pivot;
      for (let j = c; j < n; j++) m[r * n + j] -= f * m[c * n + j];
    }
  }
  return det;
}

/** Relative threshold under which a pivot counts as zero: the matrix is then singular. */
export const SINGULAR_TOLERANCE = 1e-12;

/** One pivot of Gauss–Jordan on [M | I] (gaussJordan's `each`): [M | I] as it is after the pivot. */
export interface PivotStep {
  /** The pivot's column. */
  col: number;
  /** The row the pivot came from before the swap with row `col` (partial pivoting: the largest |entry|). */
  from: number;
  pivot: number;
  /** Row r minus factors[r] × the pivot row (after it was divided by the pivot); null for the pivot row. */
  factors: (number | null)[];
  m: Float64Array;
  inv: Float64Array;
}

/** Swaps rows c and p of both m and inv (n columns each). */
function swapRows(m: Float64Array, inv: Float64Array, n: number, c: number, p: number): void {
  for (let j = 0; j < n; j++) {
    let t = m[c * n + j];
    m[c * n + j] = m[p * n + j];
    m[p * n + j] = t;
    t = inv[c * n + j];
    inv[c * n + j] = inv[p * n + j];
    inv[p * n + j] = t;
  }
}

/** Clears column c of every row but c (whose pivot is 1 by now) in m and inv; the factors used when `record`, else null. */
function eliminateColumn(m: Float64Array, inv: Float64Array, n: number, c: number, record: boolean): (number | null)[] | null {
  const factors: (number | null)[] | null = record ? [] : null;
  for (let r = 0; r < n; r++) {
    if (r === c) {
      factors?.push(null);
      continue;
    }
    const f = m[r * n + c];
    factors?.push(f);
    if (f === 0) continue;
    for (let j = 0; j < n; j++) {
      m[r * n + j] -= f * m[c * n + j];
      inv[r * n + j] -= f * inv[c * n + j];
    }
  }
  return factors;
}

/**
 * Gauss–Jordan elimination with partial pivoting on [a | I]: the inverse, or null when a pivot is
 * below SINGULAR_TOLERANCE times the largest entry (singularAt: its column) or an entry is not
 * finite (singularAt null). `each` sees every pivot (the #/vectors step-through); invert uses it.
 */
export function gaussJordan(a: ReadonlyMat, each?: (step: PivotStep) => void): { inv: Float64Array | null; singularAt: number | null } {
  const n = order(a);
  const m = Float64Array.from(a);
  const inv = identity(n);
  let big = 0;
  for (let i = 0; i < m.length; i++) big = Math.max(big, Math.abs(m[i]));
  if (!(big > 0) || !Number.isFinite(big)) return { inv: null, singularAt: 0 };
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r * n + c]) > Math.abs(m[p * n + c])) p = r;
    const pivot = m[p * n + c];
    if (Math.abs(pivot) <= SINGULAR_TOLERANCE * big) return { inv: null, singularAt: c };
    if (p !== c) swapRows(m, inv, n, c, p);
    for (let j = 0; j < n; j++) {
      m[c * n + j] /= pivot;
      inv[c * n + j] /= pivot;
    }
    const factors = eliminateColumn(m, inv, n, c, !!each);
    if (each) each({ col: c, from: p, pivot, factors: factors!, m, inv });
  }
  for (let i = 0; i < inv.length; i++) if (!Number.isFinite(inv[i])) return { inv: null, singularAt: null };
  return { inv, singularAt: null };
}

/**
 * The inverse by Gauss–Jordan elimination with partial pivoting, or null when the matrix is
 * singular (a pivot below SINGULAR_TOLERANCE times the largest entry): never Infinity entries.
 */
export function invert(out: Mat, a: ReadonlyMat): Mat | null {
  const { inv } = gaussJordan(a);
  if (!inv) return null;
  out.set(inv);
  return out;
}

/** Row vector times matrix: out = v M. */
export function rowTimes(out: Float64Array | number[], v: ArrayLike<number>, m: ReadonlyMat): Float64Array | number[] {
  const n = order(m);
  const t = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += v[k] * m[k * n + j];
    t[j] = s;
  }
  for (let j = 0; j < n; j++) out[j] = t[j];
  return out;
}
/** Matrix times column vector: out = M v (used by the barycentric solve of section 1.3). */
export function timesColumn(out: Float64Array | number[], m: ReadonlyMat, v: ArrayLike<number>): Float64Array | number[] {
  const n = order(m);
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += m[i * n + k] * v[k];
    t[i] = s;
  }
  for (let i = 0; i < n; i++) out[i] = t[i];
  return out;
}
export { multiply as mul, subtract as sub };
