// De Casteljau's construction at one t, every level kept (lab 6's step-through and
// `icg bezier --casteljau-at`): level 0 is the control polygon, level j + 1 the points
// (1 − t)·P_i + t·P_i+1 of level j, and the last level is the one point p(t). The arithmetic is
// the one BezierCurve.point uses for 'casteljau' (s·q_i + t·q_i+1, s = 1 − t), so the last point
// is exactly bezierPoint(points, t, 'casteljau').
import type { ControlPoint } from './bezier.ts';

export type Point3 = [number, number, number];

/** The levels of de Casteljau's construction at t: n + 1 points, n points, …, 1 point. */
export function casteljauLevels(points: readonly ControlPoint[], t: number): Point3[][] {
  if (points.length < 1) throw new RangeError('de Casteljau needs at least one control point');
  const s = 1 - t;
  let level: Point3[] = points.map((p) => [p[0], p[1], p[2] ?? 0]);
  const levels: Point3[][] = [level];
  while (level.length > 1) {
    const next: Point3[] = [];
    for (let i = 0; i + 1 < level.length; i++) {
      const a = level[i],
        b = level[i + 1];
      next.push([s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]]);
    }
    levels.push(next);
    level = next;
  }
  return levels;
}
