// What lab 3's procedures compute, one item at a time, for the page's two walks: the crossings of a
// scanline with every edge's line (3.4, steps 11–14 of 3.6, as the fill in polygon-fill.ts takes
// them) and the point test edge by edge (3.3: a·x + b·y + c at V for each edge of polygon.ts).
// Kept apart from the fill and the test, which stay loops without records; the tests check that
// the two agree.
import { edgeValue, testPoint, type PolygonAnalysis, type PointRelation } from './polygon.ts';

/** Edge b_i against scanline y: where its line crosses it and what the fill does with it. */
export interface Crossing {
  /** The edge b_i (from V_i to V_i+1 of the edge table). */
  edge: number;
  /** The intersection of the edge's line with the scanline (null: a horizontal edge, skipped). */
  x: number | null;
  /** A left edge gives L (step 13), a right edge D (step 14); a horizontal one is skipped (step 11). */
  kind: 'L' | 'D' | 'horizontal';
  /** This edge gives the scanline's L (the largest left x) or D (the smallest right x). */
  wins: boolean;
}

/** Steps 11–14 of 3.6 on scanline y for the edges [a, b, c] of a clockwise convex polygon: each edge's x_i = (−b·y − c) / a and its kind. */
export function scanlineCrossings(edges: readonly (readonly number[])[], y: number): Crossing[] {
  const out: Crossing[] = edges.map(([ea, eb, ec], i) =>
    ea === 0
      ? { edge: i, x: null, kind: 'horizontal', wins: false }
      : { edge: i, x: (-eb * y - ec) / ea, kind: ea < 0 ? 'L' : 'D', wins: false },
  );
  const best = (kind: 'L' | 'D') => {
    let k = -1;
    out.forEach((c, i) => {
      if (c.kind !== kind || c.x === null) return;
      if (k < 0 || (kind === 'L' ? c.x > out[k].x! : c.x < out[k].x!)) k = i;
    });
    if (k >= 0) out[k].wins = true;
  };
  best('L');
  best('D');
  return out;
}

export type Sign = -1 | 0 | 1;

/** Edge b_i at V: its end points V_from → V_to, a, b, c and a·x + b·y + c at V. */
export interface EdgeTerm {
  edge: number;
  from: readonly [number, number];
  to: readonly [number, number];
  a: number;
  b: number;
  c: number;
  value: number;
  sign: Sign;
}

/** The walk's verdict: the point test's, or 'none' for a polygon that is not convex (3.3 decides only for a convex one). */
export type PointWalkVerdict = PointRelation | 'none';

/** Every edge of the table at V = (x, y), in the table's order (b0 … b_n−1). */
export function edgeTerms(a: PolygonAnalysis, x: number, y: number): EdgeTerm[] {
  const n = a.vertices.length;
  return a.edges.map((e, i) => {
    const value = edgeValue(e, x, y);
    return {
      edge: i,
      from: a.vertices[i],
      to: a.vertices[(i + 1) % n],
      a: e[0],
      b: e[1],
      c: e[2],
      value,
      sign: value > 0 ? 1 : value < 0 ? -1 : 0,
    };
  });
}

/** The verdict at the last step: testPoint's for a convex polygon, 'none' otherwise. */
export function walkVerdict(a: PolygonAnalysis, x: number, y: number): PointWalkVerdict {
  return a.convex ? testPoint(a.edges, x, y) : 'none';
}
