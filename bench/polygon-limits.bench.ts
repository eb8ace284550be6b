// Lab 3's vertex limit (MAX_VERTICES = 64): one redraw of #/polygon is analysePolygon (O(n²)
// convexity test) plus fillConvexPolygon on the 360 × 380 canvas; and the vertex file parser.
// Prints the cost at the limit and far above it, to show the limit keeps the page instant.
import { bench } from './harness.ts';
import { analysePolygon, type Point } from '../src/raster/polygon.ts';
import { fillConvexPolygon } from '../src/raster/polygon-fill.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { parseVertexFile, formatVertexFile } from '../src/formats/vertex-file.ts';

const fb = new Framebuffer(360, 380);
const circle = (n: number): Point[] =>
  Array.from({ length: n }, (_, i) => {
    const a = (-2 * Math.PI * i) / n;
    return [180 + 170 * Math.cos(a), 190 + 180 * Math.sin(a)] as Point;
  });
// warm-up: let the JIT compile both paths before anything is timed
for (const t0 = performance.now(); performance.now() - t0 < 500;) {
  const a = analysePolygon(circle(200));
  if (a.convex) fillConvexPolygon(fb, a.vertices, 0xffffffff);
}
for (const n of [64, 500, 2000]) {
  const pts = circle(n);
  bench(
    `polygon redraw (analyse + fill), ${n} vertices`,
    () => {
      const a = analysePolygon(pts);
      if (a.convex) fillConvexPolygon(fb, a.vertices, 0xffffffff);
    },
    { minMs: 300 },
  );
  const text = formatVertexFile({ pts: pts.map(([x, y]) => [Math.round(x), Math.round(y)] as Point), closed: true, test: null });
  bench(`parseVertexFile, ${n} lines`, () => parseVertexFile(text, { width: 360, height: 380, maxVertices: 1e9 }), { minMs: 300 });
}
