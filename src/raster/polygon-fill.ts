// Scanline fill of a convex polygon by the assignment's procedure (3.4, steps 8–15 of 3.6): for each
// scanline y0 between y_min and y_max, L = the largest intersection with a left edge, D = the
// smallest intersection with a right edge, fill from L to D.
//
// Fill rule (WebGL's, see ownsEdge in polygon.ts: the top-left rule of y-down screens, which is
// bottom-left in our y-up window coordinates). Pixel (x, y) has its centre at the point (x, y) of
// the polygon's coordinates. It is painted when that point is strictly inside, or lies on a left
// or bottom edge; a point on a right or top edge is not painted. On a scanline that gives the
// half-open run L ≤ x < D, i.e. x = ceil(L) … ceil(D) − 1, and over the rows y_min ≤ y < y_max,
// i.e. y = ceil(y_min) … ceil(y_max) − 1 (a bottom edge is painted, a top edge is not; a pointed
// bottom vertex gives L = D, an empty run).
// Polygons that share an edge therefore paint each pixel of it exactly once.
//
// The vertices must be a convex polygon in clockwise order (analysePolygon in polygon.ts gives it).
import type { Framebuffer } from './framebuffer.ts';
import type { Point } from './polygon.ts';

// Module-scope scratch: a, b, c, and "left edge" flag per edge, grown as needed.
let EA = new Float64Array(16),
  EB = new Float64Array(16),
  EC = new Float64Array(16);
let LEFT = new Uint8Array(16);

interface Bounds {
  n: number;
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}
const bounds: Bounds = { n: 0, xmin: 0, xmax: 0, ymin: 0, ymax: 0 };

/** Steps 2, 3 and 5 of 3.6: extents and edge coefficients into the scratch arrays. */
function prepare(vertices: readonly Point[]): Bounds {
  const n = vertices.length;
  if (EA.length < n) {
    const m = Math.max(n, EA.length * 2);
    EA = new Float64Array(m);
    EB = new Float64Array(m);
    EC = new Float64Array(m);
    LEFT = new Uint8Array(m);
  }
  let xmin = Infinity,
    xmax = -Infinity,
    ymin = Infinity,
    ymax = -Infinity;
  for (let i = 0; i < n; i++) {
    const p = vertices[i],
      q = vertices[i + 1 === n ? 0 : i + 1];
    const x0 = p[0],
      y0 = p[1],
      x1 = q[0],
      y1 = q[1];
    if (x0 < xmin) xmin = x0;
    if (x0 > xmax) xmax = x0;
    if (y0 < ymin) ymin = y0;
    if (y0 > ymax) ymax = y0;
    EA[i] = y0 - y1; // a(i)
    EB[i] = -x0 + x1; // b(i)
    EC[i] = x0 * y1 - x1 * y0; // c(i)
    LEFT[i] = y0 < y1 ? 1 : 0; // step 13: left edge; step 14: right edge (y(i) ≥ y(i+1))
  }
  bounds.n = n;
  bounds.xmin = xmin;
  bounds.xmax = xmax;
  bounds.ymin = ymin;
  bounds.ymax = ymax;
  return bounds;
}

/** L and D of one scanline (steps 9–14); scratch output. */
const LD = { L: 0, D: 0 };
function scanline(n: number, y0: number, xmin: number, xmax: number): void {
  let L = xmin,
    D = xmax; // step 9
  for (let i = 0; i < n; i++) {
    const a = EA[i];
    if (a === 0) continue; // step 11: horizontal edge
    const xi = (-EB[i] * y0 - EC[i]) / a; // step 12
    if (LEFT[i]) {
      if (xi > L) L = xi;
    } // step 13
    else if (xi < D) D = xi; // step 14
  }
  LD.L = L;
  LD.D = D;
}

/** First and last scanline the fill rule can paint (see the header). */
export function scanlineRange(vertices: readonly Point[]): [number, number] {
  const b = prepare(vertices);
  return [Math.ceil(b.ymin), Math.ceil(b.ymax) - 1];
}

/**
 * Walks the scanlines from bottom to top and calls visit(y, xFrom, xTo, L, D) for every one
 * between y_min and y_max, including rows with no pixel (then xFrom > xTo). xFrom..xTo is the
 * inclusive pixel run; L and D are the exact intersections. Pixels are not clipped.
 */
export function walkScanlines(
  vertices: readonly Point[],
  visit: (y: number, xFrom: number, xTo: number, L: number, D: number) => void,
): void {
  const { n, xmin, xmax, ymin, ymax } = prepare(vertices);
  if (n < 3) return;
  for (let y = Math.ceil(ymin), yEnd = Math.ceil(ymax) - 1; y <= yEnd; y++) {
    scanline(n, y, xmin, xmax);
    visit(y, Math.ceil(LD.L), Math.ceil(LD.D) - 1, LD.L, LD.D);
  }
}

/** The filled runs [y, xFrom, xTo] (inclusive), one per scanline that has pixels, bottom to top. */
export function polygonSpans(vertices: readonly Point[]): [number, number, number][] {
  const out: [number, number, number][] = [];
  walkScanlines(vertices, (y, a, b) => {
    if (a <= b) out.push([y, a, b]);
  });
  return out;
}

/**
 * Fills a convex clockwise polygon into the framebuffer (clipped to it), one `fill` per scanline.
 * `maxY` stops after that scanline (the page's step mode). Returns the number of pixels painted.
 */
export function fillConvexPolygon(fb: Framebuffer, vertices: readonly Point[], color: number, maxY = Infinity): number {
  const { n, xmin, xmax, ymin, ymax } = prepare(vertices);
  if (n < 3) return 0;
  const W = fb.width,
    H = fb.height,
    c = fb.color;
  const y0 = Math.max(Math.ceil(ymin), 0),
    y1 = Math.min(Math.ceil(ymax) - 1, H - 1, maxY);
  let painted = 0;
  for (let y = y0; y <= y1; y++) {
    scanline(n, y, xmin, xmax);
    let a = Math.ceil(LD.L),
      b = Math.ceil(LD.D); // [a, b) in pixels
    if (a < 0) a = 0;
    if (b > W) b = W;
    if (a < b) {
      // step 15
      const row = fb.rowStart(y);
      c.fill(color, row + a, row + b);
      painted += b - a;
    }
  }
  return painted;
}

/** The same pixels through one generic setPixel call each (the naive version, for benchmarks). */
export function fillConvexPolygonNaive(fb: Framebuffer, vertices: readonly Point[], color: number): number {
  let painted = 0;
  walkScanlines(vertices, (y, a, b) => {
    for (let x = a; x <= b; x++) {
      fb.setPixel(x, y, color);
      painted++;
    }
  });
  return painted;
}
