// The words and the small matrices of #/vectors' walks, from the traces of barycentric()
// (src/math/barycentric-trace.ts) and of solveLinearSystem() (src/math/solve-trace.ts): no DOM, so the unit tests read them as they are.
import type { BarycentricTrace, GaussJordanPivot } from '../../math/barycentric-trace.ts';
import type { BarycentricResult } from '../../math/barycentric.ts';
import type { SolveTrace, SolveColumn } from '../../math/solve-trace.ts';
import type { SolveResult } from '../../math/solve.ts';
import { formatNumber } from '../../math/common.ts';

/** A number as the walk prints it (five significant digits, never NaN: the trace is finite). */
export const num = (x: number): string => formatNumber(x, 5);
const vec = (v: readonly number[]) => `(${v.map(num).join(', ')})`;
const XYZ = 'xyz';

/** A small matrix of a step: its rows, a bar before column `split`, the highlighted row and column. */
export interface MatView {
  caption: string;
  rows: number[][];
  split?: number;
  hiRow?: number;
  hiCol?: number;
}

export interface WalkStep {
  /** A short name for the readout and the tests: system, det, replace, pivot1 … pivot3, solve, check. */
  name: string;
  title: string;
  mats: MatView[];
  /** The step's equations, one a line. */
  lines: string[];
  /** What the live region reads (without "Step i of n"). */
  sentence: string;
}

/** The page's verdict on T (the walk's last step says the same words). */
export function baryVerdict(r: Extract<BarycentricResult, { ok: true }>): string {
  return !r.inPlane
    ? 'T does not lie in the plane of the triangle.'
    : `T lies in the plane of the triangle, ${r.inside ? 'inside' : 'outside'} the triangle.`;
}

const term = (a: number, x: string) => `${num(a)}·${x}`;
/** "− f" for row r − f × the pivot row, "+ |f|" for a negative f. */
const minus = (f: number) => (f < 0 ? `+ ${num(-f)}` : `− ${num(f)}`);
const ts = ['t1', 't2', 't3'];

function pivotStep(p: GaussJordanPivot, last: boolean, name: string): WalkStep {
  const c = p.col + 1;
  const swap =
    p.from !== p.col
      ? `rows ${p.from + 1} and ${c} swapped (the largest |entry| of column ${c} is in row ${p.from + 1})`
      : `no swap (row ${c} has the largest |entry| of column ${c})`;
  const others = p.factors
    .map((f, r) => (f === null ? '' : f === 0 ? `row ${r + 1} has 0 there already` : `row ${r + 1} ${minus(f)} × row ${c}`))
    .filter(Boolean);
  const lines = [`column ${c}: ${swap}`, `pivot ${num(p.pivot)}: row ${c} ÷ ${num(p.pivot)}`, others.join('; ')];
  if (last) lines.push(`the left half is now I, so the right half is ${name}⁻¹`);
  return {
    name: `pivot${c}`,
    title: `Gauss–Jordan, pivot ${c} of 3`,
    mats: [
      {
        caption: `[${name === 'M' ? 'M' : 'A B C'} | I] after pivot ${c}`,
        rows: p.left.map((r, i) => [...r, ...p.right[i]]),
        split: 3,
        hiRow: p.col,
        hiCol: p.col,
      },
    ],
    lines,
    sentence: `${name}⁻¹ by Gauss–Jordan, column ${c}: ${swap}; pivot ${num(p.pivot)}, row ${c} divided by it; ${others.join('; ')}.${last ? ` The left half is I: the right half is ${name}⁻¹.` : ''}`,
  };
}

