// The lab 7 pipeline in software: the body (already placed into [−1, 1], section 7.2) through the
// view transformation T and the perspective projection of lab 5, rear faces removed by one of the
// three tests, then either the wireframe of what remains (step 3) or the faces rasterized with a
// z-buffer by one of the shading programs (constant, Gouraud, Phong). The body's minimax
// rectangle (7.1) bounds the work: nothing is rasterized and no depth is cleared outside it, and
// a body whose rectangle misses the image is skipped whole.
import type { Framebuffer } from '../raster/framebuffer.ts';
import {
  fullState,
  createTriangleRasterizer,
  createMeshRasterizer,
  type RasterState,
  type WindowVertices,
  type TriangleRasterizer,
  type MeshRasterizer,
  type MeshFaces,
} from '../raster/triangle.ts';
import { viewTransform } from '../view/transform.ts';
import type { ShadingMode, SceneBody, SceneOptions, PixelRect, SceneStats } from './scene.ts';
import { transformVertices, nearPlane } from '../view/project.ts';
import { makeViewport, type Viewport } from '../view/viewport.ts';
import { drawWireframe } from '../view/wireframe.ts';
import { backFacesShared } from '../view/backface.ts';
import { FlatShader, GouraudShader, PhongShader, type ShaderProgram } from './shaders.ts';
import { drawEyeTriangle, projectVertices, type EyeToWindow } from './clip.ts';

export { SHADING_MODES, shadeBody, DEFAULT_HALF_EXTENT, defaultLight } from './scene.ts';
export type { ShadingMode, SceneBody, SceneOptions, PixelRect, SceneStats } from './scene.ts';

const programs: Record<Exclude<ShadingMode, 'wire'>, ShaderProgram> = {
  flat: new FlatShader(),
  gouraud: new GouraudShader(),
  phong: new PhongShader(),
};
/** One instance of the one rasterizer per program (see createTriangleRasterizer), and of the mesh rasterizer. */
const rasterizers = { flat: createTriangleRasterizer(), gouraud: createTriangleRasterizer(), phong: createTriangleRasterizer() };
const meshRasterizers = { flat: createMeshRasterizer(), gouraud: createMeshRasterizer(), phong: createMeshRasterizer() };
// Per-vertex and per-face work arrays, grown as bodies need and reused from frame to frame.
let eyeV: Float64Array = new Float64Array(0);
let visible = new Uint8Array(0);
let projScratch = new Float64Array(0);
let codes = new Uint8Array(0);
const win: WindowVertices = { X: new Float64Array(0), Y: new Float64Array(0), iz: new Float64Array(0) };
const eyeTri = new Float64Array(3 * 16);

// Speed: a big body's faces mostly cover a pixel or less, so the cost is per face.
// Every vertex is transformed, projected, snapped and classified against the clip planes once per
// frame and shared by its faces; the three back-face tests run in one pass from those values; a
// face inside every clip plane goes to the mesh rasterizer straight from the shared vertices (no
// copy, no clipping), which leaves at once when no pixel centre can be covered; only faces across
// a clip plane take drawEyeTriangle. Every number is the one the straightforward pipeline computes, so
// the picture is the same (tests/unit/shading/frame-equal.test.ts keeps that pipeline to compare).
export function renderScene(fb: Framebuffer, body: SceneBody, o: SceneOptions): SceneStats {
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
  if (projScratch.length < 3 * n) projScratch = new Float64Array(3 * n);
  const vis = visible.subarray(0, m);
  const rear = backFacesShared(
    body.faces,
    body.planes,
    body.faceCentres,
    eyeV.subarray(0, 3 * n),
    o.eye,
    H,
    o.backFaces === 'off' ? 'angle' : o.backFaces,
    vis,
    projScratch,
  );
  if (o.backFaces === 'off') vis.fill(1);

  // minimax (7.1) of the projected vertices, in window pixels
  projectedBounds(eyeV, n, H, near, vp);
  const { minX, minY, maxX, maxY, bounded, inFront } = bounds;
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
    drawn = o.backFaces === 'off' ? m : m - rear[o.backFaces]; // the faces marked visible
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
    raster = rasterizers[o.mode],
    meshRaster = meshRasterizers[o.mode];
  const lighting = o.lighting;
  lighting.eye = o.eye;
  program.begin(body, lighting, true); // vertex values when a face needs them
  const proj: EyeToWindow = { width: W, height: Hpx, cx: W / 2, cy: Hpx / 2, k: H * vp.scale, near };
  if (win.X.length < n) {
    win.X = new Float64Array(n);
    win.Y = new Float64Array(n);
    win.iz = new Float64Array(n);
    codes = new Uint8Array(n);
  }
  projectVertices(eyeV, n, proj, win, codes);
  drawn = o.backFaces === 'off' ? m : m - rear[o.backFaces]; // the faces marked visible
  pixels = drawFaces(fb, body.faces, m, vis, program, raster, meshRaster, state, proj);
  return { ...base, drawn, pixels };
}

