import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { analysePolygon, coversPixel, edgeCoefficients, type Point } from '../../../src/raster/polygon.ts';
import { polygonSpans, fillConvexPolygon, fillConvexPolygonNaive, walkScanlines } from '../../../src/raster/polygon-fill.ts';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import { convexHullClockwise } from './polygon-helpers.ts';

const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];
const INK = rgba(0, 90, 200);

/** Every pixel the brute-force fill rule covers, as "x,y", over a bounding box. */
function bruteForce(vertices: Point[]): string[] {
  const edges = edgeCoefficients(vertices);
  const xs = vertices.map((p) => p[0]),
    ys = vertices.map((p) => p[1]);
  const out: string[] = [];
  for (let y = Math.floor(Math.min(...ys)) - 1; y <= Math.ceil(Math.max(...ys)) + 1; y++)
    for (let x = Math.floor(Math.min(...xs)) - 1; x <= Math.ceil(Math.max(...xs)) + 1; x++)
      if (coversPixel(edges, x, y)) out.push(`${x},${y}`);
  return out;
}
const spanPixels = (spans: [number, number, number][]) =>
  spans.flatMap(([y, a, b]) => Array.from({ length: b - a + 1 }, (_, k) => `${a + k},${y}`));

describe('scanline fill (3.4, steps 8–15 of 3.6)', () => {
  it('fills the example row y = 200 from L = 50 to D = 262.5 (pixels 50 … 262)', () => {
    const rows = new Map<number, [number, number, number, number]>();
    walkScanlines(EXAMPLE, (y, a, b, L, D) => rows.set(y, [a, b, L, D]));
    // left edges V0V1 and V3V0 meet at (50,200); the right edge V1V2 crosses y = 200 at 150 + 150·150/200
    expect(rows.get(200)).toEqual([50, 262, 50, 262.5]);
    // rows run y_min ≤ y < y_max: 50 … 349; y_min = 50 is a pointed vertex, so its row has no pixel
    expect(Math.min(...rows.keys())).toBe(50);
    expect(Math.max(...rows.keys())).toBe(349);
    expect(rows.get(50)![0]).toBeGreaterThan(rows.get(50)![1]);
    const spans = polygonSpans(EXAMPLE);
    expect(spans[0][0]).toBe(51);
    expect(spans.every(([, a, b]) => a <= b)).toBe(true);
  });

  it('paints exactly the pixels of the brute-force per-pixel rule on random convex polygons', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 0, max: 40 }), fc.integer({ min: 0, max: 40 })), { minLength: 3, maxLength: 10 }),
        (raw) => {
          const hull = convexHullClockwise(raw);
          if (hull.length < 3) return;
          expect(spanPixels(polygonSpans(hull)).sort()).toEqual(bruteForce(hull).sort());
        },
      ),
      { numRuns: 600 },
    );
  });

  it('agrees with the rule for half-integer vertices too (pixel centres off the vertices)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 0, max: 60 }), fc.integer({ min: 0, max: 60 })), { minLength: 3, maxLength: 8 }),
        (raw) => {
          const hull = convexHullClockwise(raw).map(([x, y]) => [x / 2, y / 2] as Point);
          if (hull.length < 3) return;
          expect(spanPixels(polygonSpans(hull)).sort()).toEqual(bruteForce(hull).sort());
        },
      ),
      { numRuns: 400 },
    );
  });

  it('fillConvexPolygon and the naive version paint the spans, clipped to the framebuffer', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -15, max: 45 }), fc.integer({ min: -15, max: 45 })), { minLength: 3, maxLength: 8 }),
        (raw) => {
          const hull = convexHullClockwise(raw);
          if (hull.length < 3) return;
          const fast = new Framebuffer(30, 25),
            naive = new Framebuffer(30, 25);
          const n1 = fillConvexPolygon(fast, hull, INK);
          fillConvexPolygonNaive(naive, hull, INK);
          const expected = spanPixels(polygonSpans(hull)).filter((k) => {
            const [x, y] = k.split(',').map(Number);
            return fast.inside(x, y);
          });
          const got = fast.pixelsOf(INK).map(([x, y]) => `${x},${y}`);
          expect(got.sort()).toEqual(expected.sort());
          expect(n1).toBe(expected.length);
          expect(Array.from(naive.color)).toEqual(Array.from(fast.color));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('fills a clockwise square [0,10]×[0,10] as 10×10 pixels: left and bottom edges in, right and top out', () => {
    const sq: Point[] = [
      [0, 0],
      [0, 10],
      [10, 10],
      [10, 0],
    ];
    const px = spanPixels(polygonSpans(sq));
    expect(px.length).toBe(100);
    expect(px).toContain('0,0');
    expect(px).toContain('0,9');
    expect(px).toContain('5,0');
    expect(px).not.toContain('10,5');
    expect(px).not.toContain('5,10');
  });

  it('stops after row maxY in step mode', () => {
    const fb = new Framebuffer(400, 400);
    fillConvexPolygon(fb, EXAMPLE, INK, 100);
    const ys = fb.pixelsOf(INK).map(([, y]) => y);
    expect(Math.max(...ys)).toBe(100);
    expect(Math.min(...ys)).toBe(51); // row 50 is the pointed vertex V3: L = D, no pixel
  });
});