/** The walk's steps for a trace: the system, det, (the row replacement,) three pivots, t = M⁻¹ T, the check. */
export function baryWalk(tr: BarycentricTrace, P: readonly (readonly number[])[]): WalkStep[] {
  const { matrix, rhs, det, first, replacement: rep, solved, inverse, t, result } = tr;
  const steps: WalkStep[] = [];
  const eqs = matrix.map((row, i) => `${row.map((a, j) => term(a, ts[j])).join(' + ')} = ${num(rhs[i])}`);
  steps.push({
    name: 'system',
    title: 'The system T = t1·A + t2·B + t3·C',
    mats: [{ caption: '[A B C | T]', rows: matrix.map((r, i) => [...r, rhs[i]]), split: 3 }],
    lines: eqs,
    sentence: `the system T = t1·A + t2·B + t3·C, A, B and C the columns of the matrix: ${eqs.join('; ')}.`,
  });
  const singular = first.inverse === null;
  const detLine = singular
    ? `det [A B C] = ${num(det)}: singular (Gauss–Jordan finds no usable pivot in column ${(first.singularAt ?? 0) + 1}), so a row is replaced by t1 + t2 + t3 = 1`
    : `det [A B C] = ${num(det)} ≠ 0: invertible, t = [A B C]⁻¹ T`;
  steps.push({
    name: 'det',
    title: 'Its determinant',
    mats: [{ caption: '[A B C]', rows: matrix, hiCol: singular ? (first.singularAt ?? undefined) : undefined }],
    lines: [detLine],
    sentence: `${detLine}.`,
  });
  const name = rep ? 'M' : '[A B C]';
  if (rep) {
    const xyz = XYZ[rep.row];
    const cands = rep.dets.map((d, r) => `the ${XYZ[r]} row: |det| = ${num(d)}`);
    const eq =
      rep.k === 1
        ? 't1 + t2 + t3 = 1'
        : `${num(rep.k)}·t1 + ${num(rep.k)}·t2 + ${num(rep.k)}·t3 = ${num(rep.k)} (t1 + t2 + t3 = 1 at the coordinates' scale)`;
    steps.push({
      name: 'replace',
      title: `The ${xyz} row replaced by t1 + t2 + t3 = 1`,
      mats: [{ caption: '[M | right side]', rows: rep.matrix.map((r, i) => [...r, rep.rhs[i]]), split: 3, hiRow: rep.row }],
      lines: [`replacing ${cands.join(', ')}`, `the ${xyz} row gives the largest |det|: it becomes ${eq}`],
      sentence: `replacing ${cands.join(', ')}; the ${xyz} row gives the largest |det|, so it becomes ${eq}: the matrix M.`,
    });
  }
  solved.pivots.forEach((p, i) => steps.push(pivotStep(p, i === solved.pivots.length - 1, name)));
  const rhsName = rep ? 'the right side' : 'T';
  const used = rep ? rep.rhs : rhs;
  const sums = t.map((x, i) => `${ts[i]} = ${inverse[i].map((a, j) => `${num(a)}·${num(used[j])}`).join(' + ')} = ${num(x)}`);
  steps.push({
    name: 'solve',
    title: `t = ${name}⁻¹ · ${rhsName}`,
    mats: [
      { caption: `${name}⁻¹`, rows: inverse },
      { caption: rhsName, rows: used.map((x) => [x]) },
    ],
    lines: sums,
    sentence: `t = ${name}⁻¹ times ${rhsName}, each t_i row i times the column: ${sums.join('; ')}.`,
  });
  const back = [0, 1, 2].map((i) => t[0] * P[0][i] + t[1] * P[1][i] + t[2] * P[2][i]);
  const neg = t.map((x, i) => [x, i] as const).filter(([x]) => x < 0 && result.inPlane && !result.inside);
  const why = !result.inPlane
    ? rep
      ? `t1·A + t2·B + t3·C = ${vec(back)} is not T = ${vec(P[3])}`
      : `the sum is not 1`
    : result.inside
      ? 'all t_i ≥ 0'
      : neg.map(([x, i]) => `${ts[i]} = ${num(x)} < 0`).join(', ');
  const checks = [`t1 + t2 + t3 = ${num(tr.sum)}`, `t1·A + t2·B + t3·C = ${vec(back)}`, `${why}: ${baryVerdict(result)}`];
  steps.push({
    name: 'check',
    title: 'The check and the verdict',
    mats: [{ caption: 't', rows: t.map((x) => [x]) }],
    lines: checks,
    sentence: `${checks.join('; ')}`,
  });
  return steps;
}

