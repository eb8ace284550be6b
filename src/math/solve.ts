// Systems of linear equations (assignment 1.4.2), by Gaussian elimination with partial pivoting.
export type SolveResult = { kind: 'unique'; solution: number[] } | { kind: 'none'; rank: number } | { kind: 'infinite'; rank: number };

/**
 * Solves A x = b for square A (rows of coefficients). A singular system is told apart by ranks:
 * rank(A) < rank([A | b]) has no solution, rank(A) = rank([A | b]) < n has infinitely many.
 */
export function solveLinearSystem(a: readonly (readonly number[])[], b: readonly number[]): SolveResult {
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
    if (Math.abs(m[p][c]) <= tol) continue;
    [m[rank], m[p]] = [m[p], m[rank]];
    for (let r = 0; r < n; r++) {
      if (r === rank) continue;
      const f = m[r][c] / m[rank][c];
      if (f !== 0) for (let j = c; j <= n; j++) m[r][j] -= f * m[rank][j];
    }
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
