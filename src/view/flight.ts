// The camera flight of assignment 6.3, step 5: the eye (or the gaze) moves along the Bezier curve,
// and the body is drawn from there as a wireframe with the rear faces removed by the angle between
// the face normal and the vector towards the observer (formula 7.1). No DOM: runs in Node tests.
import type { BezierCurve, BezierMethod } from '../geometry/bezier.ts';
import type { Body } from '../geometry/body.ts';
import type { Framebuffer } from '../raster/framebuffer.ts';
import { visibleFacesByAngle } from './backface.ts';
import { viewTransform } from './transform.ts';
import { makeViewport, type Viewport } from './viewport.ts';
import { drawWireframe, drawSceneSegment } from './wireframe.ts';

export type Moving = 'eye' | 'gaze';

export interface Camera {
  eye: Float64Array;
  gaze: Float64Array;
}

/** Where the camera is at t: the moving point is p(t) on the curve, the other one is `fixed`. */
export function flightCamera(
  curve: BezierCurve,
  t: number,
  method: BezierMethod,
  moving: Moving,
  fixed: ArrayLike<number>,
  out: Camera,
): Camera {
  const onCurve = moving === 'eye' ? out.eye : out.gaze;
  const other = moving === 'eye' ? out.gaze : out.eye;
  curve.point(t, method, onCurve);
  other[0] = fixed[0];
  other[1] = fixed[1];
  other[2] = fixed[2];
  return out;
}

let mask = new Uint8Array(0);
const visible = (f: number): boolean => mask[f] === 1;

/**
 * Which faces are drawn from this eye: 1 where the angle between the outward normal and the
 * vector from the face's centre towards the eye is below 90° (7.1), 0 for rear faces.
 */
export function visibleFaces(body: Body, eye: ArrayLike<number>): Uint8Array {
  if (mask.length < body.faceCount) mask = new Uint8Array(body.faceCount);
  return visibleFacesByAngle(body.vertices, body.faces, body.planes, eye, mask.subarray(0, body.faceCount));
}

export interface FlightColors {
  background: number;
  body: number;
  path: number;
}

export type FlightResult = { ok: true; H: number; visible: number; faces: number } | { ok: false; error: string };

let vpCache: Viewport | null = null;

/**
 * Draws one frame: clears fb, optionally the curve (flat xyz samples) faintly, then the body's
 * visible faces as a wireframe through T (5.6) and formula 5.9, with `halfExtent` plane units
 * from the centre to the nearer edge.
 */
export function renderFlight(
  fb: Framebuffer,
  body: Body,
  cam: Camera,
  halfExtent: number,
  colors: FlightColors,
  path: Float64Array | null,
): FlightResult {
  fb.clear(colors.background);
  const view = viewTransform(cam.eye, cam.gaze);
  if (!view.ok) return { ok: false, error: view.error };
  const { T, H } = view;
  if (!vpCache || vpCache.width !== fb.width || vpCache.height !== fb.height || vpCache.halfExtent !== halfExtent)
    vpCache = makeViewport(fb.width, fb.height, halfExtent);
  const vp = vpCache;
  if (path) {
    for (let k = 3; k < path.length; k += 3)
      drawSceneSegment(fb, T, H, vp, path[k - 3], path[k - 2], path[k - 1], path[k], path[k + 1], path[k + 2], colors.path);
  }
  const m = visibleFaces(body, cam.eye);
  let n = 0;
  for (let f = 0; f < body.faceCount; f++) n += m[f];
  drawWireframe(fb, body, T, H, vp, colors.body, visible);
  return { ok: true, H, visible: n, faces: body.faceCount };
}