/** The page's words for the solution of 1.4.2 (`f` prints a number); the walk's last step ends on them. */
export function solveText(r: SolveResult, f: (x: number) => string): string {
  if (r.kind === 'unique') return `[x y z] = [${r.solution.map((x) => f(x)).join(' ')}]`;
  if (r.kind === 'none') return 'The system is singular and inconsistent: it has no solution.';
  return `The system is singular: it has infinitely many solutions (rank ${r.rank}).`;
}

function columnStep(c: SolveColumn, rank: number, tol: number): WalkStep {
  const k = c.col + 1;
  const head = `column ${k} (${XYZ[c.col]})`;
  if (c.row === null) {
    const line = `${head}: no usable pivot (every |entry| from row ${rank + 1} down is at most ${num(tol)}): skipped, the rank stays ${rank}`;
    return {
      name: `col${k}`,
      title: `Elimination, ${head}`,
      mats: [{ caption: '[A | b]', rows: c.rows, split: 3, hiCol: c.col }],
      lines: [line],
      sentence: `${line}.`,
    };
  }
  const r = c.row + 1;
  const swap =
    c.from !== c.row
      ? `rows ${c.from + 1} and ${r} swapped (the largest |entry| of the column is in row ${c.from + 1})`
      : `no swap (row ${r} has the largest |entry|)`;
  const others = c.factors
    .map((f, i) => (f === null ? '' : f === 0 ? `row ${i + 1} has 0 there already` : `row ${i + 1} ${minus(f)} × row ${r}`))
    .filter(Boolean)
    .join('; ');
  const lines = [`${head}: ${swap}`, `pivot ${num(c.pivot)} in row ${r}`, others];
  return {
    name: `col${k}`,
    title: `Elimination, ${head}`,
    mats: [{ caption: `[A | b] after column ${k}`, rows: c.rows, split: 3, hiRow: c.row, hiCol: c.col }],
    lines,
    sentence: `${head}: ${swap}; pivot ${num(c.pivot)}; ${others}.`,
  };
}

/** The walk through 1.4.2: the system, one step per column, the solution (or why there is none). */
export function solveWalk(tr: SolveTrace): WalkStep[] {
  const eqs = tr.start.map(
    (row) =>
      `${row
        .slice(0, 3)
        .map((a, j) => term(a, XYZ[j]))
        .join(' + ')} = ${num(row[3])}`,
  );
  const steps: WalkStep[] = [
    {
      name: 'system',
      title: 'The system [A | b]',
      mats: [{ caption: '[A | b]', rows: tr.start, split: 3 }],
      lines: eqs,
      sentence: `the system, its coefficients and right sides as [A | b]: ${eqs.join('; ')}.`,
    },
  ];
  let rank = 0;
  for (const c of tr.columns) {
    steps.push(columnStep(c, rank, tr.tol));
    if (c.row !== null) rank++;
  }
  const rows = tr.columns.at(-1)!.rows;
  const r = tr.result;
  const lines =
    r.kind === 'unique'
      ? tr.pivotCol.map((c, i) => `${XYZ[c]} = ${num(rows[i][3])} / ${num(rows[i][c])} = ${num(r.solution[c])}`)
      : r.kind === 'none'
        ? rows.slice(rank).map((row, i) => `row ${rank + i + 1}: 0·x + 0·y + 0·z = ${num(row[3])}`)
        : [`rank ${r.rank} < 3: the rows below the pivots read 0 = 0`];
  lines.push(solveText(r, num));
  steps.push({
    name: 'solution',
    title: 'The solution',
    mats: [{ caption: '[A | b] eliminated', rows, split: 3 }],
    lines,
    sentence: `${lines.join('; ')}`,
  });
  return steps;
}
