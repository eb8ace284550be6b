// Step 3 of 4.10: the body drawn in parallel projection, scaled to fit, as a wireframe of our
// Bresenham lines through the shared viewport, the test point marked. Either with one coordinate
// set to 0 (z = 0: the assignment's drawing, seen from above), or seen from a direction `eye`
// (from the body's centre) with the scene's z up on screen, so that a body stands on its up axis;
// the orbit turns that direction. Both are the same map: a point goes to (its offset from the
// centre) · right, · up on the plane.
import type { Body } from '../geometry/body.ts';
import type { Verdict } from '../geometry/inside.ts';
import type { Framebuffer } from '../raster/framebuffer.ts';
import { drawLine } from '../raster/line.ts';
import { rgba } from '../raster/color.ts';
import { makeViewport, pixelX, pixelY, type Viewport } from './viewport.ts';

export type DropAxis = 'x' | 'y' | 'z';
/** A drawing along an axis (that coordinate set to 0), or from the direction `eye` (x y z from the body's centre). */
export type OrthoDirection = DropAxis | readonly number[];

/** The map of a drawing: plane x = (q − centre) · right, plane y = (q − centre) · up, then the viewport. */
export interface OrthoProjection {
  right: [number, number, number];
  up: [number, number, number];
  centre: readonly number[];
  vp: Viewport;
}

const UNIT: Record<DropAxis, [[number, number, number], [number, number, number]]> = {
  z: [
    [1, 0, 0],
    [0, 1, 0],
  ],
  y: [
    [1, 0, 0],
    [0, 0, 1],
  ],
  x: [
    [0, 1, 0],
    [0, 0, 1],
  ],
};

const BACKGROUND = rgba(255, 255, 255);
export const EDGE = rgba(36, 88, 198);
const MARK: Record<Verdict, number> = { inside: rgba(27, 127, 59), outside: rgba(179, 38, 30), surface: rgba(214, 120, 0) };

/** The two kept coordinates for a dropped axis: z → (x, y), y → (x, z), x → (y, z). */
const kept = (axis: DropAxis): [number, number] => (axis === 'z' ? [0, 1] : axis === 'y' ? [0, 2] : [1, 2]);

/** Plane units = scene units about the body's centre; the body's larger kept side fills 90 %. */
export function orthoViewport(body: Body, axis: DropAxis, width: number, height: number): Viewport {
  const [a, b] = kept(axis);
  const half = Math.max(body.size[a], body.size[b]) / 2 / 0.9;
  return makeViewport(width, height, half > 0 ? half : 1);
}

/**
 * Right and up on screen for a view from `eye` (a direction from the body's centre): right =
 * forward × z, up = right × forward, so the scene's z points up; straight above (or below) the
 * body, where z gives no right, x is right as in the z = 0 drawing. Null for a zero direction.
 */
export function eyeBasis(eye: readonly number[]): { right: [number, number, number]; up: [number, number, number] } | null {
  const r = Math.hypot(eye[0], eye[1], eye[2]);
  if (!(r > 0) || !Number.isFinite(r)) return null;
  const f = [-eye[0] / r, -eye[1] / r, -eye[2] / r];
  let right: [number, number, number] = [f[1], -f[0], 0]; // f × (0, 0, 1)
  const n = Math.hypot(right[0], right[1]);
  right = n > 1e-9 ? [right[0] / n, right[1] / n, 0] : [1, 0, 0];
  const up: [number, number, number] = [
    right[1] * f[2] - right[2] * f[1],
    right[2] * f[0] - right[0] * f[2],
    right[0] * f[1] - right[1] * f[0],
  ];
  return { right, up };
}

const radii = new WeakMap<Body, number>();
/** The largest distance of a vertex from the body's centre (the drawing's scale from any direction). */
function radius(body: Body): number {
  let r = radii.get(body);
  if (r === undefined) {
    r = 0;
    const v = body.vertices,
      c = body.centre;
    for (let i = 0; i < v.length; i += 3) r = Math.max(r, Math.hypot(v[i] - c[0], v[i + 1] - c[1], v[i + 2] - c[2]));
    radii.set(body, r);
  }
  return r;
}

/**
 * The drawing's map for an axis (the viewport of orthoViewport) or a direction: from a direction
 * the body's bounding sphere fills 90 %, so the scale stays while the view turns.
 */
export function orthoProjection(body: Body, view: OrthoDirection, width: number, height: number): OrthoProjection {
  if (typeof view === 'string') {
    const [right, up] = UNIT[view];
    return { right, up, centre: body.centre, vp: orthoViewport(body, view, width, height) };
  }
  const basis = eyeBasis(view) ?? { right: UNIT.z[0], up: UNIT.z[1] };
  const half = radius(body) / 0.9;
  return { ...basis, centre: body.centre, vp: makeViewport(width, height, Number.isFinite(half) && half > 0 ? half : 1) };
}

/** Pixel coordinates (integer = pixel centre, y up) of the scene point q[o], q[o+1], q[o+2]. */
export function orthoPixel(m: OrthoProjection, q: ArrayLike<number>, o = 0): [number, number] {
  const out = new Float64Array(2);
  pixelInto(m, q, o, out);
  return [out[0], out[1]];
}

const a = new Float64Array(2),
  b = new Float64Array(2);
/** orthoPixel into `out` (no allocation: the wireframe's loop). */
function pixelInto(m: OrthoProjection, q: ArrayLike<number>, o: number, out: Float64Array): void {
  const x = q[o] - m.centre[0],
    y = q[o + 1] - m.centre[1],
    z = q[o + 2] - m.centre[2];
  const { right: r, up: u } = m;
  out[0] = pixelX(m.vp, x * r[0] + y * r[1] + z * r[2]);
  out[1] = pixelY(m.vp, x * u[0] + y * u[1] + z * u[2]);
}

export function drawOrthographic(fb: Framebuffer, body: Body, m: OrthoProjection, point: readonly number[], verdict: Verdict): void {
  fb.clear(BACKGROUND);
  const v = body.vertices,
    E = body.edges;
  for (let e = 0; e < E.length; e += 2) {
    pixelInto(m, v, E[e] * 3, a);
    pixelInto(m, v, E[e + 1] * 3, b);
    drawLine(fb, a[0], a[1], b[0], b[1], EDGE);
  }
  // the test point: a cross of 2 × 11 pixels and a ring around it
  const [fx, fy] = orthoPixel(m, point);
  const px = Math.round(fx),
    py = Math.round(fy);
  const c = MARK[verdict];
  for (let d = -5; d <= 5; d++) {
    fb.setPixel(px + d, py, c);
    fb.setPixel(px, py + d, c);
    fb.setPixel(px + d, py + 1, c);
    fb.setPixel(px + 1, py + d, c);
  }
  for (let t = 0; t < 64; t++) {
    const ang = (t / 64) * 2 * Math.PI;
    fb.setPixel(Math.round(px + 8 * Math.cos(ang)), Math.round(py + 8 * Math.sin(ang)), c);
  }
}
