// Convex polygon of assignment 3: edge equations (3.1), orientation (3.2), point test (3.3, 3.4).
// Coordinates are the assignment's window coordinates (y up). A vertex (x, y) with integer x, y
// is the centre of pixel (x, y), like the end points of a line; WebGL gets (x + 0.5, y + 0.5).
// The scanline fill (3.4) is in polygon-fill.ts.

export type Point = readonly [number, number];
/** Edge b_i as the coefficients [a, b, c] of a·x + b·y + c = 0. */
export type EdgeCoefficients = [number, number, number];

/**
 * Formula (3.1) with step 5 of 3.6: b_i = V_i × V_{i+1} with h = 1, i.e.
 * a = y_i − y_{i+1}, b = −x_i + x_{i+1}, c = x_i·y_{i+1} − x_{i+1}·y_i; the last edge closes to V_0.
 */
export function edgeCoefficients(vertices: readonly Point[]): EdgeCoefficients[] {
  const n = vertices.length;
  const out: EdgeCoefficients[] = [];
  if (n < 2) return out;
  for (let i = 0; i < n; i++) {
    const [x0, y0] = vertices[i],
      [x1, y1] = vertices[(i + 1) % n];
    out.push([y0 - y1, -x0 + x1, x0 * y1 - x1 * y0]);
  }
  return out;
}

/** V · b = a·x + b·y + c (section 2.3): < 0 below / inside, 0 on the line, > 0 above / outside. */
export function edgeValue(e: readonly number[], x: number, y: number): number {
  return e[0] * x + e[1] * y + e[2];
}

/** The values V_j · b_i of criterion (3.2), j = i + 2 (mod n), for each edge i. */
export function orientationCriterion(
  vertices: readonly Point[],
  edges: readonly EdgeCoefficients[] = edgeCoefficients(vertices),
): number[] {
  const n = vertices.length;
  return edges.map((e, i) => edgeValue(e, vertices[(i + 2) % n][0], vertices[(i + 2) % n][1]));
}

/**
 * Criterion (3.2): the order is clockwise when V_{i+2} · b_i < 0 for every edge. We accept a value
 * of 0 (V_{i+2} on the line of b_i: three vertices on one straight side) as long as at least one
 * value is negative and none is positive, so a vertex in the middle of a side does not flip the answer.
 */
export function isClockwise(vertices: readonly Point[]): boolean {
  if (vertices.length < 3) return false;
  const k = orientationCriterion(vertices);
  return k.every((v) => v <= 0) && k.some((v) => v < 0);
}

/** Twice the signed area (shoelace); negative for a clockwise order in y-up coordinates. */
export function signedArea2(vertices: readonly Point[]): number {
  let s = 0;
  for (let i = 0, n = vertices.length; i < n; i++) {
    const [x0, y0] = vertices[i],
      [x1, y1] = vertices[(i + 1) % n];
    s += x0 * y1 - x1 * y0;
  }
  return s;
}

export type PointRelation = 'inside' | 'outside' | 'edge';

/**
 * Relation of point (x, y) to a convex polygon with clockwise edges, (3.3)/(3.4) and step 7 of
 * 3.6: outside if some a·x + b·y + c > 0; otherwise on the edge if some value is 0; inside.
 */
export function testPoint(edges: readonly (readonly number[])[], x: number, y: number): PointRelation {
  let onEdge = false;
  for (const e of edges) {
    const v = edgeValue(e, x, y);
    if (v > 0) return 'outside';
    if (v === 0) onEdge = true;
  }
  return onEdge ? 'edge' : 'inside';
}

/** What the assignment prints for the point test. */
export function pointMessage(r: PointRelation): string {
  return r === 'inside'
    ? 'POINT V IS INSIDE OF POLYGON !'
    : r === 'outside'
      ? 'POINT V IS OUTSIDE OF POLYGON !'
      : 'POINT V IS ON THE EDGE OF POLYGON !';
}

