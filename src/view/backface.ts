// Rear (back) faces found three ways (assignment 7.1), on plain arrays so every page, the CLI and
// the tests share them:
//   1. the angle between the face normal and the vector from the face centre to the eye, (7.1);
//   2. the side of the face's plane on which the eye lies, (4.9);
//   3. the orientation of the projected triangle in the projection plane, (7.2)/(7.3).
//
// Conventions: faces are triangles (3 vertex indices each, counter-clockwise seen from outside, as
// the body files of 4.6 are written), planes are A, B, C, D per face with the normal (A, B, C)
// pointing OUT of the body. Assignment 7.1 speaks of inward normals and of clockwise order seen
// from outside; with the files' counter-clockwise order and outward normals the same tests read:
// a face is visible when the angle is below 90°, when the eye is above the plane (VR > 0), and
// when its projection is counter-clockwise in the y-up projection plane. Zero counts as rear in
// all three (4.9: "negative or zero, the polygon is not visible"), and so is a value within a
// relative 1e-12 of zero (EDGE_ON): a face seen exactly edge-on (the assignment's eye (1, 1, 3)
// lies in two side planes of the normalised cube) is then rear by all three tests alike, instead
// of by whichever way rounding falls in each.
//
// Every function writes 1 (visible) or 0 (rear) per face into `out` and returns it.

/** formula (7.1): cos α = n·(O − c) / (|n| |O − c|) > 0, c the centre of the face. */
export function visibleFacesByAngle(
  vertices: ArrayLike<number>,
  faces: ArrayLike<number>,
  planes: ArrayLike<number>,
  eye: ArrayLike<number>,
  out: Uint8Array = new Uint8Array(faces.length / 3),
): Uint8Array {
  const ox = eye[0],
    oy = eye[1],
    oz = eye[2];
  const m = faces.length / 3;
  for (let f = 0; f < m; f++) {
    const a = faces[3 * f] * 3,
      b = faces[3 * f + 1] * 3,
      c = faces[3 * f + 2] * 3;
    const cx = (vertices[a] + vertices[b] + vertices[c]) / 3;
    const cy = (vertices[a + 1] + vertices[b + 1] + vertices[c + 1]) / 3;
    const cz = (vertices[a + 2] + vertices[b + 2] + vertices[c + 2]) / 3;
    const vx = ox - cx,
      vy = oy - cy,
      vz = oz - cz;
    const nx = planes[4 * f],
      ny = planes[4 * f + 1],
      nz = planes[4 * f + 2];
    const len = Math.sqrt((nx * nx + ny * ny + nz * nz) * (vx * vx + vy * vy + vz * vz)); // (Math.hypot is slow)
    const cos = len > 0 ? (nx * vx + ny * vy + nz * vz) / len : 0;
    out[f] = cos > EDGE_ON ? 1 : 0; // 0°–90°: not a rear face
  }
  return out;
}

/** formula (4.9): the eye O is above the plane, O·R = A·x + B·y + C·z + D > 0. */
export function visibleFacesByPlane(
  planes: ArrayLike<number>,
  eye: ArrayLike<number>,
  out: Uint8Array = new Uint8Array(planes.length / 4),
): Uint8Array {
  const ox = eye[0],
    oy = eye[1],
    oz = eye[2];
  const m = planes.length / 4;
  for (let f = 0; f < m; f++) {
    const A = planes[4 * f],
      B = planes[4 * f + 1],
      C = planes[4 * f + 2],
      D = planes[4 * f + 3];
    const r = A * ox + B * oy + C * oz + D;
    // relative to the sizes of the terms, so that the tolerance is one of rounding
    out[f] = r > EDGE_ON * (Math.abs(A * ox) + Math.abs(B * oy) + Math.abs(C * oz) + Math.abs(D)) ? 1 : 0;
  }
  return out;
}

/**
 * formulas (7.2), (7.3): the projected triangle V1 V2 V3 is a rear face when, for the line
 * B through one edge, every vertex lies on its non-negative side: for a triangle that is
 * "the order is clockwise" in the y-up projection plane (or degenerate).
 *
 * `T` is the view transformation (row-major 4×4, row vectors: [x y z 1] T = eye coordinates) and
 * `H` the distance of the projection plane (5.8), so x_p = x_o H / z_o, y_p = y_o H / z_o (5.9).
 * A vertex at or behind the eye (z_o ≤ 0) has no projection; the orientation is then taken from
 * the homogeneous projected points (x_o, y_o, z_o / H) of (5.10), whose determinant has the sign
 * of the projected orientation whenever the projection exists, and is defined always.
 */
