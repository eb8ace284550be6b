// Lab 3's point test (3.3, step 7 of 3.6) edge by edge in words, the page's second walk over the
// terms of src/raster/polygon-trace.ts: for edge b_i of the edge table (the order used, clockwise
// once analysed) its coefficients a, b, c (3.1) and the value a·x + b·y + c at V, with its sign. The
// edges go clockwise, so a value < 0 is the inner side of b_i, > 0 the outer side (then V is
// outside: 3.3) and 0 its line; the last step's verdict is the page's, testPoint of the raster core.
// A polygon that is not convex is walked all the same (its edges in the order the page uses), but
// 3.3 gives it no verdict.
import { pointMessage, type PolygonAnalysis } from '../../raster/polygon.ts';
import { edgeTerms, walkVerdict, type EdgeTerm, type Sign } from '../../raster/polygon-trace.ts';
import { formatNumber } from '../../math/common.ts';

/** Whether the walk has edges to step through: '' when it has, otherwise why not (in words). */
export function whyNoWalk(a: PolygonAnalysis | null): string {
  if (!a) return 'Close the polygon to test V edge by edge.';
  if (a.shape === 'too-few' || a.shape === 'collinear') return `No point test: the polygon is degenerate (${a.reason}).`;
  return '';
}

const num = (v: number) => formatNumber(v);
const term = (v: number) => (v < 0 ? `(${num(v)})` : num(v));
const pt = (q: readonly [number, number]) => `(${num(q[0])}, ${num(q[1])})`;
const names = (ts: EdgeTerm[]) => ts.map((t) => `b${t.edge}`).join(', ');

/** What a sign says for an edge, in a few words (the table's last column). */
export function sideWords(sign: Sign, convex: boolean): string {
  if (sign < 0) return 'inner side';
  if (sign === 0) return 'on the line';
  return convex ? 'outer side: V outside' : 'outer side';
}

/** The line under the controls: which sign means what, for this polygon. */
export function legend(a: PolygonAnalysis): string {
  if (!a.convex)
    return 'The polygon is not convex, and criterion 3.3 decides only for a convex polygon, so the page gives V no verdict. The values are shown all the same: < 0 (green) is the inner side of an edge’s line, > 0 (red) its outer side, which here does not make V outside, 0 (orange) on the line.';
  return 'The edges go clockwise (the order of the table), so a·x + b·y + c < 0 (green) is the inner side of the edge, > 0 (red) its outer side: then V is outside (3.3), and 0 (orange) is on the edge’s line.';
}

/** Step i's sentence: the edge, a, b, c, the value at V worked out and its side; the last step adds the verdict. */
export function stepSentence(a: PolygonAnalysis, x: number, y: number, i: number): string {
  const ts = edgeTerms(a, x, y),
    t = ts[i],
    n = ts.length;
  const j = (i + 1) % n;
  const head =
    `Edge b${i} (${i + 1} of ${n}), V${i} ${pt(t.from)} → V${j} ${pt(t.to)}: a = ${num(t.a)}, b = ${num(t.b)}, c = ${num(t.c)}; ` +
    `at V = (${num(x)}, ${num(y)}): ${term(t.a)}·${term(x)} + ${term(t.b)}·${term(y)} + ${term(t.c)} = ${num(t.value)}`;
  let side: string;
  if (t.sign < 0) side = ` < 0: V is on the inner side of b${i}.`;
  else if (t.sign === 0) side = ` = 0: V is on the line of b${i}.`;
  else if (!a.convex)
    side = ` > 0: V is on the outer side of the line of b${i} (the polygon is not convex, so that does not make V outside).`;
  else {
    const first = ts.findIndex((u) => u.sign > 0) === i;
    side = ` > 0: V is on the outer side of b${i}, so V is outside (3.3)${first ? '' : ', as at an earlier edge'}.`;
  }
  return i === n - 1 ? `${head}${side} ${verdictSentence(a, x, y)}` : `${head}${side}`;
}

/** The verdict at the last step, in the words the page prints (pointMessage), with the edges that decide it. */
export function verdictSentence(a: PolygonAnalysis, x: number, y: number): string {
  const ts = edgeTerms(a, x, y);
  const v = walkVerdict(a, x, y);
  if (v === 'none') {
    const pos = ts.filter((t) => t.sign > 0);
    const would = pos.length ? `applied anyway it would say outside (> 0 at ${names(pos)})` : 'applied anyway no value is > 0';
    return `No verdict: the polygon is not convex and criterion 3.3 holds only for a convex polygon (${would}); the page does not test V.`;
  }
  if (v === 'outside') return `Verdict: a value > 0 at ${names(ts.filter((t) => t.sign > 0))}: ${pointMessage(v)}`;
  if (v === 'edge') return `Verdict: no value > 0, = 0 at ${names(ts.filter((t) => t.sign === 0))}: ${pointMessage(v)}`;
  return `Verdict: every value < 0 (3.4): ${pointMessage(v)}`;
}
