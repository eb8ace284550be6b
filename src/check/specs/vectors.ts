// The checks of lab 1 (vectors): solve(A, b), the system of three equations of 1.4 task 2, and
// barycentric(A, B, C, T), the barycentric coordinates of section 1.3 (1.4 task 3).
import type { CheckSpec } from '../types.ts';
import type { Arbitrary } from 'fast-check';
import { solveLinearSystem } from '../../math/solve.ts';
import { barycentric as ourBarycentric } from '../../math/barycentric.ts';
import { acceptPrinted, describe, fail, firstDifference, numberList, pass, valueOf } from '../compare.ts';

type M3 = [number[], number[], number[]];
type P3 = [number, number, number];
type SolveCase = [M3, number[]];
type BaryCase = [P3, P3, P3, P3];

const ourSolve = (A: M3, b: number[]) => {
  const r = solveLinearSystem(A, b);
  return r.kind === 'unique' ? r.solution.map((x) => x + 0) : null;
};

const SOLVE_STARTER = `// Lab 1, task 2 of 1.4: the system of three linear equations
//   A[i][0]·x + A[i][1]·y + A[i][2]·z = b[i],  i = 0, 1, 2
// A: 3 rows of 3 numbers, b: 3 numbers.
// Return [x, y, z], or null when the system has no single solution
// (no solution at all, or infinitely many).
// The assignment's example: A = [[1, 1, 1], [-1, -2, 1], [2, 1, 3]], b = [6, -2, 13] → [1, 2, 3].
function solve(A, b) {
  return [0, 0, 0];
}
`;

const BARY_STARTER = `// Lab 1, section 1.3 (task 3 of 1.4): the barycentric coordinates of T in the triangle A B C,
//   T = t1·A + t2·B + t3·C,  t1 + t2 + t3 = 1,
// from [t1 t2 t3] = M^-1 · T with the columns of M the points A, B, C. When M is singular (a vertex
// at the origin, the triangle in the plane xy, xz or yz…), replace the problematic row of M by the
// constraint t1 + t2 + t3 = 1 (and the same row of T by 1).
// A, B, C, T: points [x, y, z]; T lies in the plane of the triangle. Return [t1, t2, t3].
function barycentric(A, B, C, T) {
  return [0, 0, 0];
}
`;

const int = (fc: typeof import('fast-check'), n: number) => fc.integer({ min: -n, max: n });
const row3 = (fc: typeof import('fast-check'), n: number) => fc.tuple(int(fc, n), int(fc, n), int(fc, n));

