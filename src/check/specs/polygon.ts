// The checks of lab 3: edges(points) (3.1), insidePolygon(points, x, y) (3.3, 3.4, step 7 of 3.6)
// and fillPolygon(points, setPixel) (3.4, steps 8–15 of 3.6), against src/raster/polygon*.ts.
//
// The fill: ours paints a pixel whose centre is inside the polygon or on a left or bottom edge
// (the rule WebGL uses, see ownsEdge in src/raster/polygon.ts). The assignment's 3.6 colours each
// scanline from L to D and the scanlines from y_min to y_max, border included, and draws a line
// only "if L < D", which leaves out a pointed top or bottom vertex. Both of those are accepted,
// with a note: the pixels whose centre is inside or on the polygon, with or without the row of a
// pointed top or bottom vertex.
import type { Arbitrary } from 'fast-check';
import type { CheckSpec, Json } from '../types.ts';
import { analysePolygon, edgeCoefficients, testPoint, type Point } from '../../raster/polygon.ts';
import { polygonSpans } from '../../raster/polygon-fill.ts';
import {
  boolean,
  describe,
  fail,
  firstDifference,
  matrix,
  pass,
  keyX,
  keyY,
  pixelDifference,
  pixelsApart,
  pixelSet,
  pixelsOnlyIn,
  pixelsOf,
  pixelsOfSpans,
  samePixels,
  type Pixels,
  pixelsOfOutcome,
  valueOf,
} from '../compare.ts';

type Pts = [number, number][];
type EdgesCase = [Pts];
type InsideCase = [Pts, number, number];
type FillCase = [Pts];
type Fc = typeof import('fast-check');

/** Mostly small coordinates (points on edges and vertices are common), sometimes as large as the assignment's example. */
const coord = (fc: Fc, small: number, large: number) =>
  fc.oneof(
    { arbitrary: fc.integer({ min: -small, max: small }), weight: 9 },
    { arbitrary: fc.integer({ min: -large, max: large }), weight: 1 },
  );
const points = (fc: Fc, c: Arbitrary<number>) => fc.array(fc.tuple(c, c), { minLength: 3, maxLength: 6 }) as Arbitrary<Pts>;
/** A convex polygon, vertices in either order, no vertex repeated (three on one side are allowed). */
const isConvex = (p: readonly Point[]) => {
  const a = analysePolygon(p);
  return a.convex && a.dropped === 0;
};
const convex = (fc: Fc, c: Arbitrary<number>) => points(fc, c).filter(isConvex);

const EXAMPLE: Pts = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
]; // the assignment's polygon (3.6 results), clockwise
const SMALL: Pts = EXAMPLE.map(([x, y]) => [x / 10 - 15, y / 10 - 15]); // the same, a tenth of the size, about the origin
const ccw = (p: Pts): Pts => [...p].reverse();
const SQUARE: Pts = [
  [0, 0],
  [0, 4],
  [4, 4],
  [4, 0],
];
const TRIANGLE: Pts = [
  [0, 0],
  [6, 0],
  [0, 6],
]; // counter-clockwise
const SIDE: Pts = [
  [0, 0],
  [0, 3],
  [0, 6],
  [5, 3],
]; // three vertices on one side

const EDGES_STARTER = `// Lab 3, formula (3.1): the edge b_i = V_i × V_(i+1) with h = 1 (step 5 of 3.6):
//   a = y_i − y_(i+1),  b = −x_i + x_(i+1),  c = x_i·y_(i+1) − x_(i+1)·y_i
// points: [[x, y], …] in the order given (do not reorder them); the last edge goes back to V_0.
// Return [[a, b, c], …], edge i from V_i to V_(i+1).
function edges(points) {
  return [];
}
`;

const INSIDE_STARTER = `// Lab 3, (3.3) and (3.4), step 7 of 3.6: where is the point (x, y) relative to a convex polygon?
// points: [[x, y], …], clockwise or counter-clockwise (3.2: if not clockwise, reverse the list and
// recompute the edges). With the edges of the clockwise order, the point is outside when
// a·x + b·y + c > 0 for some edge, otherwise inside.
// Return true when the point is inside, or on an edge (on an edge counts as inside); false outside.
function insidePolygon(points, x, y) {
  return false;
}
`;

