// One frame of lab 7 as its stages, beside renderScene and without touching its hot
// path: the rear faces found by the chosen test drawn in another colour first, then the visible
// triangles in drawing order, the first k of them (renderScene on the body cut after a face:
// every number is the frame's own, only the later faces are missing), the z-buffer as a grey
// image, and for one face what the frame computed about it: its normal, L, the three back-face
// tests' values (7.1), (4.9), (7.2)/(7.3) and its intensity by (7.7).
import type { Framebuffer } from '../raster/framebuffer.ts';
import { rgba } from '../raster/color.ts';
import { drawWireframe } from '../view/wireframe.ts';
import { EDGE_ON, frontByArea, homogeneousCorners } from '../view/backface.ts';
import type { Viewport } from '../view/viewport.ts';
import type { SceneBody, SceneOptions } from './render.ts';

/** The same scene with only its first k faces (the rest are not drawn). */
export function prefixScene(scene: SceneBody, k: number): SceneBody {
  const m = scene.faces.length / 3;
  k = Math.max(0, Math.min(m, Math.floor(k)));
  if (k === m) return scene;
  return {
    ...scene,
    faces: scene.faces.subarray(0, 3 * k),
    planes: scene.planes.subarray(0, 4 * k),
    faceNormals: scene.faceNormals.subarray(0, 3 * k),
    faceCentres: scene.faceCentres.subarray(0, 3 * k),
  };
}

/** The indices of the faces marked visible, in drawing order. */
export function drawOrder(visible: Uint8Array): Uint32Array {
  let n = 0;
  for (let f = 0; f < visible.length; f++) if (visible[f]) n++;
  const out = new Uint32Array(n);
  for (let f = 0, j = 0; f < visible.length; f++) if (visible[f]) out[j++] = f;
  return out;
}

/** Triangles per step so that `n` triangles take at most `maxSteps` steps (1 for a small body). */
export function chunkSize(n: number, maxSteps = 200): number {
  return Math.max(1, Math.ceil(n / Math.max(1, maxSteps)));
}

export const REAR_COLOUR = rgba(230, 70, 70);

/** Stage 1: every face as a wireframe, the rear ones (visible[f] = 0) in `rear`, the others over them in `front`. */
export function drawRearStage(
  fb: Framebuffer,
  scene: SceneBody,
  T: ArrayLike<number>,
  H: number,
  vp: Viewport,
  visible: Uint8Array,
  background: number,
  front: number,
  rear = REAR_COLOUR,
): void {
  fb.clear(background);
  drawWireframe(fb, scene.body, T, H, vp, rear, (f) => visible[f] === 0);
  drawWireframe(fb, scene.body, T, H, vp, front, (f) => visible[f] === 1);
}

/**
 * The z-buffer of `fb` as a grey image in `out` (same size): the nearest depth white, the
 * farthest dark grey, pixels no face reached (depth ∞) black. Returns the depth range or null.
 */
export function depthImage(fb: Framebuffer, out: Framebuffer): [number, number] | null {
  const d = fb.depth;
  out.clear(rgba(0, 0, 0));
  if (!d) return null;
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < d.length; i++) {
    const z = d[i];
    if (z === Infinity || z !== z) continue;
    if (z < lo) lo = z;
    if (z > hi) hi = z;
  }
  if (lo > hi) return null;
  const span = hi - lo || 1;
  for (let y = 0; y < fb.height; y++) {
    const s = fb.rowStart(y);
    for (let x = 0; x < fb.width; x++) {
      const z = d[s + x];
      if (z === Infinity || z !== z) continue;
      const g = Math.round(255 - 195 * ((z - lo) / span));
      out.setPixel(x, y, rgba(g, g, g));
    }
  }
  return [lo, hi];
}

export interface FaceInfo {
  face: number;
  /** The unit outward normal N. */
  normal: [number, number, number];
  /** The unit vector from the face's centre towards the light. */
  L: [number, number, number];
  /** (7.1): cos α between N and the vector from the centre to the eye. */
  cos: number;
  /** (4.9): A x + B y + C z + D at the eye. */
  plane: number;
  /** (7.2)/(7.3): twice the signed area of the projected triangle (null when a vertex is at or behind the eye). */
  area: number | null;
  /** Each test's verdict: true = not a rear face (the page's convention, EDGE_ON counting as rear). */
  visible: { angle: boolean; plane: boolean; projection: boolean };
  /** L·N and the intensity of (7.7), I_a k_a + I_i k_d (L·N) (0 when L·N < 0), clamped to 0..255. */
  LN: number;
  intensity: number;
}

