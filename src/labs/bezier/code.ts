// Lab 6's function for the "Your code" panel: bezier (4, 5), the curve's point for the page's
// control points. Run calls it at the page's t when that is inside (0, 1), else at t = RUN_T (at
// t = 0 or 1 the curve is a control point, and `return points[0]` would pass). "Show this case"
// writes the case's control points and t; paste mode reads the whole curve a program printed,
// "x y z" one a line for t = 0, step, …, 1 at the page's step, and compares every point.
import { specByName } from '../../check/index.ts';
import { bezierCurveCheck } from '../../check/specs/bezier.ts';
import type { CheckSpec, Json, Outcome } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { PRECISION_HINT, readPrinted } from '../../check/printed.ts';
import { MAX_COORD, MAX_POINTS, MIN_POINTS, type BezierKit } from './params.ts';

/** Run's t when the page's t is 0 or 1: inside (0, 1), and not the middle, so a curve read backwards fails too. */
export const RUN_T = 0.3;

/** Points "x y z" one a line (blank lines skipped): the curve as printed, each number with its precision. */
export function parseCurvePoints(text: string): Outcome | { error: string } {
  const points: Json[][] = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    if (lines[i].trim() === '') continue;
    const r = readPrinted(lines[i]);
    if (r.values.length !== 3)
      return { error: `Line ${i + 1} is not a point "x y z" of three numbers: “${lines[i].trim().slice(0, 40)}”.` };
    points.push(r.values);
  }
  if (!points.length) return { error: 'No points: paste the lines "x y z" your program printed, one point a line.' };
  // each number's precision as the whole paste shows it (a short 0.5 beside six-digit numbers is 0.500000)
  const all = readPrinted(lines.filter((l) => l.trim() !== '').join('\n')).within;
  return { kind: 'value', value: points, within: points.map((_, k) => all.slice(3 * k, 3 * k + 3)) };
}

const point3 = (v: Json): number[] | null =>
  Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= MAX_COORD)
    ? (v as number[])
    : null;

/** `parts`: what follows a link (the editing and the flight), told when a case is shown. */
export function bezierCode(kit: BezierKit, parts: { linked(): void }[]): CodeHooks[] {
  const p = kit.p;
  const spec = specByName('bezier');
  if (!spec) return [];
  return [
    {
      spec,
      current: () => [p.pts.map((q) => [...q]), p.t > 0 && p.t < 1 ? p.t : RUN_T],
      show: ([points, t]) => {
        const pts = Array.isArray(points) ? points.map(point3) : [];
        const ok = pts.length >= MIN_POINTS && pts.length <= MAX_POINTS && pts.every((q) => q !== null);
        kit.notice(
          'code-case',
          ok ? null : `The page holds ${MIN_POINTS} to ${MAX_POINTS} control points within ±${MAX_COORD}: this case cannot be shown.`,
        );
        if (ok) p.pts = pts.map((q) => [...q!]);
        if (typeof t === 'number' && t >= 0 && t <= 1) p.t = t;
        p.play = false;
        parts.forEach((x) => x.linked()); // as after a link: the curve, the point list and the flight follow
        kit.refresh(true);
        kit.changed();
      },
      paste: {
        hint: `Paste the curve your program printed for the control points on the page, one point "x y z" a line for t = 0, step, …, 1 at the page’s step (6.3): every point is compared. ${PRECISION_HINT}`,
        parse: parseCurvePoints,
        against: { spec: bezierCurveCheck as unknown as CheckSpec, current: () => [p.pts.map((q) => [...q]), p.step] },
      },
    },
  ];
}