const FILL_STARTER = `// Lab 3, 3.4 and steps 8–15 of 3.6: fill a convex polygon by scanlines.
// points: [[x, y], …] integers, clockwise or counter-clockwise (3.2: reverse to clockwise).
// For each scanline y0: L = the largest intersection with a left edge (y_i < y_(i+1)),
// D = the smallest intersection with a right edge; colour from L to D: call setPixel(x, y0).
// A pixel's centre is the point (x, y). Accepted: the pixels whose centre is inside or on the
// polygon, or (as ours and WebGL) inside or on a left or bottom edge only.
function fillPolygon(points, setPixel) {
}
`;

const edges: CheckSpec<EdgesCase> = {
  name: 'edges',
  lab: 3,
  route: 'polygon',
  signature: 'edges(points)',
  starter: EDGES_STARTER,
  style: 'value',
  arbitrary: (fc) => fc.tuple(points(fc, coord(fc, 50, 400))),
  examples: [[EXAMPLE], [ccw(EXAMPLE)], [SQUARE], [TRIANGLE], [SIDE]],
  expected: ([p]) => edgeCoefficients(p),
  judge: ([p], o) => {
    const got = valueOf(o);
    const want = edgeCoefficients(p);
    const m = matrix(got, p.length, 3, `${p.length} edges [a, b, c]`);
    if (typeof m === 'string') return fail(m, got);
    for (let i = 0; i < want.length; i++) {
      if (firstDifference(m[i], want[i]) < 0) continue;
      const name = `edge ${i} (V${i} → V${(i + 1) % p.length})`;
      if (
        firstDifference(
          m[i].map((v) => -v),
          want[i],
        ) < 0
      )
        return fail(`${name} has the opposite sign: (3.1) is V${i} × V${(i + 1) % p.length}, a = y${i} − y${(i + 1) % p.length}`, got);
      return fail(`${name} is [${m[i].join(', ')}], expected [${want[i].join(', ')}]`, got);
    }
    return pass(got);
  },
};

const relation = ([p, x, y]: InsideCase) => testPoint(analysePolygon(p).edges, x, y);

const insidePolygon: CheckSpec<InsideCase> = {
  name: 'insidePolygon',
  lab: 3,
  route: 'polygon',
  signature: 'insidePolygon(points, x, y)',
  starter: INSIDE_STARTER,
  style: 'value',
  arbitrary: (fc) => {
    const c = coord(fc, 8, 400);
    return fc.tuple(convex(fc, c), c, c);
  },
  examples: [
    [EXAMPLE, 150, 200], // the assignment's: inside
    [EXAMPLE, 300, 300], // outside
    [ccw(EXAMPLE), 150, 200], // counter-clockwise
    [ccw(EXAMPLE), 20, 100],
    [EXAMPLE, 100, 275], // on an edge
    [EXAMPLE, 300, 150], // a vertex
    [SQUARE, 2, 2],
    [SQUARE, 2, 4],
    [SQUARE, 4, 4],
    [SQUARE, 5, 2],
    [TRIANGLE, 1, 1],
    [TRIANGLE, 3, 3],
    [TRIANGLE, 4, 4],
    [TRIANGLE, -1, 7],
    [SIDE, 0, 2],
    [SIDE, -1, 3],
  ],
  expected: (c) => relation(c) !== 'outside',
  judge: (c, o) => {
    const got = valueOf(o);
    const b = boolean(got);
    if (typeof b === 'string') return fail(b, got);
    const r = relation(c);
    if (b === (r !== 'outside')) return pass(got);
    const where = r === 'edge' ? 'on the border, which counts as inside' : r;
    return fail(`returned ${describe(got)}, expected ${String(!b)}: (${c[1]}, ${c[2]}) is ${where}`, got);
  },
};

/** Our fill's pixels, bottom row first (the polygon put in clockwise order first, as 3.2 says). */
function ourFillList([p]: FillCase): [number, number][] {
  const out: [number, number][] = [];
  for (const [y, a, b] of polygonSpans(analysePolygon(p).vertices)) for (let x = a; x <= b; x++) out.push([x, y]);
  return out;
}

/** The assignment's border convention: every pixel whose centre is inside or on the polygon; and the same without the row of a pointed top or bottom vertex. */
function closedFill([p]: FillCase): [Pixels, Pixels] {
  const e = analysePolygon(p).edges;
  const ys = p.map((q) => q[1]);
  const [x0, x1] = [Math.min(...p.map((q) => q[0])), Math.max(...p.map((q) => q[0]))];
  const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  const pointed = (y: number) => (y === y0 || y === y1) && ys.filter((v) => v === y).length === 1;
  const all: [number, number][] = [];
  for (let y = Math.ceil(y0); y <= y1; y++)
    for (let x = Math.ceil(x0); x <= x1; x++) if (testPoint(e, x, y) !== 'outside') all.push([x, y]);
  return [pixelsOf(all), pixelsOf(all.filter(([, y]) => !pointed(y)))];
}

