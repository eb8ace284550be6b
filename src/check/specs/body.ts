// The checks of lab 4: planes(vertices, faces), A B C D of every face (step 2 of 4.10, formula 4.1),
// and insideBody(vertices, faces, point), the point test of a convex body (4.12, 4.13), against
// src/geometry/body.ts and inside.ts.
//
// Generated bodies: a box (the assignment's cube of Figure 4.1, its vertices and faces in the
// file's order), a tetrahedron and an octahedron, scaled per axis and shifted by integers; faces
// counter-clockwise seen from outside (4.6, 4.7), so every normal points outward.
// A plane is compared up to a common positive factor (4.2's Newell sums give a multiple of 4.1's).
// A point on the surface (no VR_i > 0, some VR_i = 0) is neither 4.12's inside nor 4.13's outside:
// either answer is accepted there, false with a note.
import type { Arbitrary } from 'fast-check';
import type { CheckSpec } from '../types.ts';
import { createBody, facePlane } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { boolean, describe, fail, firstDifference, matrix, pass, valueOf } from '../compare.ts';

type V3 = [number, number, number];
type PlanesCase = [V3[], V3[]];
type InsideCase = [V3[], V3[], V3];

/** The assignment's cube (Figure 4.1), 0-based faces, counter-clockwise seen from outside. */
export const CUBE_VERTICES: V3[] = [
  [0, 0, 0],
  [0, 0, 1],
  [1, 0, 0],
  [1, 0, 1],
  [1, 1, 0],
  [1, 1, 1],
  [0, 1, 0],
  [0, 1, 1],
];
export const CUBE_FACES: V3[] = [
  [0, 2, 1],
  [2, 3, 1],
  [2, 4, 3],
  [4, 5, 3],
  [4, 6, 5],
  [6, 7, 5],
  [6, 0, 7],
  [0, 1, 7],
  [0, 4, 2],
  [0, 6, 4],
  [1, 3, 5],
  [1, 5, 7],
];

/**
 * Templates with integer coordinates, so that t + s·T is an integer body: the tetrahedron and the
 * octahedron have coordinates ±1 (and 0), centred at t; the cube is the assignment's, 0 and 1
 * (its corner at t), so that the assignment's cube is a generated body and shrinks too. Fewest
 * faces first: a failing body shrinks from the cube (12 faces) to the octahedron (8) and the
 * tetrahedron (4) as long as those still fail.
 */
const octaFaces: V3[] = [];
for (const a of [0, 1]) for (const b of [2, 3]) for (const c of [4, 5]) octaFaces.push((a + b + c) % 2 === 0 ? [a, b, c] : [a, c, b]);
const TETRAHEDRON = 0,
  OCTAHEDRON = 1,
  CUBE = 2;
const TEMPLATES: { vertices: V3[]; faces: V3[] }[] = [
  {
    vertices: [
      [-1, -1, -1],
      [1, -1, -1],
      [-1, 1, -1],
      [-1, -1, 1],
    ],
    faces: [
      [0, 2, 1],
      [0, 1, 3],
      [0, 3, 2],
      [1, 2, 3],
    ],
  },
  {
    vertices: [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
    ],
    faces: octaFaces,
  },
  { vertices: CUBE_VERTICES, faces: CUBE_FACES },
];

type Raw = [number, V3, V3];
const place = ([k, s, t]: Raw): [V3[], V3[]] => [
  TEMPLATES[k].vertices.map((v) => v.map((c, a) => t[a] + s[a] * c + 0) as V3),
  TEMPLATES[k].faces.map((f) => [...f] as V3),
];
/** The template, scale and shift of a generated body (throws for any other body). */
function unplace(vertices: V3[], faces: V3[]): Raw {
  const k = TEMPLATES.findIndex((T) => JSON.stringify(T.faces) === JSON.stringify(faces) && T.vertices.length === vertices.length);
  if (k < 0) throw new Error('not a generated body');
  const T = TEMPLATES[k].vertices;
  const s = [0, 0, 0] as V3,
    t = [0, 0, 0] as V3;
  for (let a = 0; a < 3; a++) {
    const top = Math.max(...T.map((v) => v[a])),
      bottom = Math.min(...T.map((v) => v[a]));
    const hi = T.findIndex((v) => v[a] === top),
      lo = T.findIndex((v) => v[a] === bottom);
    s[a] = (vertices[hi][a] - vertices[lo][a]) / (top - bottom);
    t[a] = vertices[lo][a] - s[a] * bottom;
  }
  const raw: Raw = [k, s, t];
  if (JSON.stringify(place(raw)[0]) !== JSON.stringify(vertices)) throw new Error('not a generated body');
  return raw;
}

