// Unit face normals, face centres and the vertex normals of section 7.3 on plain arrays
// (x y z per vertex, three indices per triangle, A B C D per face).

/** Unit normals (A B C)/|(A B C)| of the faces; a degenerate face gets (0 0 0). */
export function faceNormals(planes: ArrayLike<number>, out = new Float64Array((planes.length / 4) * 3)): Float64Array {
  for (let f = 0, m = planes.length / 4; f < m; f++) {
    const a = planes[4 * f],
      b = planes[4 * f + 1],
      c = planes[4 * f + 2];
    const l = Math.sqrt(a * a + b * b + c * c);
    const s = l > 0 ? 1 / l : 0;
    out[3 * f] = a * s;
    out[3 * f + 1] = b * s;
    out[3 * f + 2] = c * s;
  }
  return out;
}

/** The centre (mean of the three vertices) of every face: where L of step 5 starts. */
export function faceCentres(vertices: ArrayLike<number>, faces: ArrayLike<number>, out = new Float64Array(faces.length)): Float64Array {
  for (let f = 0, m = faces.length / 3; f < m; f++) {
    const a = faces[3 * f] * 3,
      b = faces[3 * f + 1] * 3,
      c = faces[3 * f + 2] * 3;
    for (let k = 0; k < 3; k++) out[3 * f + k] = (vertices[a + k] + vertices[b + k] + vertices[c + k]) / 3;
  }
  return out;
}

/**
 * formula (7.4): the normal of a vertex is the sum of the unit normals of the faces that contain
 * it, divided by their number; then normalised (step 7 of 7.6). A vertex in no face, or whose
 * face normals cancel, gets (0 0 0).
 */
export function vertexNormals(
  vertexCount: number,
  faces: ArrayLike<number>,
  unitFaceNormals: ArrayLike<number>,
  out = new Float64Array(vertexCount * 3),
): Float64Array {
  out.fill(0);
  const count = new Uint32Array(vertexCount);
  for (let f = 0, m = faces.length / 3; f < m; f++)
    for (let k = 0; k < 3; k++) {
      const v = faces[3 * f + k];
      out[3 * v] += unitFaceNormals[3 * f];
      out[3 * v + 1] += unitFaceNormals[3 * f + 1];
      out[3 * v + 2] += unitFaceNormals[3 * f + 2];
      count[v]++;
    }
  for (let v = 0; v < vertexCount; v++) {
    if (count[v] === 0) continue;
    const x = out[3 * v] / count[v],
      y = out[3 * v + 1] / count[v],
      z = out[3 * v + 2] / count[v]; // (7.4)
    const l = Math.sqrt(x * x + y * y + z * z);
    const s = l > 1e-12 ? 1 / l : 0;
    out[3 * v] = x * s;
    out[3 * v + 1] = y * s;
    out[3 * v + 2] = z * s;
  }
  return out;
}
