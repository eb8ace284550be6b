// Triangles with interpolated values (varyings) from the eye system to the rasterizer: clipped in
// the eye system BEFORE the perspective division (Sutherland–Hodgman), against the near plane
// z_o = near of src/view/project.ts and against a guard band a little outside the image (so the
// window coordinates stay small enough for the rasterizer's exact integers), then projected by
// formula 5.9 and the shared viewport, and rasterized as a fan.
//
// src/view/project.ts `clipPolygonNear` clips positions only; here the varyings must be cut
// with them (linearly in the eye system, where they are affine over the triangle), so this is its
// sibling with a stride. An intersection is always computed from the inside vertex towards the
// outside one, so two triangles that share a clipped edge get bit-identical new vertices.
import type { Framebuffer } from '../raster/framebuffer.ts';
import {
  rasterizeTriangle,
  GUARD_BAND,
  SUBPIXEL,
  type FragmentProgram,
  type RasterState,
  type TriangleRasterizer,
  type WindowVertices,
} from '../raster/triangle.ts';
import { roundHalfUp } from './round.ts';

/** Eye system → window coordinates (continuous, y up, pixel (x, y) centred at (x + ½, y + ½)). */
export interface EyeToWindow {
  width: number;
  height: number;
  /** Window position of the plane's origin (the gaze): (width / 2, height / 2). */
  cx: number;
  cy: number;
  /** Pixels per eye unit at depth z: window x = cx + k · x_o / z_o, with k = H · viewport scale (5.9). */
  k: number;
  /** The near plane z_o = near > 0. */
  near: number;
}

/** Pixels of guard band around the image. */
const GUARD = 2048;
const MAX_VERTS = 9; // 3 + one per plane
let bufA: Float64Array = new Float64Array(MAX_VERTS * 8),
  bufB: Float64Array = new Float64Array(MAX_VERTS * 8),
  tri: Float64Array = new Float64Array(3 * 8);
const planes = new Float64Array(5 * 4);

function setPlanes(p: EyeToWindow): void {
  // a·x_o + b·y_o + c·z_o + d ≥ 0 is inside
  const g = GUARD;
  planes.fill(0);
  planes[2] = 1;
  planes[3] = -p.near;
  planes[4] = p.k;
  planes[6] = p.cx + g;
  planes[8] = -p.k;
  planes[10] = p.width + g - p.cx;
  planes[13] = p.k;
  planes[14] = p.cy + g;
  planes[17] = -p.k;
  planes[18] = p.height + g - p.cy;
}

/**
 * Clips the eye-system triangle `eyeTri` (per vertex x_o y_o z_o then the varyings, stride 3 + n)
 * and rasterizes what is in front of the near plane (with `raster`, the program's own rasterizer
 * instance). Returns the painted pixels.
 */
export function drawEyeTriangle(
  fb: Framebuffer,
  eyeTri: Float64Array,
  p: EyeToWindow,
  program: FragmentProgram,
  face: number,
  state: RasterState,
  raster: TriangleRasterizer = rasterizeTriangle,
): number {
  const stride = 3 + program.varyings;
  if (bufA.length < MAX_VERTS * stride) {
    bufA = new Float64Array(MAX_VERTS * stride);
    bufB = new Float64Array(MAX_VERTS * stride);
    tri = new Float64Array(3 * stride);
  }
  setPlanes(p);
  // which planes does the triangle cross?
  let mask = 0;
  for (let q = 0; q < 5; q++) {
    const a = planes[4 * q],
      b = planes[4 * q + 1],
      c = planes[4 * q + 2],
      d = planes[4 * q + 3];
    let outside = 0;
    for (let v = 0; v < 3; v++) if (a * eyeTri[v * stride] + b * eyeTri[v * stride + 1] + c * eyeTri[v * stride + 2] + d < 0) outside++;
    if (outside === 3) return 0; // wholly outside one plane: nothing to draw
    if (outside > 0) mask |= 1 << q;
  }
  let src: Float64Array = eyeTri,
    n = 3;
  if (mask) {
    bufA.set(eyeTri.subarray(0, 3 * stride));
    src = bufA;
    let dst = bufB;
    for (let q = 0; q < 5 && n > 0; q++) {
      if (!(mask & (1 << q))) continue;
      n = clipAgainst(src, n, dst, stride, q);
      const t = src;
      src = dst;
      dst = t;
    }
    if (n < 3) return 0;
  }
  // project (5.9 and the viewport) the first vertex once, then fan (0, i, i + 1)
  let painted = 0;
  project(src, 0, tri, 0, stride, p);
  for (let i = 1; i + 1 < n; i++) {
    project(src, i, tri, 1, stride, p);
    project(src, i + 1, tri, 2, stride, p);
    painted += raster(fb, tri, program, face, state);
  }
  return painted;
}

