// Lab 6's function for the "Your code" panel: bezier (4, 5), the curve's point at the page's t for
// the page's control points. "Show this case" writes the case's control points and t; paste mode
// reads a plain list of points "x y z", one a line: one point (the curve at t) or the whole curve.
import { specByName } from '../../check/index.ts';
import type { Json, Outcome } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { printedNumbers } from '../../check/printed.ts';
import { MAX_COORD, MAX_POINTS, MIN_POINTS, type BezierKit } from './params.ts';

/**
 * Points "x y z" one a line (blank lines skipped). One point is the curve at t; several are taken
 * as the curve at t = 0 … 1 in equal steps (the assignment's 6.3 prints t = 0, 0.01, …, 1), and
 * the one at `t` is compared (put t on one of those steps).
 */
export function parseCurvePoints(text: string, t: number): Outcome | { error: string } {
  const points: Json[][] = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    if (lines[i].trim() === '') continue;
    const v = printedNumbers(lines[i]);
    if (v.length !== 3) return { error: `Line ${i + 1} is not a point "x y z" of three numbers: “${lines[i].trim().slice(0, 40)}”.` };
    points.push(v);
  }
  if (!points.length) return { error: 'No points: paste the lines "x y z" your program printed, one point a line.' };
  return { kind: 'value', value: points[Math.round(t * (points.length - 1))] };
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
      current: () => [p.pts.map((q) => [...q]), p.t],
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
        hint: 'Paste the points your program printed for the control points on the page, "x y z" one a line: the curve at the page’s t, or the whole curve for t = 0 … 1 in equal steps (the one at t is compared).',
        parse: (text) => parseCurvePoints(text, p.t),
      },
    },
  ];
}
