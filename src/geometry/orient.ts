// Orienting a body's faces consistently, as mesh tools do. Section 4.6 asks that every face be
// counter-clockwise seen from outside; many files (the course's temple, bull, porsche, dragon)
// break that on some faces, which back-face removal (7.1) then throws away. The faces are walked
// breadth-first across shared edges: two faces agree when their common edge runs in opposite
// directions, so a neighbour whose side runs the same way as ours is reversed. Each connected
// piece is then turned outward by the sign of its signed volume when it is closed; an open piece
// keeps the winding most of its faces had in the file. An edge of more than two faces
// (non-manifold) is not crossed; a piece that cannot be wound consistently (a Möbius strip) is
// reported. O(faces) with typed arrays; nothing here touches the DOM.
import { createBody, tripleProductAbout, type Body } from './body.ts';

export interface Orientation {
  /** The faces, three vertex indices each, some reversed (v0 v1 v2 → v0 v2 v1). A new array. */
  faces: Uint32Array;
  /** How many faces were reversed compared to the input. */
  flipped: number;
  /** Pieces connected across edges of exactly two faces. */
  components: number;
  /** Pieces that are closed and were turned outward by the sign of their volume. */
  closedComponents: number;
  /** Pieces where some shared edge still runs the same way in both faces: they cannot be oriented (Möbius). */
  nonOrientable: number;
  /** Edges of more than two faces: not crossed while orienting. */
  nonManifoldEdges: number;
  /** Afterwards every edge belongs to at most two faces, in opposite directions (Body's `consistent`). */
  consistent: boolean;
}

const NONE = 0xffffffff;
const next = (h: number) => h - (h % 3) + (((h % 3) + 1) % 3);

/** Orients the faces of a mesh consistently (see the file's comment); the inputs are not changed. */
export function orientFaces(vertices: ArrayLike<number>, faces: ArrayLike<number>): Orientation {
  const sides = faces.length - (faces.length % 3),
    m = sides / 3;
  let vertexCount = 0;
  for (let h = 0; h < sides; h++) if (faces[h] + 1 > vertexCount) vertexCount = faces[h] + 1;
  const edges = edgeTable(faces, sides, vertexCount);
  const pieces = walkPieces(faces, m, edges);
  const open = openPieces(edges, pieces);
  const { turn, closedComponents, nonOrientable } = outwardTurns(vertices, faces, pieces, open, boxCentre(vertices, vertexCount));
  const { flip, comp } = pieces;
  const out = new Uint32Array(sides);
  let flipped = 0;
  for (let f = 0; f < m; f++) {
    const r = flip[f] ^ turn[comp[f]];
    flip[f] = r;
    flipped += r;
    out[3 * f] = faces[3 * f];
    out[3 * f + 1] = faces[3 * f + (r ? 2 : 1)];
    out[3 * f + 2] = faces[3 * f + (r ? 1 : 2)];
  }
  const { nonManifoldEdges } = edges;
  const consistent = nonManifoldEdges === 0 && isConsistent(faces, edges, flip);
  return { faces: out, flipped, components: pieces.components, closedComponents, nonOrientable, nonManifoldEdges, consistent };
}

/** The mesh's edges: each side's edge (NONE for a side a → a), and each edge's sides in CSR form. */
interface Edges {
  sideEdge: Uint32Array;
  eStart: Uint32Array;
  eSide: Uint32Array;
  edgeCount: number;
  nonManifoldEdges: number;
}

