// Point in body (section 4.8). A convex body: V is inside when every VR_i < 0 (4.12), outside when
// some VR_i > 0 (4.13), on the surface otherwise. Any other body: a ray from V and the parity of
// its crossings with the faces (odd = inside). A ray that grazes an edge or a vertex, or runs in the
// plane of a face, is thrown away and another direction is tried, so every counted crossing is
// a clean pass through one triangle's interior. Bodies with holes (not closed) take the majority of
// three clean rays.
import type { Body } from './body.ts';

export type Verdict = 'inside' | 'outside' | 'surface';
export interface InsideResult {
  verdict: Verdict;
  method: 'convex' | 'ray-casting';
}

// Fixed, "irrational" directions (not along axes or face diagonals of typical models).
/* eslint-disable no-loss-of-precision -- fixed directions written as generated; the last digits do not matter */
const DIRECTIONS: readonly (readonly [number, number, number])[] = [
  [0.5773502691896258, 0.6086298199126479, 0.5442226706014745],
  [-0.3129103512906342, 0.8251452340019231, -0.4703928160325116],
  [0.7216878364870322, -0.223606797749979, 0.6549285713845238],
  [-0.6514587452036214, -0.5129881410349317, 0.5589121401527316],
  [0.1234872910284451, -0.9411285112073391, -0.3147263827219411],
  [0.8714552217304551, 0.3217128911437251, -0.3704198021562137],
  [-0.4125123781269934, 0.1928481273648231, 0.8903981726512437],
  [0.2871236512387123, 0.4412873461823416, -0.8500128123126781],
  [-0.9012837123987123, 0.2281273612873612, -0.3683712311267313],
  [0.3871263871263873, -0.6123987123987123, -0.6891231239871238],
  [-0.1129837123981274, -0.2938712398712398, 0.9491283712983712],
  [0.6128371239871293, 0.7812398712398712, 0.1182371298371298],
];
/* eslint-enable no-loss-of-precision */

/** Where p is relative to the body; says which test decided. */
export function pointInBody(body: Body, p: ArrayLike<number>): InsideResult {
  const x = p[0],
    y = p[1],
    z = p[2];
  const extent = Math.max(body.size[0], body.size[1], body.size[2]) || 1;
  const tol = 1e-9 * extent;
  const pl = body.planes;
  if (body.convex) {
    // formulas (4.12), (4.13), with VR_i divided by |n_i| so the tolerance is a distance
    let worst = -Infinity;
    for (let f = 0; f < body.faceCount; f++) {
      const A = pl[f * 4],
        B = pl[f * 4 + 1],
        C = pl[f * 4 + 2],
        D = pl[f * 4 + 3];
      const len = Math.hypot(A, B, C);
      if (len === 0) continue;
      const d = (A * x + B * y + C * z + D) / len;
      if (d > worst) worst = d;
      if (worst > tol) break;
    }
    return { verdict: worst > tol ? 'outside' : worst < -tol ? 'inside' : 'surface', method: 'convex' };
  }
  if (onSurface(body, x, y, z, tol)) return { verdict: 'surface', method: 'ray-casting' };
  const needed = body.closed ? 1 : 3;
  let clean = 0,
    odd = 0;
  for (const d of DIRECTIONS) {
    const n = crossings(body, x, y, z, d[0], d[1], d[2]);
    if (n < 0) continue; // grazing: try another direction
    clean++;
    if (n & 1) odd++;
    if (clean === needed) break;
  }
  if (clean === 0) return { verdict: 'surface', method: 'ray-casting' }; // every ray grazed: V is on an edge
  return { verdict: odd * 2 > clean ? 'inside' : 'outside', method: 'ray-casting' };
}

/** V within tol of some face (on its plane and within the triangle). */
function onSurface(body: Body, x: number, y: number, z: number, tol: number): boolean {
  const v = body.vertices,
    F = body.faces,
    pl = body.planes;
  for (let f = 0; f < body.faceCount; f++) {
    const A = pl[f * 4],
      B = pl[f * 4 + 1],
      C = pl[f * 4 + 2],
      D = pl[f * 4 + 3];
    const len2 = A * A + B * B + C * C;
    if (len2 === 0) continue;
    const s = A * x + B * y + C * z + D;
    if (s * s > tol * tol * len2) continue;
    const k = s / len2; // foot of the perpendicular
    const px = x - k * A,
      py = y - k * B,
      pz = z - k * C;
    const a = F[f * 3] * 3,
      b = F[f * 3 + 1] * 3,
      c = F[f * 3 + 2] * 3;
    // p is in the triangle when it is on the inner side of all three edges (normal n = A B C)
    const m = -tol * Math.sqrt(len2);
    if (side(v, a, b, px, py, pz, A, B, C) >= m && side(v, b, c, px, py, pz, A, B, C) >= m && side(v, c, a, px, py, pz, A, B, C) >= m)
      return true;
  }
  return false;
}

/** ((b − a) × (p − a)) · n / |b − a| = |n| × the distance of p from the edge line, ≥ 0 on the inner side. */
function side(v: Float64Array, a: number, b: number, px: number, py: number, pz: number, nx: number, ny: number, nz: number): number {
  const ex = v[b] - v[a],
    ey = v[b + 1] - v[a + 1],
    ez = v[b + 2] - v[a + 2];
  const qx = px - v[a],
    qy = py - v[a + 1],
    qz = pz - v[a + 2];
  const cx = ey * qz - ez * qy,
    cy = ez * qx - ex * qz,
    cz = ex * qy - ey * qx;
  const el = Math.hypot(ex, ey, ez) || 1;
  return (cx * nx + cy * ny + cz * nz) / el;
}

