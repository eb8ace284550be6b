// Labs 2 and 3: Bresenham lines and the convex scanline fill on a 1024×768 framebuffer, against the
// naive versions (one call per pixel through the generic, bounds-checked fb.setPixel).
import { bench } from './harness.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { rgba } from '../src/raster/color.ts';
import { bresenham, drawLine } from '../src/raster/line.ts';
import { analysePolygon, coversPixel, type Point } from '../src/raster/polygon.ts';
import { fillConvexPolygon, fillConvexPolygonNaive } from '../src/raster/polygon-fill.ts';

const W = 1024,
  H = 768;

/** Best-of-rounds ratio slow / fast, the two run alternately (robust when the machine is busy). */
function interleavedRatio(fast: () => void, slow: () => void, rounds = 15): number {
  let bf = Infinity,
    bs = Infinity;
  for (let r = 0; r < rounds; r++) {
    let t = performance.now();
    fast();
    bf = Math.min(bf, performance.now() - t);
    t = performance.now();
    slow();
    bs = Math.min(bs, performance.now() - t);
  }
  return bs / bf;
}
const fb = new Framebuffer(W, H);
const ink = rgba(255, 255, 255);
let seed = 2024;
const rnd = (n: number) => (seed = (seed * 1103515245 + 12345) & 0x7fffffff) % n;

// Random lines with both ends inside (every octant), and their total pixel count.
const N_LINES = 10000;
const lines = new Int32Array(N_LINES * 4);
let linePixels = 0;
for (let i = 0; i < N_LINES; i++) {
  const x1 = rnd(W),
    y1 = rnd(H),
    x2 = rnd(W),
    y2 = rnd(H);
  lines.set([x1, y1, x2, y2], i * 4);
  linePixels += Math.max(Math.abs(x2 - x1), Math.abs(y2 - y1)) + 1;
}
console.log(`${N_LINES} random lines, ${(linePixels / N_LINES).toFixed(0)} pixels each on average`);

const drawAll = () => {
  for (let i = 0; i < lines.length; i += 4) drawLine(fb, lines[i], lines[i + 1], lines[i + 2], lines[i + 3], ink);
};
const drawAllNaive = () => {
  for (let i = 0; i < lines.length; i += 4) bresenham(lines[i], lines[i + 1], lines[i + 2], lines[i + 3], (x, y) => fb.setPixel(x, y, ink));
};
const fast = bench('drawLine (index walk, no call per pixel)', drawAll, { units: linePixels, unitName: 'pixels' });
const naive = bench('naive: bresenham + fb.setPixel per pixel', drawAllNaive, { units: linePixels, unitName: 'pixels' });
console.log(
  `lines: ${(((N_LINES / fast.medianMs) * 1000) / 1e3).toFixed(1)} k lines/s fast, ${(((N_LINES / naive.medianMs) * 1000) / 1e3).toFixed(1)} k lines/s naive; fast / naive = ${(naive.medianMs / fast.medianMs).toFixed(2)}× by medians, ${interleavedRatio(drawAll, drawAllNaive).toFixed(2)}× best-of interleaved`,
);

// Random convex polygons: hulls of 3–12 random points in boxes of 20–400 pixels.
function hull(points: Point[]): Point[] {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o: Point, a: Point, b: Point) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lo: Point[] = [],
    up: Point[] = [];
  for (const q of p) {
    while (lo.length >= 2 && cross(lo[lo.length - 2], lo[lo.length - 1], q) <= 0) lo.pop();
    lo.push(q);
  }
  for (const q of p.reverse()) {
    while (up.length >= 2 && cross(up[up.length - 2], up[up.length - 1], q) <= 0) up.pop();
    up.push(q);
  }
  return [...lo.slice(0, -1), ...up.slice(0, -1)];
}
const polys: Point[][] = [];
const edges: number[][][] = [];
while (polys.length < 500) {
  const s = 20 + rnd(380),
    ox = rnd(W - s),
    oy = rnd(H - s);
  const raw: Point[] = Array.from({ length: 3 + rnd(10) }, () => [ox + rnd(s), oy + rnd(s)] as Point);
  const a = analysePolygon(hull(raw));
  if (a.convex) {
    polys.push(a.vertices);
    edges.push(a.edges);
  }
}
let fillPixels = 0;
for (const p of polys) fillPixels += fillConvexPolygon(fb, p, ink);
console.log(`${polys.length} random convex polygons, ${(fillPixels / polys.length).toFixed(0)} pixels each on average`);

const fillAll = () => {
  for (const p of polys) fillConvexPolygon(fb, p, ink);
};
const fillAllNaive = () => {
  for (const p of polys) fillConvexPolygonNaive(fb, p, ink);
};
const fastFill = bench('fillConvexPolygon (one fill() per scanline)', fillAll, { units: fillPixels, unitName: 'pixels' });
const naiveFill = bench('naive: same spans, fb.setPixel per pixel', fillAllNaive, { units: fillPixels, unitName: 'pixels' });
const brute = bench(
  'brute force: coversPixel over the bounding box',
  () => {
    for (let k = 0; k < polys.length; k += 10) {
      const p = polys[k],
        e = edges[k];
      let x0 = Infinity,
        x1 = -Infinity,
        y0 = Infinity,
        y1 = -Infinity;
      for (const [x, y] of p) {
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y);
      }
      for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) if (coversPixel(e, x, y)) fb.setPixel(x, y, ink);
    }
  },
  { units: polys.filter((_, k) => k % 10 === 0).reduce((s, p) => s + fillConvexPolygon(fb, p, ink), 0), unitName: 'pixels' },
);
console.log(
  `fill: fast / naive = ${(naiveFill.medianMs / fastFill.medianMs).toFixed(2)}× by medians, ${interleavedRatio(fillAll, fillAllNaive, 8).toFixed(2)}× best-of interleaved; brute force per-pixel test is ${((brute.medianMs * 10) / fastFill.medianMs).toFixed(0)}× slower than the scanline fill per polygon`,
);
