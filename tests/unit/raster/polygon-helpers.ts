// Helpers for the polygon tests.
import type { Point } from '../../../src/raster/polygon.ts';

/** Clockwise (y up) convex hull without collinear points, by the monotone chain. */
export function convexHullClockwise(points: readonly (readonly [number, number])[]): Point[] {
  const p = [...new Map(points.map((q) => [`${q[0]},${q[1]}`, q] as const)).values()].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p.map((q) => [q[0], q[1]]);
  const cross = (o: readonly number[], a: readonly number[], b: readonly number[]) =>
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower: (readonly [number, number])[] = [],
    upper: (readonly [number, number])[] = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (const q of [...p].reverse()) {
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  const ccw = [...lower.slice(0, -1), ...upper.slice(0, -1)];
  return ccw.reverse().map((q) => [q[0], q[1]]);
}
