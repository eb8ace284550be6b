// One triangle rasterizer with a z-buffer, driven by a small fragment program (the tinyrenderer
// idea: the pipeline is generic, the shading is a program). Flat, Gouraud and Phong shading are
// programs over this one routine (src/shading/shaders.ts).
//
// Input: the three vertices in continuous window coordinates (y up; pixel (x, y) has its centre
// at (x + 0.5, y + 0.5), as in WebGL), each with its eye depth z > 0 and `varyings` numbers to
// interpolate. Layout of `tri`: per vertex [x, y, z, v_0 … v_{n-1}], stride 3 + n.
//
// Fill rule: a pixel is painted when its centre is inside the triangle, or exactly on a left or a
// bottom edge in these y-up coordinates: WebGL's (tests/e2e/fill-rule.spec.ts), the "top-left" rule
// of y-down screens seen y-up, and lab 3's polygon fill. Vertices are snapped to 1/256 pixel so the
// edge functions are exact integers: two triangles sharing an edge compute exactly opposite values
// on it, so every pixel along it goes to exactly one of them (no gaps, no overlap).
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
  face?(f: number): void; // the face step, which the mesh rasterizer may call before a face's first fragment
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
const SUBPIXEL_BITS = 8,
  HALF = SUBPIXEL / 2,
  HALF_DOWN = HALF - 1; // ⌈(v − S/2) / S⌉ = (v + S/2 − 1) >> 8 for integers v
// min, max of 32-bit integers by the difference's sign (Math.min of doubles branches on the data)
const min2 = (a: number, b: number): number => b + ((a - b) & ((a - b) >> 31));
const max2 = (a: number, b: number): number => a - ((a - b) & ((a - b) >> 31));
/** Bounding boxes narrower than this many pixels are tested pixel by pixel (no span divisions). */
const NARROW = 8;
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
 * Window vertices shared by the faces of a mesh (src/shading/render.ts projects each once a frame):
 * snapped window positions X = round(S·x), Y = round(S·y) and 1/z of the eye depth z, per vertex.
 */
export interface WindowVertices {
  X: Float64Array;
  Y: Float64Array;
  iz: Float64Array;
}

/**
 * A mesh's faces (3 vertex indices each), which to draw (visible[f] ≠ 0) and per vertex its
 * outcode: bit q < 5 set outside clip plane q, a higher bit beyond the guard band (src/shading/clip.ts).
 */
export interface MeshFaces {
  faces: ArrayLike<number>;
  visible: Uint8Array;
  codes: Uint8Array;
  /** Out: where the last call stopped: a face for the caller to clip, or the end. */
  stop: number;
}
const PLANE_BITS = 31; // the outcode bits of the clip planes

/**
 * Draws faces from … to − 1 of a mesh in order, exactly as the triangle rasterizer draws each, but
 * without copying its vertices or a call per face (most faces of a big body paint a pixel or two,
 * or none). Faces not visible or wholly outside one clip plane are passed over; one that crosses a
 * plane or the guard band ends the call (m.stop) for the caller to clip. Face f is f + faceBase to
 * the program; with `prepare`, program.face is called before the face's first fragment only.
 */
export type MeshRasterizer = (
  fb: Framebuffer,
  w: WindowVertices,
  m: MeshFaces,
  from: number,
  to: number,
  vary: Float64Array,
  program: FragmentProgram,
  state: RasterState,
  prepare: boolean,
  faceBase: number,
) => number;

/**
 * A rasterizer instance: a shading program keeps its own, so that each instance's `fragment` call
 * sees one program type. The triangle is written into the instance's own three window vertices and
 * drawn by its own mesh rasterizer: one inner loop for both.
 */