export const BORDER_NOTE =
  'Border pixels: yours fill every pixel whose centre is inside or on the polygon, from L to D and from y_min to y_max as 3.6 says; ours leaves out the right and top edges (the fill rule WebGL uses). Both are accepted.';

const fillPolygon: CheckSpec<FillCase> = {
  name: 'fillPolygon',
  lab: 3,
  route: 'polygon',
  signature: 'fillPolygon(points, setPixel)',
  starter: FILL_STARTER,
  style: 'pixels',
  arbitrary: (fc) => fc.tuple(convex(fc, fc.integer({ min: -20, max: 20 }))),
  examples: [[SMALL], [ccw(SMALL)], [SQUARE], [TRIANGLE], [ccw(TRIANGLE)], [SIDE], [EXAMPLE]],
  expected: ourFillList,
  judge: (c, o) => {
    const raw = pixelsOfOutcome(o);
    const got: Json = raw.length > 200 ? [...raw.slice(0, 200), { tooLong: raw.length }] : raw;
    const set = pixelSet(raw);
    if (typeof set === 'string') return fail(set, got);
    const want = pixelsOfSpans(polygonSpans(analysePolygon(c[0]).vertices));
    if (samePixels(set, want)) return pass(got);
    const closed = closedFill(c);
    if (closed.some((alt) => samePixels(set, alt))) return pass(got, BORDER_NOTE);
    if (!raw.length) return fail(`never called setPixel: ${pixelDifference(set, want)}`, got);
    return fail(fillDifference(c[0], set, [want, ...closed]), got);
  },
};

/** Where a pixel's centre lies on the polygon's border, in the case's own vertex order ("a vertex", "on edge V1 → V2"), or null. */
function borderPlace(p: Pts, x: number, y: number): string | null {
  if (p.some(([a, b]) => a === x && b === y)) return 'a vertex';
  for (let i = 0; i < p.length; i++) {
    const [ax, ay] = p[i],
      [bx, by] = p[(i + 1) % p.length];
    const onLine = (bx - ax) * (y - ay) - (by - ay) * (x - ax) === 0;
    if (onLine && x >= Math.min(ax, bx) && x <= Math.max(ax, bx) && y >= Math.min(ay, by) && y <= Math.max(ay, by))
      return `on edge V${i} → V${(i + 1) % p.length}`;
  }
  return null;
}

/**
 * Why a fill differs, measured against the nearest accepted answer (ours or a closed border) and
 * told by where the first differing pixels lie: outside the polygon, inside it, or on its border.
 * When only border pixels differ, the fill keeps to neither border rule, and the message says so.
 */
function fillDifference(p: Pts, got: Pixels, accepted: Pixels[]): string {
  const nearest = accepted.reduce((a, b) => (pixelsApart(got, b) < pixelsApart(got, a) ? b : a));
  const and = (n: number) => (n > 1 ? ` (and ${n - 1} more)` : '');
  const parts: string[] = [];
  const lacking = pixelsOnlyIn(nearest, got),
    more = pixelsOnlyIn(got, nearest);
  if (lacking.length) {
    const [x, y] = [keyX(lacking[0]), keyY(lacking[0])];
    const at = borderPlace(p, x, y);
    parts.push(`pixel (${x}, ${y}) is missing${and(lacking.length)}${at ? `: it is on the polygon’s border (${at})` : ''}`);
  }
  if (more.length) {
    const [x, y] = [keyX(more[0]), keyY(more[0])];
    const at = borderPlace(p, x, y);
    parts.push(
      at
        ? `pixel (${x}, ${y}) should not be set${and(more.length)}: it is on the polygon’s border (${at})`
        : `pixel (${x}, ${y}) is outside the polygon${and(more.length)}`,
    );
  }
  let why = parts.join('; ');
  const onBorder = (keys: Int32Array) => keys.every((k) => borderPlace(p, keyX(k), keyY(k)) !== null);
  if (onBorder(lacking) && onBorder(more))
    why +=
      '. Only pixels on the border differ: keep to one rule for the whole border, every pixel whose centre is on it (the closed border of 3.6) or only those on its left and bottom edges (ours, as WebGL).';
  return why;
}

export const specs: CheckSpec[] = [edges, insidePolygon, fillPolygon];