export function visibleFacesByProjection(
  vertices: ArrayLike<number>,
  faces: ArrayLike<number>,
  T: ArrayLike<number>,
  H: number,
  out: Uint8Array = new Uint8Array(faces.length / 3),
): Uint8Array {
  const m = faces.length / 3;
  const p = scratch;
  for (let f = 0; f < m; f++) {
    out[f] = homogeneousCorners(vertices, faces, f, T, H, p) // counter-clockwise in the y-up projection plane: a front face
      ? frontByArea(p[0] / p[2], p[1] / p[2], p[3] / p[5], p[4] / p[5], p[6] / p[8], p[7] / p[8]) // (5.9)
      : frontByDeterminant(p);
  }
  return out;
}

/**
 * The corners of face f as the homogeneous projected points (x_o, y_o, z_o / H) of (5.10) into
 * p[0 … 8], [x_o y_o z_o] = [x y z 1] T (5.1); true when all three are in front of the eye (z_o > 0).
 */
export function homogeneousCorners(
  vertices: ArrayLike<number>,
  faces: ArrayLike<number>,
  f: number,
  T: ArrayLike<number>,
  H: number,
  p: Float64Array,
): boolean {
  let allInFront = true;
  for (let k = 0; k < 3; k++) {
    const i = faces[3 * f + k] * 3;
    const x = vertices[i],
      y = vertices[i + 1],
      z = vertices[i + 2];
    const zo = x * T[2] + y * T[6] + z * T[10] + T[14];
    p[3 * k] = x * T[0] + y * T[4] + z * T[8] + T[12];
    p[3 * k + 1] = x * T[1] + y * T[5] + z * T[9] + T[13];
    p[3 * k + 2] = zo / H;
    if (!(zo > 0)) allInFront = false;
  }
  return allInFront;
}

/**
 * (7.3) with the edge line B through V1 V2 of the projected triangle: B·V3 is twice the signed
 * area; 1 (a front face) when it is above EDGE_ON times the squared size of the projection (an
 * edge seen end-on makes one side tiny, so the sine at a vertex would not do), else 0.
 */
export function frontByArea(x1: number, y1: number, x2: number, y2: number, x3: number, y3: number): number {
  const ax = x2 - x1,
    ay = y2 - y1,
    bx = x3 - x1,
    by = y3 - y1;
  return +(ax * by - ay * bx > EDGE_ON * (ax * ax + ay * ay + bx * bx + by * by));
}

/** The orientation when a corner is at or behind the eye: the sign of det of the homogeneous corners p (5.10), 1 or 0. */
function frontByDeterminant(p: Float64Array): number {
  const s = p[0] * (p[4] * p[8] - p[5] * p[7]) - p[1] * (p[3] * p[8] - p[5] * p[6]) + p[2] * (p[3] * p[7] - p[4] * p[6]);
  const size =
    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) * (p[3] * p[3] + p[4] * p[4] + p[5] * p[5]) * (p[6] * p[6] + p[7] * p[7] + p[8] * p[8]);
  return +(s > EDGE_ON * Math.sqrt(size));
}
const scratch = new Float64Array(9);

/** Relative size below which a test's value counts as zero: the face is seen edge-on. */
export const EDGE_ON = 1e-12;
/** (2·EDGE_ON)²: a squared cosine above it is above EDGE_ON whatever the rounding. */
const SURE_COS2 = 4 * EDGE_ON * EDGE_ON;

export type BackFaceTest = 'angle' | 'plane' | 'projection';

/** How many faces a visibility array marks as rear. */
export function countRear(visible: Uint8Array, count = visible.length): number {
  let n = 0;
  for (let f = 0; f < count; f++) if (!visible[f]) n++;
  return n;
}

export interface BackFaceCounts {
  faces: number;
  /** Rear faces found by each test. */
  angle: number;
  plane: number;
  projection: number;
  /** Faces on which the tests do not all agree (0 unless a face is seen edge-on). */
  disagree: number;
}

/** Runs the three tests and counts what each removes; `out` gets the result of the `use` test. */
export function backFaces(
  vertices: ArrayLike<number>,
  faces: ArrayLike<number>,
  planes: ArrayLike<number>,
  eye: ArrayLike<number>,
  T: ArrayLike<number>,
  H: number,
  use: BackFaceTest,
  out: Uint8Array,
): BackFaceCounts {
  const m = faces.length / 3;
  if (work.length < 3 * m) work = new Uint8Array(3 * m);
  const a = visibleFacesByAngle(vertices, faces, planes, eye, work.subarray(0, m));
  const p = visibleFacesByPlane(planes, eye, work.subarray(m, 2 * m));
  const q = visibleFacesByProjection(vertices, faces, T, H, work.subarray(2 * m, 3 * m));
  let disagree = 0;
  for (let f = 0; f < m; f++) if (a[f] !== p[f] || a[f] !== q[f]) disagree++;
  out.set(use === 'angle' ? a : use === 'plane' ? p : q);
  return { faces: m, angle: countRear(a), plane: countRear(p), projection: countRear(q), disagree };
}
let work = new Uint8Array(0);