describe('tiling: convex polygons that share edges paint every pixel exactly once', () => {
  /** A jittered grid over [0,W]×[0,H]: cells split into triangles, some pairs merged into convex quads. */
  function tiles(W: number, H: number, nx: number, ny: number, rnd: () => number): Point[][] {
    const grid: Point[][] = [];
    for (let j = 0; j <= ny; j++) {
      const row: Point[] = [];
      for (let i = 0; i <= nx; i++) {
        let x = Math.round((i * W) / nx),
          y = Math.round((j * H) / ny);
        if (i > 0 && i < nx) x += Math.round((rnd() - 0.5) * (W / nx) * 0.8);
        if (j > 0 && j < ny) y += Math.round((rnd() - 0.5) * (H / ny) * 0.8);
        row.push([x, y]);
      }
      grid.push(row);
    }
    const out: Point[][] = [];
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const p00 = grid[j][i],
          p10 = grid[j][i + 1],
          p01 = grid[j + 1][i],
          p11 = grid[j + 1][i + 1];
        const quad: Point[] = [p00, p01, p11, p10]; // clockwise in y-up
        const q = analysePolygon(quad);
        if (q.convex && rnd() < 0.5) {
          out.push(q.vertices);
          continue;
        }
        // Split along a diagonal that keeps both triangles clockwise as given (a non-convex quad has one).
        const splits: Point[][][] = [
          [
            [p00, p01, p11],
            [p00, p11, p10],
          ],
          [
            [p00, p01, p10],
            [p01, p11, p10],
          ],
        ];
        if (rnd() < 0.5) splits.reverse();
        const ok = splits.find((tt) =>
          tt.every((t) => {
            const a = analysePolygon(t);
            return a.shape === 'collinear' || (a.convex && !a.reversed);
          }),
        )!;
        expect(ok, 'a valid split').toBeDefined();
        for (const t of ok) {
          const a = analysePolygon(t);
          if (a.convex) out.push(a.vertices);
        }
      }
    return out;
  }

  it('a 120×90 rectangle tiled by random triangles and quads', () => {
    let seed = 12345;
    const rnd = () => (seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x80000000;
    for (let round = 0; round < 20; round++) {
      const W = 120,
        H = 90;
      const polys = tiles(W, H, 8 + (round % 5), 6 + (round % 4), rnd);
      const count = new Uint8Array((W + 2) * (H + 2));
      for (const p of polys) for (const [y, a, b] of polygonSpans(p)) for (let x = a; x <= b; x++) count[(y + 1) * (W + 2) + x + 1]++;
      // the rectangle itself under the same rule: x = 0 … W−1, y = 0 … H−1
      let wrong = 0,
        first = '';
      for (let y = -1; y <= H; y++)
        for (let x = -1; x <= W; x++) {
          const want = x >= 0 && x < W && y >= 0 && y < H ? 1 : 0;
          if (count[(y + 1) * (W + 2) + x + 1] !== want) {
            wrong++;
            first ||= `(${x},${y}) painted ${count[(y + 1) * (W + 2) + x + 1]}×`;
          }
        }
      expect(wrong, first).toBe(0);
    }
  });

  it('a convex polygon cut along a diagonal into two convex halves', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 0, max: 50 }), fc.integer({ min: 0, max: 50 })), { minLength: 4, maxLength: 12 }),
        fc.nat(),
        fc.nat(),
        (raw, s1, s2) => {
          const hull = convexHullClockwise(raw);
          const n = hull.length;
          if (n < 4) return;
          const i = s1 % n,
            j = (i + 2 + (s2 % (n - 3))) % n; // not neighbours
          const lo = Math.min(i, j),
            hi = Math.max(i, j);
          const A = hull.slice(lo, hi + 1),
            B = [...hull.slice(hi), ...hull.slice(0, lo + 1)];
          const whole = spanPixels(polygonSpans(hull)).sort();
          const parts = [...spanPixels(polygonSpans(A)), ...spanPixels(polygonSpans(B))].sort();
          expect(parts).toEqual(whole); // same multiset: nothing twice, nothing missing
        },
      ),
      { numRuns: 400 },
    );
  });
});