/**
 * The fill rule, the one WebGL uses here: a point exactly on edge b_i belongs to the polygon when
 * b_i is a left edge (y_i < y_{i+1}, i.e. a < 0 in a clockwise polygon) or a bottom edge
 * (horizontal, traversed right to left in clockwise order: a = 0, b < 0). Right and top edges do
 * not own their points. This is the "top-left rule" of Direct3D / Vulkan, stated there in y-down
 * screen coordinates; in the assignment's y-up window coordinates it reads bottom-left (measured on
 * SwiftShader: a square with corners at pixel centres (10,10) and (20,20) fills x, y = 10 … 19).
 * Two polygons sharing an edge traverse it in opposite directions, so exactly one of them owns
 * it: no gaps and no pixel painted twice.
 */
export function ownsEdge(e: readonly number[]): boolean {
  return e[0] < 0 || (e[0] === 0 && e[1] < 0);
}

/** Brute-force version of the fill rule for one pixel (for tests and the naive benchmark). */
export function coversPixel(edges: readonly (readonly number[])[], x: number, y: number): boolean {
  for (const e of edges) {
    const v = edgeValue(e, x, y);
    if (v > 0 || (v === 0 && !ownsEdge(e))) return false;
  }
  return edges.length >= 3;
}

export type PolygonShape = 'convex' | 'not-convex' | 'collinear' | 'too-few';

export interface PolygonAnalysis {
  /** The vertices in the order used: clockwise when that could be established. */
  vertices: Point[];
  /** Edge coefficients for `vertices`. */
  edges: EdgeCoefficients[];
  /** Criterion (3.2) values V_{i+2} · b_i for `vertices` (all ≤ 0 for a convex clockwise polygon). */
  criterion: number[];
  /** Whether the input order was clockwise. */
  clockwise: boolean;
  /** The input order was reversed (and the edges recomputed), as section 3.2 prescribes. */
  reversed: boolean;
  convex: boolean;
  shape: PolygonShape;
  /** Why the polygon is not a fillable convex polygon (empty when it is). */
  reason: string;
  /** Number of repeated consecutive vertices that were dropped (a double click, say). */
  dropped: number;
  /** source[k] is the index in the input of `vertices[k]`: V_k of the table is the input's source[k]-th vertex. */
  source: number[];
}

const label = (i: number) => `V${i}`;

/**
 * Everything the page and the CLI say about a polygon: drops repeated consecutive vertices,
 * names degenerate input (fewer than three distinct vertices, all on one line), decides convexity
 * (every vertex on the inner side of, or on, every edge line) and orientation (criterion 3.2 for a
 * convex polygon, the sign of the area otherwise), and reverses a counter-clockwise order.
 * Every vertex and edge named in `reason` is named as in the order used (`vertices`), the order of
 * the edge table, not the input order.
 */