/** The edges: every side (a, b), a ≠ b, bucketed under min(a, b), grouped by the other end. */
function edgeTable(faces: ArrayLike<number>, sides: number, vertexCount: number): Edges {
  const start = new Uint32Array(vertexCount + 1);
  for (let h = 0; h < sides; h++) {
    const a = faces[h],
      b = faces[next(h)];
    if (a !== b) start[Math.min(a, b) + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) start[v + 1] += start[v];
  const fill = start.slice(0, vertexCount);
  const bucket = new Uint32Array(start[vertexCount]);
  for (let h = 0; h < sides; h++) {
    const a = faces[h],
      b = faces[next(h)];
    if (a !== b) bucket[fill[Math.min(a, b)]++] = h;
  }
  const sideEdge = new Uint32Array(sides).fill(NONE);
  const hiOf = new Uint32Array(bucket.length);
  const edgeSides = new Uint32Array(bucket.length + 1); // counts first, then CSR starts
  let edgeCount = 0;
  for (let v = 0; v < vertexCount; v++) {
    const first = edgeCount;
    for (let j = start[v]; j < start[v + 1]; j++) {
      const h = bucket[j],
        a = faces[h],
        b = faces[next(h)];
      const hi = a === v ? b : a;
      let e = first;
      while (e < edgeCount && hiOf[e] !== hi) e++;
      if (e === edgeCount) hiOf[edgeCount++] = hi;
      sideEdge[h] = e;
      edgeSides[e + 1]++;
    }
  }
  const eStart = edgeSides.subarray(0, edgeCount + 1);
  for (let e = 0; e < edgeCount; e++) eStart[e + 1] += eStart[e];
  const eFill = eStart.slice(0, edgeCount);
  const eSide = new Uint32Array(eStart[edgeCount]);
  for (let h = 0; h < sides; h++) if (sideEdge[h] !== NONE) eSide[eFill[sideEdge[h]]++] = h;
  let nonManifoldEdges = 0;
  for (let e = 0; e < edgeCount; e++) if (eStart[e + 1] - eStart[e] > 2) nonManifoldEdges++;
  return { sideEdge, eStart, eSide, edgeCount, nonManifoldEdges };
}

/** The connected pieces with each face's flip relative to its piece's first face, and the pieces that cannot be wound. */
interface Pieces {
  flip: Int8Array;
  comp: Uint32Array;
  conflict: boolean[];
  components: number;
}

/** Breadth-first across edges of exactly two faces: flip[g] = flip[f] xor (same direction). */
function walkPieces(faces: ArrayLike<number>, m: number, edges: Edges): Pieces {
  const { sideEdge, eStart, eSide } = edges;
  const forward = (h: number) => faces[h] < faces[next(h)]; // the side's direction in the file
  const flip = new Int8Array(m).fill(-1); // -1 not reached yet, 0 kept, 1 reversed
  const comp = new Uint32Array(m);
  const queue = new Uint32Array(m);
  const conflict: boolean[] = [];
  let components = 0;
  for (let s = 0; s < m; s++) {
    if (flip[s] >= 0) continue;
    const c = components++;
    conflict.push(false);
    flip[s] = 0;
    comp[s] = c;
    let head = 0,
      tail = 0;
    queue[tail++] = s;
    while (head < tail) {
      const f = queue[head++];
      for (let h = 3 * f; h < 3 * f + 3; h++) {
        const e = sideEdge[h];
        if (e === NONE || eStart[e + 1] - eStart[e] !== 2) continue; // a hole's edge, or non-manifold
        const h2 = eSide[eStart[e]] === h ? eSide[eStart[e] + 1] : eSide[eStart[e]];
        const g = (h2 / 3) | 0;
        if (g === f) continue;
        const want = flip[f] ^ (forward(h) === forward(h2) ? 1 : 0);
        if (flip[g] < 0) {
          flip[g] = want;
          comp[g] = c;
          queue[tail++] = g;
        } else if (flip[g] !== want) conflict[c] = true; // a Möbius-like twist: no winding fits
      }
    }
  }
  return { flip, comp, conflict, components };
}

/** The open pieces (1): a closed piece's every edge holds an even number (≥ 2) of the piece's sides. */
function openPieces(edges: Edges, pieces: Pieces): Uint8Array {
  const { eStart, eSide, edgeCount } = edges;
  const { comp } = pieces;
  const open = new Uint8Array(pieces.components);
  for (let e = 0; e < edgeCount; e++) {
    const a = eStart[e],
      b = eStart[e + 1];
    if (b - a === 2 && comp[(eSide[a] / 3) | 0] === comp[(eSide[a + 1] / 3) | 0]) continue;
    for (let j = a; j < b; j++) {
      const c = comp[(eSide[j] / 3) | 0];
      let n = 0;
      for (let k = a; k < b; k++) if (comp[(eSide[k] / 3) | 0] === c) n++;
      if (n % 2 === 1) open[c] = 1;
    }
  }
  return open;
}

/** The centre of the vertices' bounding box (the volumes are summed about it, for precision). */
function boxCentre(vertices: ArrayLike<number>, vertexCount: number): number[] {
  const ref = [0, 0, 0];
  if (vertexCount === 0) return ref;
  for (let k = 0; k < 3; k++) {
    let lo = Infinity,
      hi = -Infinity;
    for (let i = k; i < 3 * vertexCount; i += 3) {
      const x = vertices[i];
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
    ref[k] = (lo + hi) / 2;
  }
  return ref;
}

/**
 * Outward: the signed volume (sum of v0 · (v1 × v2) / 6 about the box centre) of each closed piece
 * must be positive; an open piece keeps the file's majority winding. turn[c] = 1 reverses piece c.
 */
function outwardTurns(vertices: ArrayLike<number>, faces: ArrayLike<number>, pieces: Pieces, open: Uint8Array, ref: number[]) {
  const { flip, comp, conflict, components } = pieces;
  const volume = new Float64Array(components),
    reversed = new Uint32Array(components),
    size = new Uint32Array(components);
  for (let f = 0; f < flip.length; f++) {
    const c = comp[f];
    size[c]++;
    reversed[c] += flip[f];
    const b = faces[3 * f + (flip[f] ? 2 : 1)] * 3,
      d = faces[3 * f + (flip[f] ? 1 : 2)] * 3;
    volume[c] += tripleProductAbout(vertices, faces[3 * f] * 3, b, d, ref);
  }
  const turn = new Uint8Array(components);
  let closedComponents = 0,
    nonOrientable = 0;
  for (let c = 0; c < components; c++) {
    if (conflict[c]) nonOrientable++;
    if (!open[c] && !conflict[c] && volume[c] !== 0) {
      closedComponents++;
      turn[c] = volume[c] < 0 ? 1 : 0;
    } else turn[c] = 2 * reversed[c] > size[c] ? 1 : 0; // fewer faces changed
  }
  return { turn, closedComponents, nonOrientable };
}

/** The result, checked as Body checks it: each edge of two sides runs in opposite directions once the flips are applied. */
function isConsistent(faces: ArrayLike<number>, edges: Edges, flip: Int8Array): boolean {
  const { eStart, eSide, edgeCount } = edges;
  const forward = (h: number) => faces[h] < faces[next(h)];
  for (let e = 0; e < edgeCount; e++) {
    if (eStart[e + 1] - eStart[e] !== 2) continue;
    // the file's side h runs the other way once its face is reversed
    const h = eSide[eStart[e]],
      h2 = eSide[eStart[e] + 1];
    if ((forward(h) !== (flip[(h / 3) | 0] === 1)) === (forward(h2) !== (flip[(h2 / 3) | 0] === 1))) return false;
  }
  return true;
}

/** A new body whose faces are oriented consistently (see orientFaces); the input body is unchanged. */
export function orientBody(body: Body): { body: Body; orientation: Orientation } {
  const orientation = orientFaces(body.vertices, body.faces);
  return { body: createBody({ vertices: body.vertices, faces: orientation.faces }, body.name), orientation };
}
