// A body of assignment 4: triangles over shared vertices, with the plane of every face (step 2 of
// 4.10), the bounding box, centre and size of section 7.2, the unique edges, and whether the
// faces are consistently wound, point outward, close the surface and bound a convex body.
import { buildEdges, isConvex, isLocallyConvex, EXACT_CONVEXITY_BUDGET } from './body-shape.ts';

/** Triangles over shared vertices, as the OBJ reader gives them (formats/obj.ts) and a Body is built from. */
export interface Mesh {
  /** x, y, z per vertex. */
  vertices: Float64Array;
  /** Three zero-based vertex indices per triangle. */
  faces: Uint32Array;
}

export interface Body {
  name: string;
  /** x, y, z per vertex. */
  vertices: Float64Array;
  /** Three zero-based vertex indices per triangle, wound counter-clockwise seen from outside when `consistent`. */
  faces: Uint32Array;
  vertexCount: number;
  faceCount: number;
  /** A, B, C, D per face (step 2 of 4.10); (A B C) points outward when `consistent` and `closed`. */
  planes: Float64Array;
  min: [number, number, number];
  max: [number, number, number];
  centre: [number, number, number];
  size: [number, number, number];
  /** Every edge is used by at most two faces, and in opposite directions by the two. */
  consistent: boolean;
  /** Every edge is used by exactly two faces: the surface has no holes. */
  closed: boolean;
  /** The faces were wound inward (negative signed volume) and have been reversed. */
  flipped: boolean;
  /** Closed, consistent and every vertex on or below every face plane (4.12 then applies). */
  convex: boolean;
  /** Signed volume after orientation (positive = outward normals); meaningful for closed bodies. */
  volume: number;
  /** Unique edges as vertex index pairs (lo, hi), each edge once. */
  edges: Uint32Array;
  /** For face f, edge indices faceEdges[3f + k] of its sides (v_k, v_{k+1}); 0xffffffff for a side from a vertex to itself. */
  faceEdges: Uint32Array;
  /** Triangles that repeat a vertex or have three collinear vertices (zero normal). */
  degenerateFaces: number;
}

/** Builds a body from a mesh (the mesh's arrays are copied; faces may be reversed to point outward). */
export function createBody(mesh: Mesh, name = 'body'): Body {
  const vertices = Float64Array.from(mesh.vertices);
  const faces = Uint32Array.from(mesh.faces);
  return build(name, vertices, faces);
}

type Box = Pick<Body, 'min' | 'max' | 'centre' | 'size'>;

/** The bounding box, centre and size of section 7.2 from the minimax coordinates. */
function boxOf(vertices: Float64Array): Box {
  const vertexCount = vertices.length / 3;
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertexCount; i++)
    for (let k = 0; k < 3; k++) {
      const c = vertices[i * 3 + k];
      if (c < min[k]) min[k] = c;
      if (c > max[k]) max[k] = c;
    }
  if (vertexCount === 0) {
    min.fill(0);
    max.fill(0);
  }
  // section 7.2: size and centre from the minimax coordinates
  const size: [number, number, number] = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
  const centre: [number, number, number] = [mid(min[0], max[0]), mid(min[1], max[1]), mid(min[2], max[2])];
  return { min, max, centre, size };
}

/** A, B, C, D of every face (step 2 of 4.10) and how many faces are degenerate. */
function planesOf(vertices: Float64Array, faces: Uint32Array): { planes: Float64Array; degenerateFaces: number } {
  const faceCount = faces.length / 3;
  const planes = new Float64Array(faceCount * 4);
  let degenerateFaces = 0;
  for (let f = 0; f < faceCount; f++) if (!facePlane(vertices, faces, f, planes, f * 4)) degenerateFaces++;
  return { planes, degenerateFaces };
}