export function analysePolygon(input: readonly Point[]): PolygonAnalysis {
  const pts: Point[] = [],
    src: number[] = [];
  input.forEach((p, i) => {
    const last = pts[pts.length - 1];
    if (!last || last[0] !== p[0] || last[1] !== p[1]) {
      pts.push([p[0], p[1]]);
      src.push(i);
    }
  });
  while (pts.length > 1 && pts[0][0] === pts[pts.length - 1][0] && pts[0][1] === pts[pts.length - 1][1]) {
    pts.pop();
    src.pop();
  }
  const dropped = input.length - pts.length;
  const result = (reverse: boolean, shape: PolygonShape, reason: string, clockwise: boolean, reversed: boolean): PolygonAnalysis => {
    const vertices = reverse ? [...pts].reverse() : pts,
      source = reverse ? [...src].reverse() : src;
    const edges = edgeCoefficients(vertices);
    return {
      vertices,
      edges,
      criterion: vertices.length >= 3 ? orientationCriterion(vertices, edges) : [],
      clockwise,
      reversed,
      convex: shape === 'convex',
      shape,
      reason,
      dropped,
      source,
    };
  };
  if (pts.length < 3) return result(false, 'too-few', 'fewer than three distinct vertices', false, false);
  const [ox, oy] = pts[0];
  let collinear = true;
  for (let i = 1; i < pts.length && collinear; i++)
    for (let j = i + 1; j < pts.length; j++)
      if ((pts[i][0] - ox) * (pts[j][1] - oy) - (pts[i][1] - oy) * (pts[j][0] - ox) !== 0) {
        collinear = false;
        break;
      }
  if (collinear) return result(false, 'collinear', 'all vertices lie on one line', false, false);

  const n = pts.length;
  const area = signedArea2(pts);
  const cwByArea = area < 0;
  // Not convex: the (area-wise) clockwise order is used, and the reason names its vertices.
  const notConvex = (why: (order: readonly Point[]) => string): PolygonAnalysis => {
    const rev = !cwByArea && area !== 0;
    return result(rev, 'not-convex', why(rev ? [...pts].reverse() : pts), cwByArea, rev);
  };
  const same = (p: Point, q: Point) => p[0] === q[0] && p[1] === q[1];
  for (let i = 0; i < n; i++)
    for (let j = i + 1; j < n; j++)
      if (same(pts[i], pts[j]))
        return notConvex((o) => {
          for (let a = 0; a < n; a++)
            for (let b = a + 1; b < n; b++) if (same(o[a], o[b])) return `not convex: ${label(b)} repeats ${label(a)}`;
          return 'not convex: a vertex repeats';
        });

  const edges = edgeCoefficients(pts);
  let pos = false,
    neg = false;
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      const v = edgeValue(edges[i], pts[j][0], pts[j][1]);
      if (v > 0) pos = true;
      if (v < 0) neg = true;
    }
  if (!pos) return result(false, 'convex', '', true, false);
  if (!neg) return result(true, 'convex', '', false, true);
  // Name one witness: the first vertex on the outer side of an edge of the order used.
  return notConvex((o) => {
    const e = edgeCoefficients(o);
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n; j++)
        if (edgeValue(e[i], o[j][0], o[j][1]) > 0)
          return `not convex: ${label(j)} lies outside the line of edge ${label(i)}→${label((i + 1) % n)}`;
    return 'not convex';
  });
}

const edgeList = (ix: number[]) => `edge${ix.length > 1 ? 's' : ''} ${ix.map((i) => `b${i}`).join(', ')}`;

/**
 * What criterion (3.2) says about the order used, in words: whether it holds (and where a value is
 * 0), or which edges break it (V_i+2 · b_i > 0: the polygon turns the other way at V_i+1, so it is
 * not convex), and whether the list was reversed (section 3.2). For a polygon with three or more
 * distinct vertices not all on one line; '' otherwise.
 */
export function orientationMessage(a: PolygonAnalysis): string {
  if (a.shape === 'too-few' || a.shape === 'collinear') return '';
  const breaks = a.criterion.flatMap((v, i) => (v > 0 ? [i] : []));
  const zeros = a.criterion.flatMap((v, i) => (v === 0 ? [i] : []));
  if (a.convex) {
    if (a.reversed)
      return 'The vertices were not in clockwise order (criterion 3.2 fails), so the list was reversed and the edges recomputed (section 3.2).';
    return zeros.length === 0
      ? 'The vertices are in clockwise order: criterion 3.2 holds (V_i+2 · b_i < 0 for every edge).'
      : `The vertices are in clockwise order: criterion 3.2 holds (V_i+2 · b_i ≤ 0 for every edge; = 0 at ${edgeList(zeros).slice(5)}, where V_i+2 lies on the line of b_i).`;
  }
  const order = a.reversed
    ? 'By the sign of its area the list was counter-clockwise, so it was reversed (section 3.2); the table shows the reversed list.'
    : a.clockwise
      ? 'By the sign of its area the list is clockwise.'
      : 'Its orientation cannot be decided (its signed area is 0).';
  if (breaks.length === 0)
    return `Criterion 3.2 holds at every edge of the table (V_i+2 · b_i ≤ 0), but that does not make it convex. ${order}`;
  const n = a.vertices.length,
    at = breaks.map((i) => `V${(i + 1) % n}`).join(', ');
  return `The outline turns the other way at ${at}: criterion 3.2 fails at ${edgeList(breaks)} (V_i+2 · b_i > 0), so the polygon is not convex. ${order}`;
}
