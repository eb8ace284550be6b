// The steps of solveLinearSystem() (assignment 1.4.2) for #/vectors' step-through:
// Gaussian elimination with partial pivoting on [A | b], one column at a time, as solve.ts does it
// (the same pivots and operations in the same order, so the same bits), then the solution or why
// there is none.
import { solveLinearSystem, type EliminationStep, type SolveResult } from './solve.ts';

/** A column of the elimination, with [A | b] after it copied. */
export type SolveColumn = Omit<EliminationStep, 'tol' | 'rows'> & { rows: number[][] };

export interface SolveTrace {
  start: number[][];
  /** Entries at or below it count as zero (1e-12 × the largest |entry|). */
  tol: number;
  columns: SolveColumn[];
  /** The pivots' columns, row by row (x_col = b_r / pivot_r). */
  pivotCol: number[];
  result: SolveResult;
}

/** The trace of solveLinearSystem(a, b) for a square a: its own elimination, seen column by column. */
export function solveTrace(a: readonly (readonly number[])[], b: readonly number[]): SolveTrace {
  const start = a.map((row, i) => [...row, b[i]]);
  const columns: SolveColumn[] = [];
  const pivotCol: number[] = [];
  let tol = 0; // solve.ts's tolerance, as every column reports it (a square system has at least one)
  const result = solveLinearSystem(a, b, ({ tol: t, rows, ...step }) => {
    tol = t;
    columns.push({ ...step, rows: rows.map((r) => r.slice()) });
    if (step.row !== null) pivotCol.push(step.col);
  });
  return { start, tol, columns, pivotCol, result };
}
