// WebGL's placement of a scene, computed on the CPU: gl-matrix lookAt(O, G, up) with up =
// viewUp(T) (the scene's (0 0 1) made perpendicular to the view; with the eye straight above or
// below the gaze, where (0 0 1) is parallel to the view, the up our α = 0 gives) and
// perspective(fovy, aspect, near, far) chosen so the GL frustum matches our H and viewport
// (viewport.ts glFrustum). The WebGL renderers of labs 5 and 7 draw with these matrices, and
// glPixel measures, in the same Float32, how far WebGL's vertices are from our projection.
import { mat4, vec4 } from 'gl-matrix';
import { glFrustum, type Viewport } from './viewport.ts';
import { nearPlane } from './project.ts';
import { viewTransform, viewUp } from './transform.ts';

/** gl-matrix's EPSILON, below which its lookAt takes the eye for the centre. */
const LOOKAT_EPSILON = 1e-6;

export interface GlMatrices {
  view: mat4;
  proj: mat4;
}

/**
 * lookAt + perspective matched to formula 5.9 with plane distance H and the shared viewport; the
 * up vector is the one of our T (viewUp), so the two agree for every eye. Eye = gaze: identity
 * view. `far` is the far plane (lab 7's depth buffer wants it near the scene).
 */
export function glMatrices(eye: ArrayLike<number>, gaze: ArrayLike<number>, H: number, vp: Viewport, far = H * 1e4): GlMatrices {
  const v = viewTransform(eye, gaze);
  const up = v.ok ? viewUp(v.T) : [0, 0, 1];
  const d = [eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]];
  const m = Math.max(Math.abs(d[0]), Math.abs(d[1]), Math.abs(d[2]));
  let view: mat4;
  if (m > 0 && m < LOOKAT_EPSILON * 10) {
    // lookAt gives the identity for an eye within its EPSILON (1e-6) of the centre on every axis;
    // its rotation depends on the direction only, so it is taken for O − G scaled to size 1, and
    // the translation column set to −R O as lookAt(O, G) computes it
    const k = 1 / m;
    view = mat4.lookAt(mat4.create(), [d[0] * k, d[1] * k, d[2] * k], [0, 0, 0], [up[0], up[1], up[2]]);
    for (let r = 0; r < 3; r++) view[12 + r] = -(view[r] * eye[0] + view[4 + r] * eye[1] + view[8 + r] * eye[2]);
  } else view = mat4.lookAt(mat4.create(), [eye[0], eye[1], eye[2]], [gaze[0], gaze[1], gaze[2]], [up[0], up[1], up[2]]);
  const { fovy, aspect } = glFrustum(vp, H);
  const proj = mat4.perspective(mat4.create(), fovy, aspect, nearPlane(H), far);
  return { view, proj };
}

const tmp = vec4.create();
/**
 * Pixel coordinates (integer = pixel centre, y up) where WebGL puts scene point p, or null behind
 * the near plane (clip z < −w), where WebGL clips it: a point in the eye's plane has w ≈ 0 there.
 */
export function glPixel(m: GlMatrices, vp: Viewport, x: number, y: number, z: number): [number, number] | null {
  vec4.set(tmp, Math.fround(x), Math.fround(y), Math.fround(z), 1);
  vec4.transformMat4(tmp, tmp, m.view);
  vec4.transformMat4(tmp, tmp, m.proj);
  if (!(tmp[3] > 0) || !(tmp[2] >= -tmp[3])) return null;
  const nx = tmp[0] / tmp[3],
    ny = tmp[1] / tmp[3];
  return [((nx + 1) / 2) * vp.width - 0.5, ((ny + 1) / 2) * vp.height - 0.5]; // window coordinates − 0.5
}
