// From the scene to the projection plane: points to the eye system (A_o = A_s T, formula 5.1),
// clipping against a near plane z_o = near > 0 in the eye system BEFORE the division, and the
// perspective division of formula 5.9, x_p = x_o H / z_o, y_p = y_o H / z_o.
// Nothing at or behind the eye (z_o ≤ 0), nor in its plane but for rounding, is divided:
// projectPoint gives null for it, and the clippers cut segments and polygons at z_o = near so what
// remains is strictly in front.
// Whether a point is at or behind the eye is decided from its depth computed from P − O (toEyeAt),
// so a point exactly at the eye has z_o = 0 exactly and not the rounding left by [x y z 1] T.

/** The near plane used by the drawing code, as a fraction of H (z_o = H · NEAR_FRACTION). */
const NEAR_FRACTION = 0.01;
export const nearPlane = (H: number): number => H * NEAR_FRACTION;

/** [x y z 1] T for an affine T (last column 0 0 0 1): writes x_o y_o z_o into out at o. */
export function toEye(out: Float64Array | number[], T: ArrayLike<number>, x: number, y: number, z: number, o = 0): void {
  out[o] = x * T[0] + y * T[4] + z * T[8] + T[12];
  out[o + 1] = x * T[1] + y * T[5] + z * T[9] + T[13];
  out[o + 2] = x * T[2] + y * T[6] + z * T[10] + T[14];
}

/**
 * The eye-system point of scene point (x y z) for the eye O of T: T1 (5.2) applied exactly as
 * P − O, then T's rotation part (T2 … T5). Mathematically [x y z 1] T (5.1, 5.6), but the depth
 * z_o is computed directly, not as the difference of rounded products: a point exactly at the
 * eye is exactly (0 0 0), so projectPoint calls it at the eye for every eye.
 */
export function toEyeAt(
  out: Float64Array | number[],
  T: ArrayLike<number>,
  eye: ArrayLike<number>,
  x: number,
  y: number,
  z: number,
  o = 0,
): void {
  const dx = x - eye[0],
    dy = y - eye[1],
    dz = z - eye[2];
  out[o] = dx * T[0] + dy * T[4] + dz * T[8] + 0;
  out[o + 1] = dx * T[1] + dy * T[5] + dz * T[9] + 0;
  out[o + 2] = dx * T[2] + dy * T[6] + dz * T[10] + 0;
}

/** Every vertex (x y z triples) to the eye system; `out` is reused when it is large enough. */
export function transformVertices(vertices: ArrayLike<number>, T: ArrayLike<number>, out?: Float64Array): Float64Array {
  const o = out && out.length >= vertices.length ? out : new Float64Array(vertices.length);
  for (let i = 0; i < vertices.length; i += 3) toEye(o, T, vertices[i], vertices[i + 1], vertices[i + 2], i);
  return o;
}

/**
 * Below this share of its distance from the eye, a point's depth z_o counts as 0: the point is in
 * the eye's plane (z_o = 0 through O), where 5.9 is undefined. Rounding leaves a depth of up to a
 * few 1e-16 |P − O| for a point exactly in that plane (at most about 8 ulps: the products of
 * P − O with T's unit column), which 5.9 would turn into x_p of 1e16 H. A point 1e-13 |P − O|
 * off the plane still projects, to within a few per cent.
 */
const EYE_PLANE = 1e-14;

/**
 * Formula 5.9 for an eye-system point: [x_p, y_p], or null at or behind the eye or in its plane
 * (z_o ≤ EYE_PLANE |P − O|). x_o / z_o is then below 1 / EYE_PLANE, so only a huge H overflows.
 */
export function projectPoint(eyePoint: ArrayLike<number>, H: number): [number, number] | null {
  const x = eyePoint[0],
    y = eyePoint[1],
    z = eyePoint[2];
  if (!inFront(x, y, z)) return null;
  return [(x / z) * H + 0, (y / z) * H + 0]; // formula 5.9 in its own order, x_o / z_o · H
}

/** z_o > EYE_PLANE |P − O|; when |P − O| overflowed, z_o > 0 (5.9 then overflows too, for the caller to refuse). */
function inFront(x: number, y: number, z: number): boolean {
  const r = Math.hypot(x, y, z);
  return z > EYE_PLANE * r || (r === Infinity && z > 0);
}

/** Why projectPoint gives null for an eye-system point, or null when it gives a point. */
export function notProjected(eyePoint: ArrayLike<number>): 'at the eye' | "in the eye's plane" | 'behind the eye' | null {
  const x = eyePoint[0],
    y = eyePoint[1],
    z = eyePoint[2];
  if (inFront(x, y, z)) return null;
  const r = Math.hypot(x, y, z);
  if (r === 0) return 'at the eye';
  return z < -EYE_PLANE * r || r === Infinity ? 'behind the eye' : "in the eye's plane";
}

/**
 * Scene points through T (built for eye O) and formula 5.9: one [x_p, y_p] or null (at or behind
 * the eye, decided from the depth of P − O, see toEyeAt) per point.
 */
export function projectScenePoints(
  points: readonly ArrayLike<number>[],
  T: ArrayLike<number>,
  H: number,
  eye: ArrayLike<number>,
): ([number, number] | null)[] {
  const e = [0, 0, 0];
  return points.map((p) => {
    toEyeAt(e, T, eye, p[0], p[1], p[2]);
    return projectPoint(e, H);
  });
}

/**
 * Clips the eye-system segment a–b to z ≥ near. Writes the kept part as x y z x y z into out
 * (6 numbers) and returns true, or returns false when nothing is in front of the near plane.
 */
export function clipSegmentNear(
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  near: number,
  out: Float64Array | number[],
): boolean {
  if (az < near && bz < near) return false;
  if (az < near) {
    const t = (near - az) / (bz - az);
    ax += t * (bx - ax);
    ay += t * (by - ay);
    az = near;
  } else if (bz < near) {
    const t = (near - bz) / (az - bz);
    bx += t * (ax - bx);
    by += t * (ay - by);
    bz = near;
  }
  out[0] = ax;
  out[1] = ay;
  out[2] = az;
  out[3] = bx;
  out[4] = by;
  out[5] = bz;
  return true;
}

/**
 * Sutherland–Hodgman against the single plane z = near, in the eye system: the n vertices of
 * `poly` (x y z each) become at most n + 1 vertices in `out` (needs 3(n + 1) numbers). Returns the
 * number of vertices kept (0, or ≥ 3 for a polygon with area in front of the plane).
 */
export function clipPolygonNear(poly: ArrayLike<number>, n: number, near: number, out: Float64Array | number[]): number {
  let k = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const ax = poly[i * 3],
      ay = poly[i * 3 + 1],
      az = poly[i * 3 + 2];
    const bx = poly[j * 3],
      by = poly[j * 3 + 1],
      bz = poly[j * 3 + 2];
    const aIn = az >= near,
      bIn = bz >= near;
    if (aIn) {
      out[k * 3] = ax;
      out[k * 3 + 1] = ay;
      out[k * 3 + 2] = az;
      k++;
    }
    if (aIn !== bIn) {
      const t = (near - az) / (bz - az);
      out[k * 3] = ax + t * (bx - ax);
      out[k * 3 + 1] = ay + t * (by - ay);
      out[k * 3 + 2] = near;
      k++;
    }
  }
  return k >= 3 ? k : 0;
}
