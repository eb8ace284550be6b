// The triangle rasterizer as a textbook writes it, kept beside the fast one (triangle.ts) to read
// and to check it against, as fractal/escape.ts keeps the assignment's procedure beside the kernel.
// For every pixel of the triangle's bounding box: the three edge functions at the pixel's centre;
// the pixel is painted when the centre is inside, or on a left or a bottom edge (y up, WebGL's rule,
// docs/architecture.md); its depth and values are the barycentric mix of the corners'.
//
// Its results are rasterizeTriangle's: the same snapping of the vertices to 1/256 pixel (so the
// edge functions are exact integers and the fill rule decides every tie), the same pixels, the same
// depth (the same sum, bit for bit), and values equal up to the rounding of a different order of
// operations (tests/unit/raster/triangle-reference.test.ts). It is slow on purpose: no spans, no
// incremental edge values, an array per corner; nothing in the app draws with it.
import type { Framebuffer } from './framebuffer.ts';
import { SUBPIXEL, GUARD_BAND, type FragmentProgram, type RasterState } from './triangle.ts';

/** A corner snapped to the sub-pixel grid: x, y in 1/256 pixel, 1/z of its eye depth, its values. */
interface Corner {
  x: number;
  y: number;
  iz: number;
  values: number[];
}

/** The edge function of a → b at (px, py): twice the signed area of (a, b, p), > 0 when p is left of a → b. */
const edge = (a: Corner, b: Corner, px: number, py: number): number => (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);

/**
 * Whether edge a → b of a counter-clockwise triangle owns the pixel centres on it: a left edge
 * (it goes down) or a bottom edge (horizontal, going right). A right or top edge does not.
 */
const ownsCentres = (a: Corner, b: Corner): boolean => b.y < a.y || (b.y === a.y && b.x > a.x);

/** A centre with edge value e against a → b is on the triangle's side: strictly inside, or on an edge that owns it. */
const covers = (e: number, a: Corner, b: Corner): boolean => e > 0 || (e === 0 && ownsCentres(a, b));

/** The centre of pixel i in sub-pixel units. */
const centre = (i: number): number => i * SUBPIXEL + SUBPIXEL / 2;

/**
 * Draws one triangle as rasterizeTriangle does (the same `tri` layout: per vertex x, y, z and the
 * program's varyings; the same state) and returns the number of pixels painted.
 */
export function rasterizeTriangleReference(
  fb: Framebuffer,
  tri: ArrayLike<number>,
  program: FragmentProgram,
  face: number,
  state: RasterState,
): number {
  if (state.depthTest && !fb.depth) throw new Error('the z-buffer is on but the framebuffer has no depth buffer');
  const n = program.varyings,
    stride = 3 + n;
  const corners: Corner[] = [];
  for (let k = 0; k < 3; k++) {
    const o = k * stride;
    if (!(Math.abs(tri[o]) <= GUARD_BAND && Math.abs(tri[o + 1]) <= GUARD_BAND)) return 0; // the caller clips
    const values = Array.from({ length: n }, (_, j) => tri[o + 3 + j]);
    corners.push({ x: Math.round(tri[o] * SUBPIXEL), y: Math.round(tri[o + 1] * SUBPIXEL), iz: 1 / tri[o + 2], values });
  }
  const c0 = corners[0];
  let [, c1, c2] = corners;
  let area = edge(c0, c1, c2.x, c2.y);
  if (area === 0) return 0; // no centre is strictly inside a segment
  if (area < 0) {
    [c1, c2] = [c2, c1]; // counter-clockwise, so that inside is "left of every edge"
    area = -area;
  }

  // the pixels whose centres can be inside, within the scissor
  const xs = corners.map((c) => c.x),
    ys = corners.map((c) => c.y);
  const x0 = Math.max(state.x0, Math.ceil((Math.min(...xs) - SUBPIXEL / 2) / SUBPIXEL));
  const x1 = Math.min(state.x1, Math.floor((Math.max(...xs) - SUBPIXEL / 2) / SUBPIXEL));
  const y0 = Math.max(state.y0, Math.ceil((Math.min(...ys) - SUBPIXEL / 2) / SUBPIXEL));
  const y1 = Math.min(state.y1, Math.floor((Math.max(...ys) - SUBPIXEL / 2) / SUBPIXEL));

  const v = new Float64Array(n);
  let painted = 0;
  for (let y = y0; y <= y1; y++)
    for (let x = x0; x <= x1; x++) {
      const px = centre(x),
        py = centre(y);
      // w_i: the edge facing corner i; w_i / area is corner i's barycentric weight l_i
      const w0 = edge(c1, c2, px, py),
        w1 = edge(c2, c0, px, py),
        w2 = edge(c0, c1, px, py);
      if (!(covers(w0, c1, c2) && covers(w1, c2, c0) && covers(w2, c0, c1))) continue;
      // 1/z is linear in the window: 1/z = Σ l_i / z_i, so z = area / Σ w_i / z_i
      const q0 = w0 * c0.iz,
        q1 = w1 * c1.iz,
        q2 = w2 * c2.iz;
      const qs = q0 + q1 + q2;
      const i = fb.index(x, y);
      if (state.depthTest) {
        const z = area / qs;
        if (!(z < fb.depth![i])) continue; // the nearer fragment stays; a tie keeps the first
        fb.depth![i] = z;
      }
      // perspective-correct: the values weighted by l_i / z_i, normalised; else by l_i
      const l = state.perspective ? [q0 / qs, q1 / qs, q2 / qs] : [w0 / area, w1 / area, w2 / area];
      for (let j = 0; j < n; j++) v[j] = l[0] * c0.values[j] + l[1] * c1.values[j] + l[2] * c2.values[j];
      fb.color[i] = program.fragment(v, face, x, y);
      painted++;
    }
  return painted;
}