/** Bit of a vertex's outcode: its window position is beyond the rasterizer's range (or NaN). */
export const OUT_OF_RANGE = 1 << 5;

/**
 * Every vertex of a mesh once (the eye-system vertices `eyeV`, 3 per vertex): its outcode (bit q
 * set when it is outside clip plane q, tested as drawEyeTriangle tests it, and OUT_OF_RANGE) and,
 * for the mesh rasterizer, its window position snapped as the triangle rasterizer snaps it and 1/z
 * of its depth. A face whose three outcodes are 0 is drawn by drawEyeTriangle without clipping, from
 * exactly these numbers; one whose outcodes share a plane bit lies wholly outside that plane.
 */
export function projectVertices(eyeV: Float64Array, n: number, p: EyeToWindow, w: WindowVertices, code: Uint8Array): void {
  setPlanes(p);
  const S = SUBPIXEL,
    G = GUARD_BAND,
    OUT = OUT_OF_RANGE;
  const X = w.X,
    Y = w.Y,
    IZ = w.iz;
  const cx = p.cx,
    cy = p.cy,
    k = p.k;
  // the planes' coefficients as drawEyeTriangle multiplies them (zeros included, so that every
  // sum is the same, to the last bit and for every input)
  const P = planes;
  const a0 = P[0],
    b0 = P[1],
    c0 = P[2],
    d0 = P[3];
  const a1 = P[4],
    b1 = P[5],
    c1 = P[6],
    d1 = P[7];
  const a2 = P[8],
    b2 = P[9],
    c2 = P[10],
    d2 = P[11];
  const a3 = P[12],
    b3 = P[13],
    c3 = P[14],
    d3 = P[15];
  const a4 = P[16],
    b4 = P[17],
    c4 = P[18],
    d4 = P[19];
  for (let i = 0; i < n; i++) {
    const x = eyeV[3 * i],
      y = eyeV[3 * i + 1],
      z = eyeV[3 * i + 2];
    let c = 0;
    if (a0 * x + b0 * y + c0 * z + d0 < 0) c |= 1;
    if (a1 * x + b1 * y + c1 * z + d1 < 0) c |= 2;
    if (a2 * x + b2 * y + c2 * z + d2 < 0) c |= 4;
    if (a3 * x + b3 * y + c3 * z + d3 < 0) c |= 8;
    if (a4 * x + b4 * y + c4 * z + d4 < 0) c |= 16;
    // as project() below, then the rasterizer's snapping
    const wx = cx + (k * x) / z,
      wy = cy + (k * y) / z;
    if (!(Math.abs(wx) <= G && Math.abs(wy) <= G)) c |= OUT;
    X[i] = roundHalfUp(wx * S); // Math.round, without its unpredictable branch
    Y[i] = roundHalfUp(wy * S);
    IZ[i] = 1 / z;
    code[i] = c;
  }
}

function project(src: Float64Array, i: number, out: Float64Array, j: number, stride: number, p: EyeToWindow): void {
  const s = i * stride,
    o = j * stride;
  const z = src[s + 2];
  out[o] = p.cx + (p.k * src[s]) / z;
  out[o + 1] = p.cy + (p.k * src[s + 1]) / z;
  out[o + 2] = z;
  for (let k = 3; k < stride; k++) out[o + k] = src[s + k];
}

function clipAgainst(src: Float64Array, n: number, dst: Float64Array, stride: number, q: number): number {
  const a = planes[4 * q],
    b = planes[4 * q + 1],
    c = planes[4 * q + 2],
    d = planes[4 * q + 3];
  let k = 0;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const si = i * stride,
      sj = j * stride;
    const di = a * src[si] + b * src[si + 1] + c * src[si + 2] + d;
    const dj = a * src[sj] + b * src[sj + 1] + c * src[sj + 2] + d;
    if (di >= 0) {
      for (let t = 0; t < stride; t++) dst[k * stride + t] = src[si + t];
      k++;
    }
    if (di >= 0 !== dj >= 0) {
      // from the inside vertex towards the outside one
      const inside = di >= 0;
      const ins = inside ? si : sj,
        outs = inside ? sj : si;
      const t = inside ? di / (di - dj) : dj / (dj - di);
      for (let u = 0; u < stride; u++) dst[k * stride + u] = src[ins + u] + t * (src[outs + u] - src[ins + u]);
      k++;
    }
  }
  return k;
}