export function createTriangleRasterizer(): TriangleRasterizer {
  const rasterizeMesh = createMeshRasterizer();
  const w: WindowVertices = { X: new Float64Array(3), Y: new Float64Array(3), iz: new Float64Array(3) };
  const one: MeshFaces = { faces: Uint32Array.of(0, 1, 2), visible: Uint8Array.of(1), codes: new Uint8Array(3), stop: 0 };
  let vary = new Float64Array(3 * 8);
  return function rasterize(fb: Framebuffer, tri: ArrayLike<number>, program: FragmentProgram, face: number, state: RasterState): number {
    const nv = program.varyings;
    const stride = 3 + nv;
    if (vary.length < 3 * nv) vary = new Float64Array(3 * nv);
    for (let k = 0; k < 3; k++) {
      const x = tri[k * stride],
        y = tri[k * stride + 1];
      if (!(Math.abs(x) <= GUARD_BAND && Math.abs(y) <= GUARD_BAND)) return 0; // caller clips; NaN lands here too
      w.X[k] = Math.round(x * SUBPIXEL);
      w.Y[k] = Math.round(y * SUBPIXEL);
      w.iz[k] = 1 / tri[k * stride + 2];
      for (let j = 0; j < nv; j++) vary[k * nv + j] = tri[k * stride + 3 + j];
    }
    return rasterizeMesh(fb, w, one, 0, 1, vary, program, state, false, face);
  };
}

