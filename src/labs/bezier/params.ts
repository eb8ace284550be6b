// The lab 6 page's parameters: one plain object, stored in the URL hash.
import { BEZIER_METHODS } from '../../geometry/bezier.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { type Schema } from '../../formats/params.ts';
import type { Kit } from '../../app/page-kit.ts';
import { parseNumber } from '../../formats/number.ts';
import { numberListParam } from '../../formats/numlist.ts';

/**
 * The default path: a closed loop (first point = last point, so it loops without a jump) of
 * degree 8 around the body at the origin. The curve stays 3.4 to 3.9 from the z axis (the
 * normalised body fits [−1, 1]³) and rises to z ≈ 2.9 above and dips to z ≈ −0.7 below it, so
 * the flight sees the top, the sides and the bottom.
 */
export const DEFAULT_POINTS: number[][] = [
  [3.5, 0, 1.4],
  [3.2, 3.2, 2],
  [0, 6, 3.5],
  [-4.9, 4.9, 4],
  [-7, 0, 3],
  [-4.9, -4.9, 0],
  [0, -6, -2],
  [3.2, -3.2, -1.5],
  [3.5, 0, 1.4],
];
export const MAX_POINTS = 100;
export const MIN_POINTS = 2;
/** Largest |coordinate| of a control point: far beyond the views, and no sum of Bernstein terms can overflow. */
export const MAX_COORD = 1e6;

/** A coordinate as the link keeps it: at most 4 decimals, no float noise, -0 as 0. */
export const round4 = (x: number): number => Math.round(x * 1e4) / 1e4 + 0;

/** "x,y,z;x,y,z;…" (2D points get z = 0); null unless 2..MAX_POINTS finite points. */
export function parsePoints(text: string): number[][] | null {
  const groups = text
    .split(';')
    .map((g) => g.trim())
    .filter(Boolean);
  if (groups.length < MIN_POINTS || groups.length > MAX_POINTS) return null;
  const out: number[][] = [];
  for (const g of groups) {
    const parts = g.split(/[\s,]+/).filter(Boolean);
    if (parts.length !== 2 && parts.length !== 3) return null;
    const v = parts.map((t) => parseNumber(t));
    if (v.some((x) => x === null || Math.abs(x) > MAX_COORD)) return null;
    out.push([round4(v[0]!), round4(v[1]!), round4(v[2] ?? 0)]); // as it will be written: the link reproduces itself
  }
  return out;
}

/** Coordinates as short text: at most 4 decimals, no float noise. */
export const fmt = (x: number): string => String(round4(x));

export function formatPoints(points: readonly (readonly number[])[]): string {
  return points.map((p) => p.map(fmt).join(',')).join(';');
}

export const schema = {
  pts: { type: 'custom', default: DEFAULT_POINTS, parse: parsePoints, format: formatPoints },
  /** A bundled body, or 'file': the last OBJ file opened on this page (kept in IndexedDB). */
  body: { type: 'enum', default: 'cube', options: [...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  method: { type: 'enum', default: 'bernstein', options: BEZIER_METHODS },
  step: { type: 'number', default: 0.01, min: 0.001, max: 1 },
  t: { type: 'number', default: 0, min: 0, max: 1 },
  play: { type: 'bool', default: false },
  speed: { type: 'number', default: 0.05, min: 0.005, max: 1 },
  loop: { type: 'bool', default: true },
  moving: { type: 'enum', default: 'eye', options: ['eye', 'gaze'] },
  /** The gaze while the eye moves (the body's centre); within ±MAX_COORD so H and the view stay finite. */
  gaze: numberListParam([0, 0, 0], MAX_COORD),
  /** The eye while the gaze moves; within ±MAX_COORD. */
  eye: numberListParam([7, -7, 5], MAX_COORD),
  path: { type: 'bool', default: true },
  /** de Casteljau's step-through at t: the level shown, 0 = the control polygon (-1: not walking); past the degree it clamps. */
  level: { type: 'number', default: -1, min: -1, max: MAX_POINTS - 1, int: true },
  /** The t of de Casteljau's step-through (its own, beside it; the flight has t). */
  ct: { type: 'number', default: 0.5, min: 0, max: 1 },
} satisfies Schema;

/** The page kit of #/bezier (src/app/page-kit.ts). */
export type BezierKit = Kit<typeof schema>;