const GRAZE = 1e-9;

/** Clean crossings of the ray p + t d (t > 0) with the faces, or −1 if it grazes an edge, a vertex or a face's plane. */
function crossings(body: Body, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number, hits?: RayCrossing[]): number {
  const v = body.vertices,
    F = body.faces;
  let n = 0;
  for (let f = 0; f < body.faceCount; f++) {
    const a = F[f * 3] * 3,
      b = F[f * 3 + 1] * 3,
      c = F[f * 3 + 2] * 3;
    // Möller–Trumbore
    const e1x = v[b] - v[a],
      e1y = v[b + 1] - v[a + 1],
      e1z = v[b + 2] - v[a + 2];
    const e2x = v[c] - v[a],
      e2y = v[c + 1] - v[a + 1],
      e2z = v[c + 2] - v[a + 2];
    const px = dy * e2z - dz * e2y,
      py = dz * e2x - dx * e2z,
      pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    const scale = Math.hypot(e1x, e1y, e1z) * Math.hypot(e2x, e2y, e2z);
    if (scale === 0) continue; // degenerate face
    const tx = ox - v[a],
      ty = oy - v[a + 1],
      tz = oz - v[a + 2];
    const qx = ty * e1z - tz * e1y,
      qy = tz * e1x - tx * e1z,
      qz = tx * e1y - ty * e1x;
    if (Math.abs(det) <= GRAZE * scale) {
      // ray parallel to the face's plane: harmless unless it runs inside that plane
      const dist = tx * (e1y * e2z - e1z * e2y) + ty * (e1z * e2x - e1x * e2z) + tz * (e1x * e2y - e1y * e2x);
      if (Math.abs(dist) <= GRAZE * scale * Math.max(1, Math.hypot(tx, ty, tz))) return -1;
      continue;
    }
    const inv = 1 / det;
    const u = (tx * px + ty * py + tz * pz) * inv;
    const w = (dx * qx + dy * qy + dz * qz) * inv;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (t <= 0) continue;
    if (u < -GRAZE || w < -GRAZE || u + w > 1 + GRAZE) continue; // clearly misses
    if (u < GRAZE || w < GRAZE || u + w > 1 - GRAZE) return -1; // through an edge or a vertex
    n++;
    hits?.push({ face: f, t, point: [ox + t * dx, oy + t * dy, oz + t * dz] });
  }
  return n;
}

/** One clean crossing of the parity ray: the face (from 0), the ray's parameter t (> 0) and the point V + t d. */
export interface RayCrossing {
  face: number;
  t: number;
  point: [number, number, number];
}

/** The parity test as pointInBody does it, for showing: the first clean ray and its crossings along it. */
export interface ParityRay {
  /** The ray's direction (one of the fixed directions, near unit length), null when V is on the surface or every ray grazed. */
  direction: readonly [number, number, number] | null;
  /** Directions thrown away before it because they grazed an edge, a vertex or a face's plane. */
  grazed: number;
  /** The clean crossings, nearest first. */
  crossings: RayCrossing[];
  /** pointInBody's verdict (for a body that is not closed, the majority of three rays). */
  verdict: Verdict;
}

/** The ray of the parity test from p (section 4.8) and its crossings in order along it. */
export function parityRay(body: Body, p: ArrayLike<number>): ParityRay {
  const x = p[0],
    y = p[1],
    z = p[2];
  const verdict = pointInBody(body, p).verdict;
  const extent = Math.max(body.size[0], body.size[1], body.size[2]) || 1;
  if (onSurface(body, x, y, z, 1e-9 * extent)) return { direction: null, grazed: 0, crossings: [], verdict };
  let grazed = 0;
  for (const d of DIRECTIONS) {
    const hits: RayCrossing[] = [];
    if (crossings(body, x, y, z, d[0], d[1], d[2], hits) < 0) {
      grazed++;
      continue;
    }
    hits.sort((a, b) => a.t - b.t);
    return { direction: d, grazed, crossings: hits, verdict };
  }
  return { direction: null, grazed, crossings: [], verdict };
}

/**
 * VR_i = A x + B y + C z + D of face f's plane at p (4.12) and its sign: −1 below the plane, +1
 * above, 0 in it within the tolerance pointInBody uses, so that the signs of every face give
 * pointInBody's verdict for a convex body (the step-through's planes and the planes table).
 */
export function planeSide(body: Body, f: number, p: ArrayLike<number>): { vr: number; sign: -1 | 0 | 1 } {
  const [A, B, C, D] = body.planes.subarray(f * 4, f * 4 + 4);
  const vr = A * p[0] + B * p[1] + C * p[2] + D;
  const len = Math.hypot(A, B, C);
  if (len === 0) return { vr, sign: -1 }; // a degenerate face has no plane and decides nothing, as in pointInBody
  const tol = 1e-9 * (Math.max(body.size[0], body.size[1], body.size[2]) || 1); // pointInBody's, a distance
  const d = vr / len;
  return { vr, sign: d > tol ? 1 : d < -tol ? -1 : 0 };
}
