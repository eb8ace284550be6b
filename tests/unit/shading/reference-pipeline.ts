// The lab 7 pipeline in its straightforward form, without render.ts's speed-ups (renderScene,
// drawEyeTriangle, the rasterizer and the three shading programs, under their own names), kept as
// the reference that tests/unit/shading/frame-equal.test.ts compares the
// optimised src/shading/render.ts against, pixel for pixel.
import type { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { transformVertices, nearPlane } from '../../../src/view/project.ts';
import { makeViewport, pixelX, pixelY } from '../../../src/view/viewport.ts';
import { drawWireframe } from '../../../src/view/wireframe.ts';
import { backFaces } from '../../../src/view/backface.ts';
import { illuminate, type Lighting } from '../../../src/shading/illumination.ts';
import type { SceneBody, SceneOptions, SceneStats, ShadingMode, PixelRect } from '../../../src/shading/render.ts';

interface ShadedBody {
  vertices: Float64Array;
  faces: Uint32Array;
  faceNormals: Float64Array;
  faceCentres: Float64Array;
  vertexNormals: Float64Array;
}
interface ShaderProgram extends FragmentProgram {
  begin(body: ShadedBody, lighting: Lighting): void;
  face(f: number): void;
  vertex(v: number, out: Float64Array, o: number): void;
}

interface FragmentProgram {
  /** How many numbers per vertex are interpolated. */
  readonly varyings: number;
  /** The colour of a fragment of `face` at pixel (x, y) from the interpolated `v` (packed RGBA). */
  fragment(v: Float64Array, face: number, x: number, y: number): number;
}

interface RasterState {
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

function fullState(fb: Framebuffer, perspective = true, depthTest = true): RasterState {
  return { perspective, depthTest, x0: 0, y0: 0, x1: fb.width - 1, y1: fb.height - 1 };
}

/** Sub-pixel steps per pixel. */
const SUBPIXEL = 256;
/** Vertices must lie within ±GUARD_BAND pixels (the callers clip to it): the integers stay exact. */
const GUARD_BAND = 16384;

type TriangleRasterizer = (fb: Framebuffer, tri: ArrayLike<number>, program: FragmentProgram, face: number, state: RasterState) => number;

/**
 * A rasterizer instance. Every instance runs the same code below; a shading program keeps its
 * own, so that the JavaScript engine sees one program type at the per-pixel `fragment` call of
 * each instance (a call site shared by three program types is several times slower in V8).
 */
function createTriangleRasterizer(): TriangleRasterizer {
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
    // left-bottom rule in y-up window coordinates (WebGL's), counter-clockwise: left edges go down, bottom edges go right
    const b0 = ay0 < 0 || (ay0 === 0 && ax0 > 0) ? 0 : -1;
    const b1 = ay1 < 0 || (ay1 === 0 && ax1 > 0) ? 0 : -1;
    const b2 = ay2 < 0 || (ay2 === 0 && ax2 > 0) ? 0 : -1;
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
const rasterizeTriangle: TriangleRasterizer = createTriangleRasterizer();
/** Eye system → window coordinates (continuous, y up, pixel (x, y) centred at (x + ½, y + ½)). */
interface EyeToWindow {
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
  planes.set([0, 0, 1, -p.near, p.k, 0, p.cx + g, 0, -p.k, 0, p.width + g - p.cx, 0, 0, p.k, p.cy + g, 0, 0, -p.k, p.height + g - p.cy, 0]);
}

/**
 * Clips the eye-system triangle `eyeTri` (per vertex x_o y_o z_o then the varyings, stride 3 + n)
 * and rasterizes what is in front of the near plane (with `raster`, the program's own rasterizer
 * instance). Returns the painted pixels.
 */
function drawEyeTriangle(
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
const pack = (r: number, g: number, b: number): number => rgba(Math.round(r), Math.round(g), Math.round(b));
const I = new Float64Array(3);

/** Constant shading (step 5, 6): one intensity per face from its normal and L from its centre, (7.7). */
class FlatShader implements ShaderProgram {
  readonly varyings = 0;
  private body!: ShadedBody;
  private lighting!: Lighting;
  private colour = 0;
  begin(body: ShadedBody, lighting: Lighting): void {
    this.body = body;
    this.lighting = lighting;
  }
  face(f: number): void {
    const c = this.body.faceCentres,
      n = this.body.faceNormals;
    illuminate(I, this.lighting, c[3 * f], c[3 * f + 1], c[3 * f + 2], n[3 * f], n[3 * f + 1], n[3 * f + 2]);
    this.colour = pack(I[0], I[1], I[2]);
  }
  vertex(): void {}
  fragment(): number {
    return this.colour;
  }
}

/** Gouraud shading (steps 7–9): intensities at the vertices from the (7.4) normals, interpolated. */
class GouraudShader implements ShaderProgram {
  readonly varyings = 3;
  /** I_r I_g I_b per vertex of the body, computed once per frame. */
  intensities = new Float64Array(0);
  begin(body: ShadedBody, lighting: Lighting): void {
    const n = body.vertices.length / 3;
    if (this.intensities.length !== 3 * n) this.intensities = new Float64Array(3 * n);
    const v = body.vertices,
      vn = body.vertexNormals,
      out = this.intensities;
    for (let i = 0; i < n; i++) {
      illuminate(I, lighting, v[3 * i], v[3 * i + 1], v[3 * i + 2], vn[3 * i], vn[3 * i + 1], vn[3 * i + 2]);
      out[3 * i] = I[0];
      out[3 * i + 1] = I[1];
      out[3 * i + 2] = I[2];
    }
  }
  face(): void {}
  vertex(v: number, out: Float64Array, o: number): void {
    out[o] = this.intensities[3 * v];
    out[o + 1] = this.intensities[3 * v + 1];
    out[o + 2] = this.intensities[3 * v + 2];
  }
  fragment(v: Float64Array): number {
    return pack(v[0], v[1], v[2]);
  }
}

/** Phong shading: the (7.4) normals and the position interpolated, the model evaluated per pixel. */
class PhongShader implements ShaderProgram {
  readonly varyings = 6;
  private body!: ShadedBody;
  private lighting!: Lighting;
  begin(body: ShadedBody, lighting: Lighting): void {
    this.body = body;
    this.lighting = lighting;
  }
  face(): void {}
  vertex(v: number, out: Float64Array, o: number): void {
    const n = this.body.vertexNormals,
      p = this.body.vertices;
    out[o] = n[3 * v];
    out[o + 1] = n[3 * v + 1];
    out[o + 2] = n[3 * v + 2];
    out[o + 3] = p[3 * v];
    out[o + 4] = p[3 * v + 1];
    out[o + 5] = p[3 * v + 2];
  }
  fragment(v: Float64Array): number {
    let nx = v[0],
      ny = v[1],
      nz = v[2];
    const l = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (l > 0) {
      nx /= l;
      ny /= l;
      nz /= l;
    } // the interpolated normal is shorter than 1
    illuminate(I, this.lighting, v[3], v[4], v[5], nx, ny, nz);
    return pack(I[0], I[1], I[2]);
  }
}
const programs: Record<Exclude<ShadingMode, 'wire'>, ShaderProgram> = {
  flat: new FlatShader(),
  gouraud: new GouraudShader(),
  phong: new PhongShader(),
};
/** One instance of the one rasterizer per program (see createTriangleRasterizer). */
const rasterizers = { flat: createTriangleRasterizer(), gouraud: createTriangleRasterizer(), phong: createTriangleRasterizer() };
let eyeV: Float64Array = new Float64Array(0);
let visible = new Uint8Array(0);
const eyeTri = new Float64Array(3 * 16);

export function referenceRenderScene(fb: Framebuffer, body: SceneBody, o: SceneOptions): SceneStats {
  const view = viewTransform(o.eye, o.gaze);
  if (!view.ok) return { ok: false, error: view.error };
  const { T, H } = view;
  const W = fb.width,
    Hpx = fb.height;
  const vp = makeViewport(W, Hpx, o.halfExtent);
  const near = nearPlane(H);
  const n = body.vertices.length / 3,
    m = body.faces.length / 3;
  eyeV = transformVertices(body.vertices, T, eyeV.length >= 3 * n ? eyeV : undefined); // formula 5.1
  if (visible.length < m) visible = new Uint8Array(m);
  const vis = visible.subarray(0, m);
  const rear = backFaces(body.vertices, body.faces, body.planes, o.eye, T, H, o.backFaces === 'off' ? 'angle' : o.backFaces, vis);
  if (o.backFaces === 'off') vis.fill(1);

  // minimax (7.1) of the projected vertices, in window pixels
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity,
    bounded = true,
    inFront = 0;
  for (let i = 0; i < n; i++) {
    const z = eyeV[3 * i + 2];
    if (!(z > near)) {
      bounded = false;
      continue;
    }
    inFront++;
    const xp = (eyeV[3 * i] * H) / z,
      yp = (eyeV[3 * i + 1] * H) / z; // (5.9)
    const px = pixelX(vp, xp),
      py = pixelY(vp, yp);
    if (px < minX) minX = px;
    if (px > maxX) maxX = px;
    if (py < minY) minY = py;
    if (py > maxY) maxY = py;
  }
  let rect: PixelRect | null;
  if (inFront === 0)
    rect = null; // the whole body is behind the near plane
  else if (!bounded) rect = { x0: 0, y0: 0, x1: W - 1, y1: Hpx - 1 };
  else {
    // pixel coordinates name centres: pixel x covers [x − ½, x + ½]
    const x0 = Math.max(0, Math.floor(minX + 0.5)),
      x1 = Math.min(W - 1, Math.floor(maxX + 0.5));
    const y0 = Math.max(0, Math.floor(minY + 0.5)),
      y1 = Math.min(Hpx - 1, Math.floor(maxY + 0.5));
    rect = x0 > x1 || y0 > y1 || n === 0 ? null : { x0, y0, x1, y1 };
  }

  fb.clear(o.background);
  let drawn = 0,
    pixels = 0;
  const base = { ok: true as const, faces: m, rear, minimax: rect, bounded, H, near, viewport: vp, T, visible: vis };
  if (!rect) return { ...base, drawn, pixels }; // the body misses the image: nothing to do

  if (o.mode === 'wire') {
    // step 3: the edges of the faces that are not rear faces, each once (src/view/wireframe.ts)
    for (let f = 0; f < m; f++) drawn += vis[f];
    drawWireframe(fb, body.body, T, H, vp, o.wireColor, (f) => vis[f] === 1);
    return { ...base, drawn, pixels };
  }

  const state: RasterState = fullState(fb, o.perspectiveCorrect, o.zBuffer);
  state.x0 = rect.x0;
  state.y0 = rect.y0;
  state.x1 = rect.x1;
  state.y1 = rect.y1;
  if (o.zBuffer) clearDepthRect(fb, rect);
  const program = programs[o.mode],
    raster = rasterizers[o.mode];
  const lighting = o.lighting;
  lighting.eye = o.eye;
  program.begin(body, lighting);
  const proj: EyeToWindow = { width: W, height: Hpx, cx: W / 2, cy: Hpx / 2, k: H * vp.scale, near };
  const stride = 3 + program.varyings;
  const faces = body.faces;
  for (let f = 0; f < m; f++) {
    if (!vis[f]) continue; // a rear face: removed before any work
    program.face(f);
    for (let k = 0; k < 3; k++) {
      const v = faces[3 * f + k];
      eyeTri[k * stride] = eyeV[3 * v];
      eyeTri[k * stride + 1] = eyeV[3 * v + 1];
      eyeTri[k * stride + 2] = eyeV[3 * v + 2];
      program.vertex(v, eyeTri, k * stride + 3);
    }
    drawn++;
    pixels += drawEyeTriangle(fb, eyeTri, proj, program, f, state, raster);
  }
  return { ...base, drawn, pixels };
}

function clearDepthRect(fb: Framebuffer, r: PixelRect): void {
  if (!fb.depth) fb.depth = new Float32Array(fb.width * fb.height);
  for (let y = r.y0; y <= r.y1; y++) {
    const s = fb.rowStart(y);
    fb.depth.fill(Infinity, s + r.x0, s + r.x1 + 1);
  }
}
