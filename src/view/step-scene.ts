// Lab 5's step-through as a scene in 3D: step 0 the scene in world coordinates, steps
// 1…5 the scene after T1, T1 T2, …, T1 … T5 (viewStages), step 6 the points projected by P onto
// the plane z = H of the eye system (5.9: x_p = x H / z, y_p = y H / z). The eye's own axes (from O,
// along x_e, y_e, z_e) and the gaze G go through the same stages, so at step 5 they lie on the
// coordinate axes. One fixed observer camera (framing every step) draws them all, so the motion
// from step to step is seen.
import { viewStages, STAGE_NAMES } from './stages.ts';
import { viewTransform, type Vec3In } from './transform.ts';

export type P3 = [number, number, number];

/** The number of steps: world, T1 … T5, P. */
export const STEP_COUNT = 7;

export interface StepScene {
  /** points[k]: every point at step k (0: world, 1…5: after T1…T5, 6: projected); the same order each step. */
  points: P3[][];
  /** Where the eye's points start in each step's list: O, O + L x_e, O + L y_e, O + L z_e, then G. */
  eyeStart: number;
  /** The length L of the drawn eye axes. */
  axisLength: number;
  /** H = |O − G|, the plane's distance from the eye. */
  H: number;
}

/**
 * The seven steps for scene points `verts` (x y z …) seen from `eye` towards `gaze`, or null when T
 * cannot be built. A point at or behind the eye (z_o ≤ 1e-9 H) is not projected: at step 6 it stays
 * where T put it.
 */
export function stepScene(verts: ArrayLike<number>, eye: Vec3In, gaze: Vec3In): StepScene | null {
  const v = viewTransform(eye, gaze);
  if (!v.ok) return null;
  const { T, H } = v;
  const world: P3[] = [];
  for (let i = 0; i + 2 < verts.length; i += 3) world.push([verts[i], verts[i + 1], verts[i + 2]]);
  const eyeStart = world.length;
  const L = Math.max(H / 3, 0.25);
  const O: P3 = [eye[0], eye[1], eye[2]];
  world.push(O);
  // the eye system's axes in scene coordinates: the columns of T's rotation (orthogonal)
  for (let c = 0; c < 3; c++) world.push([O[0] + L * T[c], O[1] + L * T[4 + c], O[2] + L * T[8 + c]]);
  world.push([gaze[0], gaze[1], gaze[2]]);
  const stages = viewStages(world, { T1: v.T1, T2: v.T2, T3: v.T3, T4: v.T4, T5: v.T5 });
  const eyeCoords = stages[STAGE_NAMES.length - 1].points;
  const near = 1e-9 * H;
  const projected = eyeCoords.map((p, i): P3 =>
    i < eyeStart && p[2] > near ? [(p[0] * H) / p[2], (p[1] * H) / p[2], H] : [p[0], p[1], p[2]],
  );
  return { points: [world, ...stages.map((s) => s.points), projected], eyeStart, axisLength: L, H };
}

/** The points of step a moved the fraction u (0…1) of the way to step b's (for the animation). */
export function lerpPoints(a: readonly P3[], b: readonly P3[], u: number): P3[] {
  return a.map((p, i) => [p[0] + (b[i][0] - p[0]) * u, p[1] + (b[i][1] - p[1]) * u, p[2] + (b[i][2] - p[2]) * u]);
}

/** A fixed observer for all steps: its eye, its gaze (the centre of everything drawn) and a plane half-width that frames it. */
export function observerFor(s: StepScene): { eye: P3; gaze: P3; extent: number } {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  const grow = (p: readonly number[]) => {
    for (let a = 0; a < 3; a++)
      if (Number.isFinite(p[a])) {
        lo[a] = Math.min(lo[a], p[a]);
        hi[a] = Math.max(hi[a], p[a]);
      }
  };
  grow([0, 0, 0]);
  for (const step of s.points) for (const p of step) grow(p);
  const c: P3 = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  const r = Math.max(1e-6, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
  const dir = [0.52, -0.72, 0.46];
  const n = Math.hypot(...dir);
  const D = 3 * r;
  return { eye: [c[0] + (D * dir[0]) / n, c[1] + (D * dir[1]) / n, c[2] + (D * dir[2]) / n], gaze: c, extent: 0.95 * r };
}
