// Assignment 1.4.1: the results v1, s, v2, v3, v4, M1, M2, M3 from editable operands.
import * as vec3 from './vec3.ts';
import * as mat from './mat.ts';

export interface Assignment1Input {
  /** v1 = a + b, s = v1 · b, v2 = v1 × c */
  a: number[];
  b: number[];
  c: number[];
  /** M1 = A + B, M2 = A · Bᵀ, M3 = A · B⁻¹ (3x3, arrays of rows) */
  A: number[][];
  B: number[][];
}

export interface Assignment1Result {
  v1: number[];
  s: number;
  v2: number[];
  v3: number[];
  v4: number[];
  M1: number[][];
  M2: number[][];
  /** null when B is singular (no inverse). */
  M3: number[][] | null;
}

export const ASSIGNMENT1_DEFAULTS: Assignment1Input = {
  a: [2, 3, -4],
  b: [-1, 4, -1],
  c: [2, 2, 4],
  A: [
    [1, 2, 3],
    [2, 1, 3],
    [4, 5, 1],
  ],
  B: [
    [-1, 2, -3],
    [5, -2, 7],
    [-4, -1, 3],
  ],
};

export function assignment1(input: Assignment1Input = ASSIGNMENT1_DEFAULTS): Assignment1Result {
  const v1 = vec3.add([0, 0, 0], input.a, input.b);
  const s = vec3.dot(v1, input.b);
  const v2 = vec3.cross([0, 0, 0], v1, input.c);
  const v3 = vec3.normalize([0, 0, 0], v2); // "v3 = |v2|, unit vector"
  const v4 = vec3.negate([0, 0, 0], v2);
  const A = mat.fromRows(input.A);
  const B = mat.fromRows(input.B);
  const M1 = mat.add(mat.create(3), A, B);
  const M2 = mat.multiply(mat.create(3), A, mat.transpose(mat.create(3), B));
  const Binv = mat.invert(mat.create(3), B);
  const M3 = Binv ? mat.multiply(mat.create(3), A, Binv) : null;
  return { v1, s, v2, v3, v4, M1: mat.toRows(M1), M2: mat.toRows(M2), M3: M3 ? mat.toRows(M3) : null };
}
