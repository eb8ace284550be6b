// One triangle rasterizer with a z-buffer, driven by a small fragment program (the tinyrenderer
// idea: the pipeline is generic, the shading is a program). Flat, Gouraud and Phong shading are
// programs over this one routine (src/shading/shaders.ts).
//
// Input: the three vertices in continuous window coordinates (y up; pixel (x, y) has its centre
// at (x + 0.5, y + 0.5), as in WebGL), each with its eye depth z > 0 and `varyings` numbers to
// interpolate. Layout of `tri`: per vertex [x, y, z, v_0 … v_{n-1}], stride 3 + n.
//
// Fill rule: a pixel is painted when its centre is inside the triangle, or exactly on a left or a
// top edge (the top-left rule, what WebGL does here). Vertices are snapped to 1/256 of a pixel so
// that the edge functions are exact integers: two triangles that share an edge compute exactly
// opposite values on it, so every pixel along it goes to exactly one of them — no gaps, none
// painted twice.
//
// Interpolation: with barycentric weights l_i from the edge functions, perspective-correct values
// are Σ l_i a_i / z_i ÷ Σ l_i / z_i (what WebGL does with `smooth` varyings); with the option off,
// Σ l_i a_i (linear in the window, as the classic Gouraud scanline does). Depth is the eye z,
// from 1/z, which is linear in the window; the z-buffer keeps the smallest.
import type { Framebuffer } from './framebuffer.ts';

export interface FragmentProgram {
  /** How many numbers per vertex are interpolated. */
  readonly varyings: number;
  /** The colour of a fragment of `face` at pixel (x, y) from the interpolated `v` (packed RGBA). */
  fragment(v: Float64Array, face: number, x: number, y: number): number;
}

