// The view transformation one matrix at a time (lab 5's step-through and
// `icg project --steps`): the points after T1, after T1 T2, …, after T1 … T5 = T (eye coordinates,
// formulas 5.2–5.6), each stage the previous one times its matrix (row vectors, A' = A M).
import type { Vec3In } from './transform.ts';

export type StageName = 'T1' | 'T2' | 'T3' | 'T4' | 'T5';
export const STAGE_NAMES: readonly StageName[] = ['T1', 'T2', 'T3', 'T4', 'T5'];

export interface ViewStage {
  name: StageName;
  /** The matrix applied at this stage, 4x4 row-major. */
  matrix: Float64Array;
  /** The points after it. */
  points: [number, number, number][];
}

/** [x y z 1] M for an affine M (last column 0 0 0 1). */
export function applyAffine(M: ArrayLike<number>, p: Vec3In): [number, number, number] {
  const [x, y, z] = [p[0], p[1], p[2]];
  return [
    x * M[0] + y * M[4] + z * M[8] + M[12] + 0,
    x * M[1] + y * M[5] + z * M[9] + M[13] + 0,
    x * M[2] + y * M[6] + z * M[10] + M[14] + 0,
  ];
}

/** The five stages for scene points, given T1 … T5 (viewTransform's). */
export function viewStages(points: readonly Vec3In[], m: Record<StageName, Float64Array>): ViewStage[] {
  let current: readonly Vec3In[] = points;
  return STAGE_NAMES.map((name) => {
    const pts = current.map((p) => applyAffine(m[name], p));
    current = pts;
    return { name, matrix: m[name], points: pts };
  });
}