function build(name: string, vertices: Float64Array, faces: Uint32Array): Body {
  const vertexCount = vertices.length / 3,
    faceCount = faces.length / 3;
  const { min, max, centre, size } = boxOf(vertices);
  const { edges, faceEdges, consistent, closed } = buildEdges(faces, vertexCount);

  // Orientation: the signed volume (sum of v0 · (v1 × v2) / 6, about the centre) is positive when
  // the faces are counter-clockwise seen from outside, as 4.6 specifies.
  let volume = signedVolume(vertices, faces, centre);
  let flipped = false;
  if (consistent && volume < 0) {
    for (let f = 0; f < faceCount; f++) {
      const t = faces[f * 3 + 1];
      faces[f * 3 + 1] = faces[f * 3 + 2];
      faces[f * 3 + 2] = t;
      // sides (v0 v1) (v1 v2) (v2 v0) become (v0 v2) (v2 v1) (v1 v0): sides 0 and 2 swap
      const e = faceEdges[f * 3];
      faceEdges[f * 3] = faceEdges[f * 3 + 2];
      faceEdges[f * 3 + 2] = e;
    }
    volume = -volume;
    flipped = true;
  }

  const { planes, degenerateFaces } = planesOf(vertices, faces);
  const convex =
    closed &&
    consistent &&
    faceCount >= 4 &&
    (faceCount * vertexCount <= EXACT_CONVEXITY_BUDGET
      ? isConvex(vertices, planes, faceCount, size)
      : isLocallyConvex(vertices, faces, planes, faceEdges, edges.length / 2, size));
  return {
    name,
    vertices,
    faces,
    vertexCount,
    faceCount,
    planes,
    min,
    max,
    centre,
    size,
    consistent,
    closed,
    flipped,
    convex,
    volume,
    edges,
    faceEdges,
    degenerateFaces,
  };
}

/** (a + b) / 2, also where a + b overflows (coordinates near ±1.8e308). */
function mid(a: number, b: number): number {
  const m = (a + b) / 2;
  return Number.isFinite(m) || !Number.isFinite(a) || !Number.isFinite(b) ? m : a / 2 + b / 2;
}

/** Below this size (the largest side of the bounding box) the products of formula 4.1 underflow. */
const MIN_PLANE_EXTENT = 1e-150;

/**
 * What keeps the body's numbers from being computed in float64, in words, or null: a size or a
 * face plane that overflows (coordinates too large), or a body so small that the plane
 * coefficients (products of two coordinate differences, formula 4.1) underflow and faces would
 * come out as 0 0 0 0. Judged from the body's own size, not from absolute coordinates.
 */
export function bodyProblem(b: Body): string | null {
  const fmt = (x: number) => (Number.isFinite(x) ? x.toPrecision(3).replace(/\.?0+e/, 'e') : 'beyond the largest double (~1.8e308)');
  const extent = Math.max(b.size[0], b.size[1], b.size[2]);
  if (!b.size.every(Number.isFinite) || !b.centre.every(Number.isFinite))
    return `the coordinates are too large: the body's size is ${fmt(extent)}, which overflows; scale the model down`;
  for (let i = 0; i < b.planes.length; i++)
    if (!Number.isFinite(b.planes[i]))
      return `the coordinates are too large to compute the face planes (A B C D of formula 4.1 overflow for face ${(i >> 2) + 1}; the body is ${fmt(extent)} across); scale the model down`;
  if (b.faceCount > 0 && extent > 0 && extent < MIN_PLANE_EXTENT)
    return `the coordinates are too small to compute the face planes: the body is ${fmt(extent)} across, and below ${MIN_PLANE_EXTENT} A B C of formula 4.1 underflow to 0; scale the model up`;
  return null;
}

/**
 * Plane A B C D of face f by step 2 of 4.10 (formula 4.1 expanded); writes it at out[o..o+3].
 * Returns false for a degenerate face (A = B = C = 0).
 */