const int = (fc: typeof import('fast-check'), min: number, max: number) => fc.integer({ min, max });
const triple = (fc: typeof import('fast-check'), min: number, max: number) =>
  fc.tuple(int(fc, min, max), int(fc, min, max), int(fc, min, max)) as unknown as Arbitrary<V3>;
const raw = (fc: typeof import('fast-check')) =>
  fc.tuple(int(fc, 0, 2), triple(fc, 1, 8), triple(fc, -20, 20)) as unknown as Arbitrary<Raw>;

const plane = (vertices: V3[], faces: V3[], f: number) => {
  const out = new Float64Array(4);
  facePlane(vertices.flat(), faces.flat(), f, out, 0);
  return Array.from(out);
};
const ourPlanes = ([vertices, faces]: PlanesCase) => faces.map((_, f) => plane(vertices, faces, f));

const PLANES_STARTER = `// Lab 4, step 2 of 4.10 (formula 4.1): the plane A x + B y + C z + D = 0 of every face.
// vertices: [[x, y, z], …]; faces: [[i, j, k], …], 0-based indices of V1 V2 V3 of each triangle.
//   A = (y2 − y1)(z3 − z1) − (z2 − z1)(y3 − y1)
//   B = −(x2 − x1)(z3 − z1) + (z2 − z1)(x3 − x1)
//   C = (x2 − x1)(y3 − y1) − (y2 − y1)(x3 − x1)
//   D = −x1·A − y1·B − z1·C
// Return [[A, B, C, D], …], one per face (compared up to a positive factor per face).
function planes(vertices, faces) {
  return [];
}
`;

const INSIDE_STARTER = `// Lab 4, 4.8: is the point inside the convex body? vertices: [[x, y, z], …]; faces: [[i, j, k], …]
// 0-based, counter-clockwise seen from outside, so every normal [A B C] points outward (4.7).
// With R_i = [A B C D] of face i (step 2 of 4.10) and V = [x y z 1]:
// inside when V·R_i < 0 for every face (4.12), outside when V·R_i > 0 for some face (4.13).
// point: [x, y, z]. Return true inside, false outside (either on the surface).
function insideBody(vertices, faces, point) {
  return false;
}
`;

const planes: CheckSpec<PlanesCase> = {
  name: 'planes',
  lab: 4,
  route: 'body',
  signature: 'planes(vertices, faces)',
  starter: PLANES_STARTER,
  style: 'value',
  arbitrary: (fc) => raw(fc).map(place, (v) => unplace(...(v as PlanesCase))),
  examples: [
    [CUBE_VERTICES, CUBE_FACES], // the assignment's cube
    place([TETRAHEDRON, [2, 3, 4], [1, -2, 5]]),
    place([OCTAHEDRON, [5, 1, 2], [-3, 0, 7]]),
    [
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
      [[0, 1, 2]],
    ], // a face in the plane xy → [0, 0, 1, 0]
    [
      [
        [2, 0, 5],
        [2, 4, 1],
        [2, 3, 9],
      ],
      [[0, 1, 2]],
    ], // in a plane x = 2
  ],
  expected: ourPlanes,
  judge: (c, o) => {
    const got = valueOf(o);
    const want = ourPlanes(c);
    const m = matrix(got, want.length, 4, `${want.length} planes [A, B, C, D]`);
    if (typeof m === 'string') return fail(m, got);
    for (let f = 0; f < want.length; f++) {
      const w = want[f],
        g = m[f];
      const k = g.reduce((s, x, i) => s + x * w[i], 0) / w.reduce((s, x) => s + x * x, 0);
      if (
        k > 0 &&
        firstDifference(
          g,
          w.map((x) => k * x),
        ) < 0
      )
        continue;
      const name = `face ${f} [${c[1][f].join(', ')}]`;
      if (
        k < 0 &&
        firstDifference(
          g,
          w.map((x) => k * x),
        ) < 0
      )
        return fail(`the normal of ${name} points the other way: n = (V2 − V1) × (V3 − V1) (4.4), vertices in the face's order`, got);
      return fail(`${name} is [${g.join(', ')}], expected [${w.join(', ')}] (or a positive multiple)`, got);
    }
    return pass(got);
  },
};