const solve: CheckSpec<SolveCase> = {
  name: 'solve',
  lab: 1,
  route: 'vectors',
  signature: 'solve(A, b)',
  starter: SOLVE_STARTER,
  style: 'value',
  // Small coefficients make singular systems (no or infinitely many solutions) common enough.
  arbitrary: (fc) =>
    fc.oneof(
      ...[3, 20].map((n) => fc.tuple(fc.tuple(row3(fc, n), row3(fc, n), row3(fc, n)), row3(fc, n)) as unknown as Arbitrary<SolveCase>),
    ),
  examples: [
    [
      [
        [1, 1, 1],
        [-1, -2, 1],
        [2, 1, 3],
      ],
      [6, -2, 13],
    ], // the assignment's example → [1, 2, 3]
    [
      [
        [0, 1, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
      [2, 3, 4],
    ], // a zero pivot: the rows must be swapped
    [
      [
        [1, 2, 3],
        [2, 4, 6],
        [1, 0, 1],
      ],
      [1, 2, 3],
    ], // infinitely many solutions → null
    [
      [
        [1, 2, 3],
        [2, 4, 6],
        [1, 0, 1],
      ],
      [1, 5, 3],
    ], // no solution → null
    [
      [
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ],
      [0, 0, 0],
    ],
    [
      [
        [1e-3, 1, 0],
        [1, 1, 0],
        [0, 0, 2],
      ],
      [1, 2, 4],
    ], // a small pivot
  ],
  expected: ([A, b]) => ourSolve(A, b),
  judge: ([A, b], o) => {
    const got = valueOf(o);
    const want = ourSolve(A, b);
    if (want === null && got === null) return pass(got);
    if (got === null) return fail(`returned null, expected [${want!.join(', ')}]: the system has one solution`, got);
    const x = numberList(got, 3, 'a list of 3 numbers or null');
    if (typeof x === 'string') return fail(x, got);
    if (want === null) return fail(`returned ${describe(got)}, expected null: the system has no single solution`, got);
    const i = firstDifference(x, want);
    return i < 0 ? pass(got) : fail(`${'xyz'[i]} = ${x[i]}, expected ${want[i]}`, got);
  },
};

// Dyadic weights (k/8) make T = t1 A + t2 B + t3 C exact, and let a case be unmapped (shrunk) again.
type BaryRaw = [P3, P3, P3, number, number, boolean];
const weightOf = (k: number) => k / 8;
function baryFromRaw([A, B, C, k2, k3, flat]: BaryRaw): BaryCase {
  const f = (p: P3): P3 => (flat ? [p[0], p[1], 0] : p);
  const [a, b, c] = [f(A), f(B), f(C)];
  const t2 = weightOf(k2),
    t3 = weightOf(k3),
    t1 = 1 - t2 - t3;
  const T = [0, 1, 2].map((i) => t1 * a[i] + t2 * b[i] + t3 * c[i] + 0) as P3;
  return [a, b, c, T];
}
function baryToRaw(v: unknown): BaryRaw {
  const [A, B, C, T] = v as BaryCase;
  const r = ourBarycentric(A, B, C, T);
  if (!r.ok) throw new Error('not a triangle');
  const [k2, k3] = [r.t[1] * 8, r.t[2] * 8].map(Math.round);
  const flat = A[2] === 0 && B[2] === 0 && C[2] === 0;
  return [A, B, C, k2, k3, flat];
}
const nonDegenerate = ([A, B, C, T]: BaryCase) => ourBarycentric(A, B, C, T).ok;
const ourT = ([A, B, C, T]: BaryCase) => {
  const r = ourBarycentric(A, B, C, T);
  return r.ok ? r.t.map((x) => x + 0) : null;
};

const barycentric: CheckSpec<BaryCase> = {
  name: 'barycentric',
  lab: 1,
  route: 'vectors',
  signature: 'barycentric(A, B, C, T)',
  starter: BARY_STARTER,
  style: 'value',
  arbitrary: (fc) =>
    fc
      .tuple(row3(fc, 6), row3(fc, 6), row3(fc, 6), int(fc, 12), int(fc, 12), fc.boolean())
      .map((raw) => baryFromRaw(raw as BaryRaw), baryToRaw)
      .filter(nonDegenerate),
  examples: [
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [0.25, 0.25, 0.5],
    ],
    [
      [0, 0, 0],
      [4, 0, 1],
      [0, 4, 2],
      [1, 1, 0.75],
    ], // a vertex at the origin: the matrix is singular
    [
      [1, 1, 0],
      [5, 1, 0],
      [1, 5, 0],
      [2, 2, 0],
    ], // in the plane xy: the z row is all zeros
    [
      [1, 0, 3],
      [1, 4, 5],
      [1, 2, 9],
      [1, 2, 5],
    ], // in a plane x = 1 (not singular)
    [
      [2, 2, 2],
      [6, 2, 2],
      [2, 6, 2],
      [8, 8, 2],
    ], // outside the triangle: a negative coordinate
    [
      [3, 1, 2],
      [7, 2, 1],
      [4, 6, 5],
      [7, 2, 1],
    ], // T at vertex B → [0, 1, 0]
  ],
  expected: ourT,
  judge: (input, o) => {
    const got = valueOf(o);
    const want = ourT(input)!;
    const t = numberList(got, 3);
    if (typeof t === 'string') return fail(t, got);
    const i = firstDifference(t, want);
    return i < 0 ? pass(got) : fail(`t${i + 1} = ${t[i]}, expected ${want[i]}`, got);
  },
};

export const specs: CheckSpec[] = [acceptPrinted(solve), acceptPrinted(barycentric)];