export function facePlane(vertices: ArrayLike<number>, faces: ArrayLike<number>, f: number, out: Float64Array, o: number): boolean {
  const i1 = faces[f * 3] * 3,
    i2 = faces[f * 3 + 1] * 3,
    i3 = faces[f * 3 + 2] * 3;
  const x1 = vertices[i1],
    y1 = vertices[i1 + 1],
    z1 = vertices[i1 + 2];
  const x2 = vertices[i2],
    y2 = vertices[i2 + 1],
    z2 = vertices[i2 + 2];
  const x3 = vertices[i3],
    y3 = vertices[i3 + 1],
    z3 = vertices[i3 + 2];
  const A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1);
  const B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1);
  const C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
  const D = -x1 * A - y1 * B - z1 * C;
  out[o] = A + 0;
  out[o + 1] = B + 0;
  out[o + 2] = C + 0;
  out[o + 3] = D + 0; // + 0 turns -0 into 0
  return A !== 0 || B !== 0 || C !== 0;
}

function signedVolume(v: Float64Array, faces: Uint32Array, c: readonly number[]): number {
  let s = 0;
  for (let f = 0; f < faces.length; f += 3) s += tripleProductAbout(v, faces[f] * 3, faces[f + 1] * 3, faces[f + 2] * 3, c);
  return s / 6;
}

/**
 * (a − c) · ((b − c) × (d − c)) for the vertices at offsets a, b, d of v (x y z triples): six
 * times the signed volume of the tetrahedron c a b d, one face's term of a body's signed volume.
 */
export function tripleProductAbout(v: ArrayLike<number>, a: number, b: number, d: number, c: ArrayLike<number>): number {
  const ax = v[a] - c[0],
    ay = v[a + 1] - c[1],
    az = v[a + 2] - c[2];
  const bx = v[b] - c[0],
    by = v[b + 1] - c[1],
    bz = v[b + 2] - c[2];
  const dx = v[d] - c[0],
    dy = v[d + 1] - c[1],
    dz = v[d + 2] - c[2];
  return ax * (by * dz - bz * dy) + ay * (bz * dx - bx * dz) + az * (bx * dy - by * dx);
}

/**
 * Section 7.2: translate by −centre and scale by 2 / max(size), so the body fits [−1, 1]
 * (centred; the largest side spans exactly [−1, 1]). A new body sharing the input's faces and
 * edges (as withUpAxis does); the input is unchanged.
 */
export function normalizeBody(body: Body): Body {
  const s = Math.max(body.size[0], body.size[1], body.size[2]);
  const k = s > 0 ? 2 / s : 1;
  const c = body.centre;
  const v = new Float64Array(body.vertices.length);
  const src = body.vertices;
  if (Number.isFinite(s) && Number.isFinite(k)) {
    for (let i = 0; i < v.length; i += 3) {
      v[i] = (src[i] - c[0]) * k;
      v[i + 1] = (src[i + 1] - c[1]) * k;
      v[i + 2] = (src[i + 2] - c[2]) * k;
    }
  } else if (Number.isFinite(s)) {
    // a tiny (subnormal) size, where 2 / s overflows: divide instead
    for (let i = 0; i < v.length; i++) v[i] = ((src[i] - c[i % 3]) / s) * 2;
  } else {
    // a size beyond the largest double (coordinates near ±1.8e308): work with halves
    const half = Math.max(...[0, 1, 2].map((a) => body.max[a] / 2 - body.min[a] / 2)); // s / 2
    for (let i = 0; i < v.length; i++) v[i] = (src[i] / 2 - c[i % 3] / 2) / (half / 2); // (x − c) · 2 / s
  }
  // a similarity keeps the surface (edges, winding, closedness; convexity, judged relative to the
  // size): only what depends on the coordinates is computed again, no edge is recounted
  const box = boxOf(v);
  return { ...body, vertices: v, ...box, ...planesOf(v, body.faces), volume: signedVolume(v, body.faces, box.centre) };
}
