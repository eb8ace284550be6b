// A body as a wireframe with our Bresenham lines: every vertex through T once, each unique edge
// (body.edges, computed once when the body is built) clipped at the near plane in the eye system,
// divided by formula 5.9, mapped by THE viewport, clipped to the framebuffer and drawn once.
// No allocation per edge: scratch arrays live at module scope and grow with the largest body.
import type { Framebuffer } from '../raster/framebuffer.ts';
import { drawLine } from '../raster/line.ts';
import type { Body } from '../geometry/body.ts';
import { NO_EDGE } from '../geometry/body-shape.ts';
import { clipSegmentNear, nearPlane, transformVertices, toEye } from './project.ts';
import { pixelX, pixelY, type Viewport } from './viewport.ts';

let eye = new Float64Array(0);
let stamp = new Uint32Array(0);
let frame = 0;
const seg = new Float64Array(6);
const clip = new Float64Array(4);

/**
 * Draws `body` seen through T (and formula 5.9 with plane distance H) into fb. With faceVisible,
 * only the edges of visible faces are drawn (each still once); without it, every edge.
 */
export function drawWireframe(
  fb: Framebuffer,
  body: Body,
  T: ArrayLike<number>,
  H: number,
  viewport: Viewport,
  color: number,
  faceVisible?: (face: number) => boolean,
): void {
  if (eye.length < body.vertices.length) eye = new Float64Array(body.vertices.length);
  transformVertices(body.vertices, T, eye);
  const near = nearPlane(H);
  const E = body.edges;
  if (!faceVisible) {
    for (let e = 0; e < E.length; e += 2) drawEyeEdge(fb, viewport, H, near, E[e] * 3, E[e + 1] * 3, color);
    return;
  }
  const edgeCount = E.length / 2;
  if (stamp.length < edgeCount) {
    stamp = new Uint32Array(edgeCount);
    frame = 0;
  }
  if (++frame === 0xffffffff) {
    stamp.fill(0);
    frame = 1;
  }
  const FE = body.faceEdges;
  for (let f = 0; f < body.faceCount; f++) {
    if (!faceVisible(f)) continue;
    for (let k = 0; k < 3; k++) {
      const e = FE[f * 3 + k];
      if (e === NO_EDGE || stamp[e] === frame) continue;
      stamp[e] = frame;
      drawEyeEdge(fb, viewport, H, near, E[e * 2] * 3, E[e * 2 + 1] * 3, color);
    }
  }
}

function drawEyeEdge(fb: Framebuffer, vp: Viewport, H: number, near: number, a: number, b: number, color: number): void {
  if (!clipSegmentNear(eye[a], eye[a + 1], eye[a + 2], eye[b], eye[b + 1], eye[b + 2], near, seg)) return;
  drawProjected(fb, vp, H, color);
}

/** Draws the scene segment (x1 y1 z1)–(x2 y2 z2) through T, near-clipped, as drawWireframe does. */
export function drawSceneSegment(
  fb: Framebuffer,
  T: ArrayLike<number>,
  H: number,
  vp: Viewport,
  x1: number,
  y1: number,
  z1: number,
  x2: number,
  y2: number,
  z2: number,
  color: number,
): void {
  toEye(seg, T, x1, y1, z1, 0);
  toEye(seg, T, x2, y2, z2, 3);
  if (!clipSegmentNear(seg[0], seg[1], seg[2], seg[3], seg[4], seg[5], nearPlane(H), seg)) return;
  drawProjected(fb, vp, H, color);
}

/** seg (eye system, z ≥ near) → formula 5.9 → pixels → clipped to the framebuffer → drawLine. */
function drawProjected(fb: Framebuffer, vp: Viewport, H: number, color: number): void {
  const x0 = pixelX(vp, (seg[0] * H) / seg[2]),
    y0 = pixelY(vp, (seg[1] * H) / seg[2]);
  const x1 = pixelX(vp, (seg[3] * H) / seg[5]),
    y1 = pixelY(vp, (seg[4] * H) / seg[5]);
  if (!clipToRect(x0, y0, x1, y1, -1, -1, fb.width, fb.height)) return;
  drawLine(fb, clip[0], clip[1], clip[2], clip[3], color);
}

/**
 * Liang–Barsky clip of (x0 y0)–(x1 y1) to [xmin, xmax] × [ymin, ymax] into `clip`, so drawLine
 * never walks pixels far outside the framebuffer (a near-clipped edge can end very far away).
 */
function clipToRect(x0: number, y0: number, x1: number, y1: number, xmin: number, ymin: number, xmax: number, ymax: number): boolean {
  const dx = x1 - x0,
    dy = y1 - y0;
  t0 = 0;
  t1 = 1;
  if (!edge(-dx, x0 - xmin) || !edge(dx, xmax - x0) || !edge(-dy, y0 - ymin) || !edge(dy, ymax - y0)) return false;
  clip[0] = x0 + t0 * dx;
  clip[1] = y0 + t0 * dy;
  clip[2] = x0 + t1 * dx;
  clip[3] = y0 + t1 * dy;
  return true;
}
let t0 = 0,
  t1 = 1;
function edge(p: number, q: number): boolean {
  if (p === 0) return q >= 0;
  const r = q / p;
  if (p < 0) {
    if (r > t1) return false;
    if (r > t0) t0 = r;
  } else {
    if (r < t0) return false;
    if (r < t1) t1 = r;
  }
  return true;
}