const verdict = ([vertices, faces, p]: InsideCase) =>
  pointInBody(createBody({ vertices: Float64Array.from(vertices.flat()), faces: Uint32Array.from(faces.flat()) }), p).verdict;

export const SURFACE_NOTE =
  'A point on the surface (some V·R_i = 0, none > 0) was called outside: it is neither inside by 4.12 nor outside by 4.13, so either answer is accepted there.';

type InsideRaw = [Raw, V3];
const insideBody: CheckSpec<InsideCase> = {
  name: 'insideBody',
  lab: 4,
  route: 'body',
  signature: 'insideBody(vertices, faces, point)',
  starter: INSIDE_STARTER,
  style: 'value',
  // the point as an offset from the body's centre, mostly near it
  arbitrary: (fc) =>
    fc.tuple(raw(fc), fc.oneof({ arbitrary: triple(fc, -4, 4), weight: 2 }, { arbitrary: triple(fc, -12, 12), weight: 1 })).map(
      ([r, q]) => [...place(r), r[2].map((t, a) => t + q[a]) as V3] as InsideCase,
      (v) => {
        const [vertices, faces, p] = v as InsideCase;
        const r = unplace(vertices, faces);
        return [r, p.map((x, a) => x - r[2][a]) as V3] as InsideRaw;
      },
    ),
  examples: [
    [...place([CUBE, [4, 4, 4], [-2, -2, -2]]), [1, 1, 1]],
    [...place([CUBE, [4, 4, 4], [-2, -2, -2]]), [3, 0, 0]],
    [...place([CUBE, [4, 4, 4], [-2, -2, -2]]), [2, 1, 0]], // on a face
    [...place([CUBE, [4, 4, 4], [-2, -2, -2]]), [-2, -2, -2]], // a vertex
    [...place([TETRAHEDRON, [3, 3, 3], [0, 0, 0]]), [0, 0, 0]],
    [...place([TETRAHEDRON, [3, 3, 3], [0, 0, 0]]), [1, 1, 1]], // just outside the slanted face
    [...place([OCTAHEDRON, [4, 4, 4], [1, 1, 1]]), [2, 2, 2]],
    [...place([OCTAHEDRON, [4, 4, 4], [1, 1, 1]]), [3, 3, 3]],
    [CUBE_VERTICES, CUBE_FACES, [0.5, 0.5, 0.5]], // the assignment's cube
    [CUBE_VERTICES, CUBE_FACES, [0.5, 0.5, 1.5]],
  ],
  expected: (c) => verdict(c) !== 'outside',
  judge: (c, o) => {
    const got = valueOf(o);
    const b = boolean(got);
    if (typeof b === 'string') return fail(b, got);
    const v = verdict(c);
    if (v === 'surface') return b ? pass(got) : pass(got, SURFACE_NOTE);
    if (b === (v === 'inside')) return pass(got);
    return fail(`returned ${describe(got)}, expected ${String(!b)}: (${c[2].join(', ')}) is ${v}`, got);
  },
};

export const specs: CheckSpec[] = [planes, insideBody];
