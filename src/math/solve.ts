// Systems of linear equations (assignment 1.4.2), by Gaussian elimination with partial pivoting.
export type SolveResult = { kind: 'unique'; solution: number[] } | { kind: 'none'; rank: number } | { kind: 'infinite'; rank: number };

/** One column of the elimination (solveLinearSystem's `each`): [A | b] as it is after it. */
export interface EliminationStep {
  col: number;
  /** The row the pivot is put in (the rank so far), or null when the column has no usable pivot. */
  row: number | null;
  /** The row it came from (the largest |entry| at or below the rank so far). */
  from: number;
  pivot: number;
  /** Row r minus factors[r] × the pivot row; null for the pivot row (and for every row of a skipped column). */
  factors: (number | null)[];
  /** Entries at or below it count as zero (1e-12 × the largest |entry|). */
  tol: number;
  rows: readonly (readonly number[])[];
}

/** Clears column c of every row of [A | b] but the pivot row; the factors used when `record`, else null. */
function eliminateColumn(m: number[][], pivotRow: number, c: number, record: boolean): (number | null)[] | null {
  const n = m.length;
  const factors: (number | null)[] | null = record ? [] : null;
  for (let r = 0; r < n; r++) {
    if (r === pivotRow) {
      factors?.push(null);
      continue;
    }
    const f = m[r][c] / m[pivotRow][c];
    factors?.push(f);
    if (f !== 0) for (let j = c; j <= n; j++) m[r][j] -= f * m[pivotRow][j];
  }
  return factors;
}

/**
 * Solves A x = b for square A (rows of coefficients). A singular system is told apart by ranks:
 * rank(A) < rank([A | b]) has no solution, rank(A) = rank([A | b]) < n has infinitely many.
 * `each` sees every column of the elimination (the #/vectors step-through).
 */
export function solveLinearSystem(
  a: readonly (readonly number[])[],
  b: readonly number[],
  each?: (step: EliminationStep) => void,
): SolveResult {
  const n = a.length;
  const m = a.map((row, i) => [...row, b[i]]);
  let scale = 0;
  for (const row of m) for (const x of row) scale = Math.max(scale, Math.abs(x));
  const tol = 1e-12 * Math.max(scale, 1e-300);
  let rank = 0;
  const pivotCol: number[] = [];
  for (let c = 0; c < n && rank < n; c++) {
    let p = rank;
    for (let r = rank + 1; r < n; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
    if (Math.abs(m[p][c]) <= tol) {
      each?.({ col: c, row: null, from: p, pivot: m[p][c], factors: m.map(() => null), tol, rows: m });
      continue;
    }
    [m[rank], m[p]] = [m[p], m[rank]];
    const factors = eliminateColumn(m, rank, c, !!each);
    each?.({ col: c, row: rank, from: p, pivot: m[rank][c], factors: factors!, tol, rows: m });
    pivotCol.push(c);
    rank++;
  }
  for (let r = rank; r < n; r++) if (Math.abs(m[r][n]) > tol * 1e3) return { kind: 'none', rank };
  if (rank < n) return { kind: 'infinite', rank };
  const x = new Array<number>(n);
  for (let r = 0; r < n; r++) x[pivotCol[r]] = m[r][n] / m[r][pivotCol[r]];
  return { kind: 'unique', solution: x };
}

/** The assignment's input: 12 numbers a1 b1 c1 d1 … for a_i x + b_i y + c_i z = d_i. */
export function solveThreeEquations(k: readonly number[]): SolveResult {
  if (k.length !== 12) throw new RangeError(`expected 12 numbers, got ${k.length}`);
  const a = [0, 1, 2].map((i) => [k[4 * i], k[4 * i + 1], k[4 * i + 2]]);
  const b = [0, 1, 2].map((i) => k[4 * i + 3]);
  return solveLinearSystem(a, b);
}
