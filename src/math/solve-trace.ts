// The steps of solveLinearSystem() (assignment 1.4.2) for #/vectors' step-through (issue 15):
// Gaussian elimination with partial pivoting on [A | b], one column at a time, as solve.ts does it
// (the same pivots and operations in the same order, so the same bits), then the solution or why
// there is none.
import { solveLinearSystem, type SolveResult } from './solve.ts';

export interface SolveColumn {
  col: number;
  /** The row the pivot is put in (the rank so far), or null when the column has no usable pivot. */
  row: number | null;
  /** The row it came from (the largest |entry| at or below `row`). */
  from: number;
  pivot: number;
  /** Row r minus factors[r] × the pivot row; null for the pivot row (and for every row of a skipped column). */
  factors: (number | null)[];
  /** [A | b] after this column. */
  rows: number[][];
}

export interface SolveTrace {
  start: number[][];
  /** Entries at or below it count as zero (1e-12 × the largest |entry|). */
  tol: number;
  columns: SolveColumn[];
  /** The pivots' columns, row by row (x_col = b_r / pivot_r). */
  pivotCol: number[];
  result: SolveResult;
}

/** The trace of solveLinearSystem(a, b) for a square a. */
export function solveTrace(a: readonly (readonly number[])[], b: readonly number[]): SolveTrace {
  const n = a.length;
  const m = a.map((row, i) => [...row, b[i]]);
  const start = m.map((r) => r.slice());
  let scale = 0;
  for (const row of m) for (const x of row) scale = Math.max(scale, Math.abs(x));
  const tol = 1e-12 * Math.max(scale, 1e-300);
  let rank = 0;
  const pivotCol: number[] = [];
  const columns: SolveColumn[] = [];
  for (let c = 0; c < n && rank < n; c++) {
    let p = rank;
    for (let r = rank + 1; r < n; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
    if (Math.abs(m[p][c]) <= tol) {
      columns.push({ col: c, row: null, from: p, pivot: m[p][c], factors: m.map(() => null), rows: m.map((r) => r.slice()) });
      continue;
    }
    [m[rank], m[p]] = [m[p], m[rank]];
    const factors: (number | null)[] = [];
    for (let r = 0; r < n; r++) {
      if (r === rank) {
        factors.push(null);
        continue;
      }
      const f = m[r][c] / m[rank][c];
      factors.push(f);
      if (f !== 0) for (let j = c; j <= n; j++) m[r][j] -= f * m[rank][j];
    }
    columns.push({ col: c, row: rank, from: p, pivot: m[rank][c], factors, rows: m.map((r) => r.slice()) });
    pivotCol.push(c);
    rank++;
  }
  return { start, tol, columns, pivotCol, result: solveLinearSystem(a, b) };
}
