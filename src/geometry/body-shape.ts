// The shape of a body's surface (src/geometry/body.ts builds a body with these): its unique edges
// and the faces beside each, whether the winding is consistent and the surface closed, and whether
// the body is convex (exactly for small bodies, by the local edge test for large closed ones).

/** A face side with no neighbouring face (the surface has a hole there). */
export const NO_EDGE = 0xffffffff;

/**
 * Unique edges by bucketing every side (a, b) under its smaller vertex: O(faces), typed arrays
 * only. A side used twice in the same direction, or an edge of more than two faces, makes the
 * winding inconsistent; an edge of one face is a hole.
 */
export function buildEdges(faces: Uint32Array, vertexCount: number) {
  const sides = faces.length;
  const start = new Uint32Array(vertexCount + 1);
  for (let h = 0; h < sides; h++) {
    const a = faces[h],
      b = faces[h - (h % 3) + (((h % 3) + 1) % 3)];
    if (a !== b) start[Math.min(a, b) + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) start[v + 1] += start[v];
  const fill = start.slice(0, vertexCount);
  const bucket = new Uint32Array(start[vertexCount]);
  const faceEdges = new Uint32Array(sides).fill(NO_EDGE);
  for (let h = 0; h < sides; h++) {
    const a = faces[h],
      b = faces[h - (h % 3) + (((h % 3) + 1) % 3)];
    if (a !== b) bucket[fill[Math.min(a, b)]++] = h;
  }
  const hiOf = new Uint32Array(bucket.length),
    fwd = new Uint8Array(bucket.length),
    back = new Uint8Array(bucket.length);
  let edgeCount = 0,
    consistent = true,
    closed = true;
  for (let v = 0; v < vertexCount; v++) {
    const first = edgeCount;
    for (let j = start[v]; j < start[v + 1]; j++) {
      const h = bucket[j];
      const a = faces[h],
        b = faces[h - (h % 3) + (((h % 3) + 1) % 3)];
      const hi = a === v ? b : a;
      let e = first;
      while (e < edgeCount && hiOf[e] !== hi) e++;
      if (e === edgeCount) {
        hiOf[e] = hi;
        edgeCount++;
      }
      if (a < b) fwd[e]++;
      else back[e]++;
      faceEdges[h] = e;
    }
    for (let e = first; e < edgeCount; e++) {
      if (fwd[e] > 1 || back[e] > 1) consistent = false;
      if (fwd[e] + back[e] !== 2) closed = false;
    }
  }
  // lo of each edge: edges were created in order of their smaller vertex
  const edges = new Uint32Array(edgeCount * 2);
  for (let v = 0, e = 0; v < vertexCount; v++)
    for (let j = start[v]; j < start[v + 1]; j++) {
      const h = bucket[j];
      const id = faceEdges[h];
      if (id === e) {
        edges[2 * e] = v;
        edges[2 * e + 1] = hiOf[e];
        e++;
      }
    }
  return { edges, faceEdges, consistent, closed };
}

/** Faces × vertices up to which convexity is checked exactly (every vertex against every plane). */
export const EXACT_CONVEXITY_BUDGET = 3e7;

/**
 * For large closed bodies: every edge is convex (the far vertex of each neighbouring face is on or
 * below the face's plane) and the surface is one connected piece. A closed, connected, locally
 * convex surface bounds a convex body (Hadamard), so this is O(faces) instead of O(faces × vertices).
 */
export function isLocallyConvex(
  v: Float64Array,
  faces: Uint32Array,
  planes: Float64Array,
  faceEdges: Uint32Array,
  edgeCount: number,
  size: readonly number[],
): boolean {
  const extent = Math.max(size[0], size[1], size[2]) || 1;
  const other = new Int32Array(edgeCount).fill(-1); // the first face seen on each edge
  const parent = new Int32Array(faces.length / 3);
  for (let f = 0; f < parent.length; f++) parent[f] = f;
  const find = (x: number) => {
    while (parent[x] !== x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  const below = (f: number, vi: number) => {
    const A = planes[f * 4],
      B = planes[f * 4 + 1],
      C = planes[f * 4 + 2],
      D = planes[f * 4 + 3];
    return A * v[vi * 3] + B * v[vi * 3 + 1] + C * v[vi * 3 + 2] + D <= 1e-9 * extent * Math.hypot(A, B, C);
  };
  const far = (face: number, a: number, b: number) => {
    for (let k = 0; k < 3; k++) {
      const x = faces[face * 3 + k];
      if (x !== a && x !== b) return x;
    }
    return faces[face * 3];
  };
  for (let h = 0; h < faceEdges.length; h++) {
    const e = faceEdges[h];
    if (e === NO_EDGE) continue;
    const f = (h / 3) | 0;
    const g = other[e];
    if (g < 0) {
      other[e] = f;
      continue;
    }
    // the vertex of each face that is not on the shared edge must be below the other face's plane
    const a = faces[h],
      b = faces[h - (h % 3) + (((h % 3) + 1) % 3)];
    if (!below(f, far(g, a, b)) || !below(g, far(f, a, b))) return false;
    parent[find(f)] = find(g);
  }
  const root = find(0);
  for (let f = 1; f < parent.length; f++) if (find(f) !== root) return false;
  return true;
}

/** Every vertex on or below every (non-degenerate) face plane, with a tolerance relative to the body's size. */
export function isConvex(v: Float64Array, planes: Float64Array, faceCount: number, size: readonly number[]): boolean {
  const extent = Math.max(size[0], size[1], size[2]) || 1;
  for (let f = 0; f < faceCount; f++) {
    const A = planes[f * 4],
      B = planes[f * 4 + 1],
      C = planes[f * 4 + 2],
      D = planes[f * 4 + 3];
    const len = Math.hypot(A, B, C);
    if (len === 0) continue;
    const tol = 1e-9 * extent * len;
    for (let i = 0; i < v.length; i += 3) if (A * v[i] + B * v[i + 1] + C * v[i + 2] + D > tol) return false;
  }
  return true;
}