// The two hot loops live in functions of their own: V8 then optimises each whole, instead of
// replacing renderScene mid-loop (on-stack replacement), which deoptimised at every frame.

const bounds = { minX: 0, minY: 0, maxX: 0, maxY: 0, bounded: true, inFront: 0 };

/** The extremes of the projected vertices in window pixels (those in front of the near plane) into `bounds`. */
function projectedBounds(eyeV: Float64Array, n: number, H: number, near: number, vp: Viewport): void {
  // pixelX and pixelY of src/view/viewport.ts written out (the same sums), so that nothing is
  // passed to a call per vertex
  const ox = vp.width / 2 - 0.5,
    oy = vp.height / 2 - 0.5,
    sc = vp.scale;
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
    const px = ox + xp * sc,
      py = oy + yp * sc;
    if (px < minX) minX = px;
    if (px > maxX) maxX = px;
    if (py < minY) minY = py;
    if (py > maxY) maxY = py;
  }
  bounds.minX = minX;
  bounds.minY = minY;
  bounds.maxX = maxX;
  bounds.maxY = maxY;
  bounds.bounded = bounded;
  bounds.inFront = inFront;
}

/** The visible faces through the program (win and codes filled for this frame); returns the painted pixels. */
function drawFaces(
  fb: Framebuffer,
  faces: Uint32Array,
  m: number,
  vis: Uint8Array,
  program: ShaderProgram,
  raster: TriangleRasterizer,
  meshRaster: MeshRasterizer,
  state: RasterState,
  proj: EyeToWindow,
): number {
  const stride = 3 + program.varyings;
  const eye = eyeV;
  const perVertex = program.perVertex; // (after begin: a program may replace its arrays there)
  mesh.faces = faces;
  mesh.visible = vis;
  mesh.codes = codes;
  let pixels = 0;
  for (let f = 0; f < m; f++) {
    // The faces inside every clip plane straight from the shared vertices, up to the next face
    // across a clip plane; the rasterizer leaves a face at once when it covers no pixel centre,
    // and calls the program's face step (lighting its vertices by 7.7) only before its first pixel.
    pixels += meshRaster(fb, win, mesh, f, m, perVertex, program, state, true, 0);
    f = mesh.stop;
    if (f >= m) break;
    // across a clip plane (or beyond the rasterizer's range): clipped in the eye system
    program.face(f);
    for (let k = 0; k < 3; k++) {
      const v = faces[3 * f + k];
      eyeTri[k * stride] = eye[3 * v];
      eyeTri[k * stride + 1] = eye[3 * v + 1];
      eyeTri[k * stride + 2] = eye[3 * v + 2];
      program.vertex(v, eyeTri, k * stride + 3);
    }
    pixels += drawEyeTriangle(fb, eyeTri, proj, program, f, state, raster);
  }
  return pixels;
}
const mesh: MeshFaces = { faces: new Uint32Array(0), visible: new Uint8Array(0), codes: new Uint8Array(0), stop: 0 };

function clearDepthRect(fb: Framebuffer, r: PixelRect): void {
  if (!fb.depth) fb.depth = new Float32Array(fb.width * fb.height);
  for (let y = r.y0; y <= r.y1; y++) {
    const s = fb.rowStart(y);
    fb.depth.fill(Infinity, s + r.x0, s + r.x1 + 1);
  }
}

// Each of the frame's loops over vertices or faces runs once per frame, so V8 compiles it by
// on-stack replacement, in the middle of the loop; code after the loop that has never run with
// type feedback then deoptimises, at every frame (seen with --trace-deopt: about a tenth of the
// frame's time). V8 keeps feedback only for a function called several times, so each of them
// runs here thirty times over a small made-up mesh (one vertex behind the eye, so that both
// ways through each loop are taken) before any frame.
{
  const eyeV = Float64Array.of(0.1, 0.2, 2, -0.3, 0.1, 2.5, 0.2, -0.4, 3, 0.1, 0.1, -1);
  const faces = Uint32Array.of(0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2);
  const planes = Float64Array.of(0, 0, 1, -0.5, 1, 0, 0, 0.2, 0, 1, 0, -0.1, -1, -1, -1, 1);
  const centres = Float64Array.of(0.1, 0, 0.3, 0, 0.1, 0.2, 0.2, 0, 0.1, 0, 0, 0);
  const vp = makeViewport(8, 8, 1),
    out = new Uint8Array(4),
    scratch = new Float64Array(12);
  for (let i = 0; i < 30; i++) {
    projectedBounds(eyeV, 4, 1, 0.01, vp);
    backFacesShared(faces, planes, centres, eyeV, [0.5, 0.25, 3.5], 1, 'angle', out, scratch);
  }
}