/** A mesh rasterizer instance (one per shading program, as createTriangleRasterizer). */
export function createMeshRasterizer(): MeshRasterizer {
  const vary = new Float64Array(64);
  return function rasterizeMesh(fb, w, m, from, to, src, program, state, prepare, faceBase): number {
    const S = SUBPIXEL,
      half = HALF;
    const { X, Y, iz } = w;
    const { faces, visible, codes: code } = m;
    const { perspective: persp, depthTest } = state;
    const { depth, color } = fb;
    if (depthTest && !depth) throw new Error('the z-buffer is on but the framebuffer has no depth buffer');
    const nv = program.varyings,
      v = vary;
    let painted = 0;
    for (let f = from; f < to; f++) {
      if (!visible[f]) continue; // a rear face: removed before any work
      const a = faces[3 * f];
      let b = faces[3 * f + 1],
        c = faces[3 * f + 2];
      const ca = code[a],
        cb = code[b],
        cc = code[c];
      if (ca | cb | cc) {
        if (ca & cb & cc & PLANE_BITS) continue; // wholly outside one clip plane: nothing to draw
        m.stop = f; // across a clip plane: the caller clips it
        return painted;
      }
      const face = f + faceBase;
      let needFace = prepare;
      const X0 = X[a],
        Y0 = Y[a];
      let X1 = X[b],
        Y1 = Y[b],
        X2 = X[c],
        Y2 = Y[c];
      // Scissor ∩ bounding box, the pixels whose centres S·x + S/2 can be inside, ⌈(min − S/2) / S⌉ …
      // ⌊(max − S/2) / S⌋ in 32-bit integers (as snapped coordinates in the guard band are): the
      // usual exit of a face below a pixel, before anything else is read.
      const xmin = Math.max(state.x0, (min2(min2(X0 | 0, X1 | 0), X2 | 0) + HALF_DOWN) >> SUBPIXEL_BITS);
      const xmax = Math.min(state.x1, (max2(max2(X0 | 0, X1 | 0), X2 | 0) - half) >> SUBPIXEL_BITS);
      if (xmin > xmax) continue;
      const ymin = Math.max(state.y0, (min2(min2(Y0 | 0, Y1 | 0), Y2 | 0) + HALF_DOWN) >> SUBPIXEL_BITS);
      const ymax = Math.min(state.y1, (max2(max2(Y0 | 0, Y1 | 0), Y2 | 0) - half) >> SUBPIXEL_BITS);
      if (ymin > ymax) continue;
      let area2 = (X1 - X0) * (Y2 - Y0) - (Y1 - Y0) * (X2 - X0);
      if (area2 === 0) continue; // degenerate after snapping: no pixel centre is strictly inside
      if (area2 < 0) {
        const t = b; // counter-clockwise (y up), so that "inside" is E ≥ 0 for all three edges
        b = c;
        c = t;
        X1 = X[b];
        Y1 = Y[b];
        X2 = X[c];
        Y2 = Y[c];
        area2 = -area2;
      }

      // Edge functions E_ab(p) = (b − a) × (p − a): edge 0 is v1→v2 (weight of v0), 1 is v2→v0, 2 is v0→v1.
      const ax0 = X2 - X1,
        ay0 = Y2 - Y1;
      const ax1 = X0 - X2,
        ay1 = Y0 - Y2;
      const ax2 = X1 - X0,
        ay2 = Y1 - Y0;
      // left-bottom rule in y-up window coordinates, counter-clockwise: left edges go down, bottom
      // edges go right (as numbers, not branches: which edges own their centres changes per face)
      const b0 = (+(ay0 < 0) | (+(ay0 === 0) & +(ax0 > 0))) - 1;
      const b1 = (+(ay1 < 0) | (+(ay1 === 0) & +(ax1 > 0))) - 1;
      const b2 = (+(ay2 < 0) | (+(ay2 === 0) & +(ax2 > 0))) - 1;
      const dx0 = -ay0 * S,
        dx1 = -ay1 * S,
        dx2 = -ay2 * S; // change of E per pixel step in x
      const iz0 = iz[a],
        iz1 = iz[b],
        iz2 = iz[c];
      const invArea = persp ? 0 : 1 / area2; // (used by linear interpolation only)
      const s0 = nv * a,
        s1 = nv * b,
        s2 = nv * c;

      // A narrow box (a face of a few pixels, most faces of a big body) is tested pixel by pixel;
      // a wider one row by row from the span where the three edge values are ≥ 0. Both paint exactly
      // the pixels whose biased edge values are all ≥ 0 (exact integers either way), left to right.
      const narrow = xmax - xmin < NARROW;
      for (let y = ymin; y <= ymax; y++) {
        const py = y * S + half;
        const px = xmin * S + half;
        // biased edge values at the first pixel of the row (exact integers)
        const r0 = ax0 * (py - Y1) - ay0 * (px - X1) + b0;
        const r1 = ax1 * (py - Y2) - ay1 * (px - X2) + b1;
        const r2 = ax2 * (py - Y0) - ay2 * (px - X0) + b2;
        let lo = 0,
          hi = xmax - xmin;
        if (!narrow) {
          // The span of x where all three are ≥ 0. Exact: r and dx are integers below 2^48, so a
          // quotient that is an integer comes out exactly, and one that is not stays ≥ 1/|dx| away.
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
        }
        let e0 = r0 + lo * dx0 - b0,
          e1 = r1 + lo * dx1 - b1,
          e2 = r2 + lo * dx2 - b2; // unbiased
        let idx = fb.rowStart(y) + xmin + lo;
        for (let x = xmin + lo, xe = xmin + hi; x <= xe; x++, idx++, e0 += dx0, e1 += dx1, e2 += dx2) {
          // the centre is outside (one branch for the three edges: which fails is unpredictable)
          if (narrow && (+(e0 + b0 >= 0) & +(e1 + b1 >= 0) & +(e2 + b2 >= 0)) === 0) continue;
          const q0 = e0 * iz0,
            q1 = e1 * iz1,
            q2 = e2 * iz2;
          const qs = q0 + q1 + q2;
          if (depthTest) {
            const z = area2 / qs; // 1 / Σ l_i / z_i
            if (!(z < depth![idx])) continue;
            depth![idx] = z;
          }
          if (needFace) {
            program.face!(face); // the program's face step, before its first fragment (the varyings are read below)
            needFace = false;
          }
          if (nv === 3) {
            // (Gouraud's three intensities, written out: the same sums as the loop below)
            let w0: number, w1: number, w2: number;
            if (persp) {
              const s = 1 / qs;
              w0 = q0 * s;
              w1 = q1 * s;
              w2 = q2 * s;
            } else {
              w0 = e0 * invArea;
              w1 = e1 * invArea;
              w2 = e2 * invArea;
            }
            v[0] = w0 * src[s0] + w1 * src[s1] + w2 * src[s2];
            v[1] = w0 * src[s0 + 1] + w1 * src[s1 + 1] + w2 * src[s2 + 1];
            v[2] = w0 * src[s0 + 2] + w1 * src[s1 + 2] + w2 * src[s2 + 2];
          } else if (nv > 0) {
            const s = persp ? 1 / qs : 0;
            const w0 = persp ? q0 * s : e0 * invArea,
              w1 = persp ? q1 * s : e1 * invArea,
              w2 = persp ? q2 * s : e2 * invArea;
            for (let j = 0; j < nv; j++) v[j] = w0 * src[s0 + j] + w1 * src[s1 + j] + w2 * src[s2 + j];
          }
          color[idx] = program.fragment(v, face, x, y);
          painted++;
        }
      }
    }
    m.stop = to;
    return painted;
  };
}

/**
 * Rasterizes one triangle; returns how many pixels it painted. Either orientation is drawn
 * (back-face removal happens before, in src/view/backface.ts); degenerate triangles paint nothing.
 */
export const rasterizeTriangle: TriangleRasterizer = createTriangleRasterizer();