export interface RasterState {
  /** Interpolate varyings perspective-correct (default) or linearly in the window. */
  perspective: boolean;
  /** z-buffer: test against and write `fb.depth`. Off: every fragment is painted, in order. */
  depthTest: boolean;
  /** Scissor rectangle, inclusive pixel bounds (the minimax rectangle or the whole image). */
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

export function fullState(fb: Framebuffer, perspective = true, depthTest = true): RasterState {
  return { perspective, depthTest, x0: 0, y0: 0, x1: fb.width - 1, y1: fb.height - 1 };
}

/** Sub-pixel steps per pixel. */
export const SUBPIXEL = 256;
/** Vertices must lie within ±GUARD_BAND pixels (the callers clip to it): the integers stay exact. */
export const GUARD_BAND = 16384;

export type TriangleRasterizer = (
  fb: Framebuffer,
  tri: ArrayLike<number>,
  program: FragmentProgram,
  face: number,
  state: RasterState,
) => number;

/**
 * A rasterizer instance. Every instance runs the same code below; a shading program keeps its
 * own, so that the JavaScript engine sees one program type at the per-pixel `fragment` call of
 * each instance (a call site shared by three program types is several times slower in V8).
 */
export function createTriangleRasterizer(): TriangleRasterizer {
  const vary = new Float64Array(64);
  return function rasterize(fb: Framebuffer, tri: ArrayLike<number>, program: FragmentProgram, face: number, state: RasterState): number {
    const nv = program.varyings;
    const stride = 3 + nv;
    const o0 = 0;
    let o1 = stride,
      o2 = 2 * stride;
    const S = SUBPIXEL;
    for (let k = 0; k < 3; k++) {
      const x = tri[k * stride],
        y = tri[k * stride + 1];
      if (!(Math.abs(x) <= GUARD_BAND && Math.abs(y) <= GUARD_BAND)) return 0; // caller clips; NaN lands here too
    }
    const X0 = Math.round(tri[o0] * S),
      Y0 = Math.round(tri[o0 + 1] * S);
    let X1 = Math.round(tri[o1] * S),
      Y1 = Math.round(tri[o1 + 1] * S);
    let X2 = Math.round(tri[o2] * S),
      Y2 = Math.round(tri[o2 + 1] * S);
    let area2 = (X1 - X0) * (Y2 - Y0) - (Y1 - Y0) * (X2 - X0);
    if (area2 === 0) return 0; // degenerate after snapping: no pixel centre is strictly inside
    if (area2 < 0) {
      // make it counter-clockwise (y up) so that "inside" is E ≥ 0 for all three edges
      let t = X1;
      X1 = X2;
      X2 = t;
      t = Y1;
      Y1 = Y2;
      Y2 = t;
      t = o1;
      o1 = o2;
      o2 = t;
      area2 = -area2;
    }
    // Scissor ∩ bounding box, in pixels whose centres S·x + S/2 can be inside.
    const half = S / 2;
    const xmin = Math.max(state.x0, Math.ceil((Math.min(X0, X1, X2) - half) / S));
    const xmax = Math.min(state.x1, Math.floor((Math.max(X0, X1, X2) - half) / S));
    const ymin = Math.max(state.y0, Math.ceil((Math.min(Y0, Y1, Y2) - half) / S));
    const ymax = Math.min(state.y1, Math.floor((Math.max(Y0, Y1, Y2) - half) / S));
    if (xmin > xmax || ymin > ymax) return 0;

    // Edge functions E_ab(p) = (b − a) × (p − a): edge 0 is v1→v2 (weight of v0), 1 is v2→v0, 2 is v0→v1.
    const ax0 = X2 - X1,
      ay0 = Y2 - Y1;
    const ax1 = X0 - X2,
      ay1 = Y0 - Y2;
    const ax2 = X1 - X0,
      ay2 = Y1 - Y0;
    // top-left rule in y-up window coordinates, counter-clockwise: left edges go down, top edges go left
    const b0 = ay0 < 0 || (ay0 === 0 && ax0 < 0) ? 0 : -1;
    const b1 = ay1 < 0 || (ay1 === 0 && ax1 < 0) ? 0 : -1;
    const b2 = ay2 < 0 || (ay2 === 0 && ax2 < 0) ? 0 : -1;
    const dx0 = -ay0 * S,
      dx1 = -ay1 * S,
      dx2 = -ay2 * S; // change of E per pixel step in x

    const z0 = tri[o0 + 2],
      z1 = tri[o1 + 2],
      z2 = tri[o2 + 2];
    const iz0 = 1 / z0,
      iz1 = 1 / z1,
      iz2 = 1 / z2;
    const invArea = 1 / area2;
    const persp = state.perspective;
    const depthTest = state.depthTest;
    const depth = fb.depth;
    if (depthTest && !depth) throw new Error('the z-buffer is on but the framebuffer has no depth buffer');
    const color = fb.color;
    const v = vary;
    let painted = 0;

    for (let y = ymin; y <= ymax; y++) {
      const py = y * S + half;
      const px = xmin * S + half;
      // biased edge values at the first pixel of the row (exact integers)
      const r0 = ax0 * (py - Y1) - ay0 * (px - X1) + b0;
      const r1 = ax1 * (py - Y2) - ay1 * (px - X2) + b1;
      const r2 = ax2 * (py - Y0) - ay2 * (px - X0) + b2;
      // The span of x where all three are ≥ 0. Exact: r and dx are integers below 2^48, so a
      // quotient that is an integer comes out exactly, and one that is not stays ≥ 1/|dx| away.
      let lo = 0,
        hi = xmax - xmin;
      if (dx0 > 0) lo = Math.max(lo, Math.ceil(-r0 / dx0));
      else if (dx0 < 0) hi = Math.min(hi, Math.floor(r0 / -dx0));
      else if (r0 < 0) continue;
      if (dx1 > 0) lo = Math.max(lo, Math.ceil(-r1 / dx1));
      else if (dx1 < 0) hi = Math.min(hi, Math.floor(r1 / -dx1));
      else if (r1 < 0) continue;
      if (dx2 > 0) lo = Math.max(lo, Math.ceil(-r2 / dx2));
      else if (dx2 < 0) hi = Math.min(hi, Math.floor(r2 / -dx2));
      else if (r2 < 0) continue;
      if (lo > hi) continue;
      let e0 = r0 + lo * dx0 - b0,
        e1 = r1 + lo * dx1 - b1,
        e2 = r2 + lo * dx2 - b2; // unbiased
      let idx = fb.rowStart(y) + xmin + lo;
      for (let x = xmin + lo, xe = xmin + hi; x <= xe; x++, idx++, e0 += dx0, e1 += dx1, e2 += dx2) {
        const q0 = e0 * iz0,
          q1 = e1 * iz1,
          q2 = e2 * iz2;
        const qs = q0 + q1 + q2;
        if (depthTest) {
          const z = area2 / qs; // 1 / Σ l_i / z_i
          if (!(z < depth![idx])) continue;
          depth![idx] = z;
        }
        if (nv > 0) {
          if (persp) {
            const s = 1 / qs;
            const w0 = q0 * s,
              w1 = q1 * s,
              w2 = q2 * s;
            for (let j = 0; j < nv; j++) v[j] = w0 * tri[o0 + 3 + j] + w1 * tri[o1 + 3 + j] + w2 * tri[o2 + 3 + j];
          } else {
            const w0 = e0 * invArea,
              w1 = e1 * invArea,
              w2 = e2 * invArea;
            for (let j = 0; j < nv; j++) v[j] = w0 * tri[o0 + 3 + j] + w1 * tri[o1 + 3 + j] + w2 * tri[o2 + 3 + j];
          }
        }
        color[idx] = program.fragment(v, face, x, y);
        painted++;
      }
    }
    return painted;
  };
}

/**
 * Rasterizes one triangle; returns how many pixels it painted. Either orientation is drawn
 * (back-face removal happens before, in src/view/backface.ts); degenerate triangles paint nothing.
 */
export const rasterizeTriangle: TriangleRasterizer = createTriangleRasterizer();