/**
 * backFaces from values a frame has already: the face centres (as visibleFacesByAngle computes
 * them) and the vertices in the eye system (`eyeV`, [x y z 1] T per vertex, as
 * visibleFacesByProjection computes them), in one pass over the faces with the projection (5.9)
 * of each vertex done once. The same three tests, number for number: the same results and counts.
 * `proj` is scratch of at least 3 numbers per vertex.
 */
export function backFacesShared(
  faces: ArrayLike<number>,
  planes: ArrayLike<number>,
  centres: ArrayLike<number>,
  eyeV: ArrayLike<number>,
  eye: ArrayLike<number>,
  H: number,
  use: BackFaceTest,
  out: Uint8Array,
  proj: Float64Array,
): BackFaceCounts {
  const n = eyeV.length / 3;
  // per vertex: x_p, y_p of (5.9) computed as visibleFacesByProjection does, and z_o > 0 as 1 / 0
  for (let i = 0; i < n; i++) {
    const zo = eyeV[3 * i + 2];
    const h = zo / H;
    proj[3 * i] = eyeV[3 * i] / h;
    proj[3 * i + 1] = eyeV[3 * i + 1] / h;
    proj[3 * i + 2] = +(zo > 0);
  }
  const ox = eye[0],
    oy = eye[1],
    oz = eye[2];
  const m = faces.length / 3;
  let ra = 0,
    rp = 0,
    rq = 0,
    disagree = 0;
  const p = scratch;
  const sel = use === 'angle' ? 0 : use === 'plane' ? 1 : 2;
  // Each verdict is taken as a number, +(a > b), not by branching on it: which way a face faces
  // changes from face to face on a bumpy body, and a branch there is mispredicted about every
  // other time (that cost about half of this loop).
  for (let f = 0; f < m; f++) {
    // (7.1), as visibleFacesByAngle
    const vx = ox - centres[3 * f],
      vy = oy - centres[3 * f + 1],
      vz = oz - centres[3 * f + 2];
    const A = planes[4 * f],
      B = planes[4 * f + 1],
      C = planes[4 * f + 2],
      D = planes[4 * f + 3];
    // cos α > EDGE_ON decided without the root and the division where the answer is certain:
    // n·v ≤ 0 gives cos ≤ 0 (or 0 for a zero length), and (n·v)² > 4·EDGE_ON²·|n|²|v|², far from
    // rounding and from under- and overflow, gives cos > 2·EDGE_ON; otherwise (rarely) cos as
    // computed there
    const P = (A * A + B * B + C * C) * (vx * vx + vy * vy + vz * vz);
    const dot = A * vx + B * vy + C * vz;
    const pos = +(dot > 0),
      sure = +(P > 1e-300 && P < 1e300 && dot * dot > SURE_COS2 * P);
    let a = pos & sure;
    if (pos > sure) {
      const len = Math.sqrt(P);
      a = +((len > 0 ? dot / len : 0) > EDGE_ON);
    }
    // (4.9), as visibleFacesByPlane
    const r = A * ox + B * oy + C * oz + D;
    const pl = +(r > EDGE_ON * (Math.abs(A * ox) + Math.abs(B * oy) + Math.abs(C * oz) + Math.abs(D)));
    // (7.2)/(7.3), as visibleFacesByProjection
    const i1 = 3 * faces[3 * f],
      i2 = 3 * faces[3 * f + 1],
      i3 = 3 * faces[3 * f + 2];
    let q: number;
    if (proj[i1 + 2] + proj[i2 + 2] + proj[i3 + 2] === 3)
      q = frontByArea(proj[i1], proj[i1 + 1], proj[i2], proj[i2 + 1], proj[i3], proj[i3 + 1]);
    else {
      for (let k = 0; k < 3; k++) {
        const i = 3 * faces[3 * f + k];
        p[3 * k] = eyeV[i];
        p[3 * k + 1] = eyeV[i + 1];
        p[3 * k + 2] = eyeV[i + 2] / H;
      }
      q = frontByDeterminant(p);
    }
    ra += 1 - a;
    rp += 1 - pl;
    rq += 1 - q;
    disagree += (a ^ pl) | (a ^ q);
    out[f] = sel === 0 ? a : sel === 1 ? pl : q;
  }
  return { faces: m, angle: ra, plane: rp, projection: rq, disagree };
}
