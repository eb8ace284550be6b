// Lab 1's link parameters: the operands of 1.4.1 (a, b, c, A, B), the system of 1.4.2, the
// triangle and point of 1.4.3, and the steps of the two walks.
import { ASSIGNMENT1_DEFAULTS } from '../../math/assignment1.ts';
import type { Schema } from '../../formats/params.ts';
import { numberListParam } from '../../formats/numlist.ts';

/** The most steps a walk has (a singular [A B C]: system, det, replace, three pivots, solve, check). */
export const MAX_BARY_STEPS = 8;
/** The steps of the 1.4.2 walk: the system, one per column, the solution. */
export const SOLVE_STEPS = 5;

const D = ASSIGNMENT1_DEFAULTS;
/** Largest |entry| a field or a link may give (as the CLI's coordinates): products and sums of such stay far from overflow. */
export const MAX_ENTRY = 1e6;
export const schema = {
  a: numberListParam(D.a, MAX_ENTRY),
  b: numberListParam(D.b, MAX_ENTRY),
  c: numberListParam(D.c, MAX_ENTRY),
  A: numberListParam(D.A.flat(), MAX_ENTRY),
  B: numberListParam(D.B.flat(), MAX_ENTRY),
  eq: numberListParam([1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13], MAX_ENTRY),
  tri: numberListParam([1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.3, 0.5], MAX_ENTRY),
  /** The barycentric walk's step (steps.ts), 0 = the system (-1: not walking); past the walk's last step it clamps. */
  bstep: { type: 'number', default: -1, min: -1, max: MAX_BARY_STEPS - 1, int: true },
  /** The 1.4.2 walk's step, 0 = the system (-1: not walking). */
  estep: { type: 'number', default: -1, min: -1, max: SOLVE_STEPS - 1, int: true },
} satisfies Schema;