/** What the frame computes about face f (scene coordinates; T, H those of the frame). */
export function faceInfo(
  scene: SceneBody,
  o: Pick<SceneOptions, 'eye' | 'lighting'>,
  T: ArrayLike<number>,
  H: number,
  f: number,
): FaceInfo {
  const v = scene.vertices,
    F = scene.faces,
    pl = scene.planes;
  const [A, B, C, D] = [pl[4 * f], pl[4 * f + 1], pl[4 * f + 2], pl[4 * f + 3]];
  const len = Math.hypot(A, B, C) || 1;
  const normal: [number, number, number] = [A / len, B / len, C / len];
  const c = [0, 1, 2].map((k) => (v[F[3 * f] * 3 + k] + v[F[3 * f + 1] * 3 + k] + v[F[3 * f + 2] * 3 + k]) / 3);
  const eye = o.eye,
    light = o.lighting.light;
  const toEye = [eye[0] - c[0], eye[1] - c[1], eye[2] - c[2]];
  const eyeLen = Math.hypot(toEye[0], toEye[1], toEye[2]);
  const cos = eyeLen > 0 ? (normal[0] * toEye[0] + normal[1] * toEye[1] + normal[2] * toEye[2]) / eyeLen : 0;
  const plane = A * eye[0] + B * eye[1] + C * eye[2] + D;
  const planeTol = EDGE_ON * (Math.abs(A * eye[0]) + Math.abs(B * eye[1]) + Math.abs(C * eye[2]) + Math.abs(D));
  // (7.2)/(7.3) from the projected corners (5.9), as visibleFacesByProjection computes them
  const h = new Float64Array(9);
  let area: number | null = null,
    areaVisible = false;
  if (homogeneousCorners(v, F, f, T, H, h)) {
    const p = [h[0] / h[2], h[1] / h[2], h[3] / h[5], h[4] / h[5], h[6] / h[8], h[7] / h[8]];
    area = (p[2] - p[0]) * (p[5] - p[1]) - (p[3] - p[1]) * (p[4] - p[0]);
    areaVisible = frontByArea(p[0], p[1], p[2], p[3], p[4], p[5]) === 1;
  }
  const l = [light[0] - c[0], light[1] - c[1], light[2] - c[2]];
  const ll = Math.hypot(l[0], l[1], l[2]) || 1;
  const L: [number, number, number] = [l[0] / ll, l[1] / ll, l[2] / ll];
  const LN = L[0] * normal[0] + L[1] * normal[1] + L[2] * normal[2];
  const m = o.lighting;
  const I = m.Ia * m.ka + m.Ii * m.kd * Math.max(0, LN);
  return {
    face: f,
    normal,
    L,
    cos,
    plane,
    area,
    visible: { angle: cos > EDGE_ON, plane: plane > planeTol, projection: areaVisible },
    LN,
    intensity: Math.min(255, Math.max(0, I)),
  };
}

/**
 * The face drawn nearest at pixel (x, y) (window coordinates, y up, integer = pixel centre) among
 * `faces`, or -1: each projected triangle (through T, H and vp) that contains the point, the one
 * with the smallest eye z there. Faces with a vertex at or behind the eye are skipped.
 */
export function pickFace(
  scene: SceneBody,
  T: ArrayLike<number>,
  H: number,
  vp: Viewport,
  faces: ArrayLike<number>,
  x: number,
  y: number,
): number {
  const v = scene.vertices,
    F = scene.faces;
  const ox = vp.width / 2 - 0.5,
    oy = vp.height / 2 - 0.5,
    sc = vp.scale;
  const P = new Float64Array(9);
  let best = -1,
    bestZ = Infinity;
  for (let j = 0; j < faces.length; j++) {
    const f = faces[j];
    if (!homogeneousCorners(v, F, f, T, H, P)) continue;
    for (let k = 0; k < 3; k++) {
      // (x_o, y_o, z_o / H) → window position (5.9 and the viewport) and the depth z_o
      const h = P[3 * k + 2];
      P[3 * k] = ox + (P[3 * k] / h) * sc;
      P[3 * k + 1] = oy + (P[3 * k + 1] / h) * sc;
      P[3 * k + 2] = h * H;
    }
    const d = (P[4] - P[7]) * (P[0] - P[6]) + (P[6] - P[3]) * (P[1] - P[7]);
    if (d === 0) continue;
    const a = ((P[4] - P[7]) * (x - P[6]) + (P[6] - P[3]) * (y - P[7])) / d;
    const b = ((P[7] - P[1]) * (x - P[6]) + (P[0] - P[6]) * (y - P[7])) / d;
    const c = 1 - a - b;
    if (a < 0 || b < 0 || c < 0) continue;
    const z = a * P[2] + b * P[5] + c * P[8];
    if (z < bestZ) {
      bestZ = z;
      best = f;
    }
  }
  return best;
}
