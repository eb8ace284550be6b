// Lab 5's functions for the "Your code" panel: viewMatrix (T = T1 T2 T3 T4 T5, 5.6) for the page's
// eye and gaze, and project (5.9) of the first scene vertex (the polygon's first vertex, or the
// drawn body's). "Show this case" writes the case's eye, gaze (and point, as the polygon's first
// vertex); paste mode reads the numbers of the assignment's console output.
import type { Json, Outcome } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { withSpecs } from '../../app/your-code/hooks.ts';
import type { Kit } from '../../app/page-kit.ts';
import type { Body } from '../../geometry/body.ts';
import { MAX_SCENE_COORD } from '../../formats/scene.ts';
import { PRECISION_HINT, printedNumbers, readPrinted } from '../../check/printed.ts';
import type { schema } from './params.ts';

/** T printed last (after T1 … T5, P or the scene), row by row: the last 16 numbers as 4 rows of 4. */
export function parseViewMatrix(text: string): Outcome | { error: string } {
  const { values, within } = readPrinted(text);
  if (values.length < 16) return { error: `Found ${values.length} numbers in the text; T is 4 rows of 4, 16 numbers.` };
  const rows = <T>(v: T[]) => [0, 1, 2, 3].map((r) => v.slice(-16).slice(r * 4, r * 4 + 4));
  return { kind: 'value', value: rows(values), within: rows(within) };
}

/** The words a program prints for a point it cannot project (at or behind the eye). */
const NOT_PROJECTED = /\b(behind|null|none|cannot|not visible|invisible)\b/i;

/** xp and yp printed last; a point at or behind the eye when the text says so and has fewer than two numbers after the word. */
export function parseProjected(text: string): Outcome | { error: string } {
  const word = NOT_PROJECTED.exec(text);
  if (word && printedNumbers(text.slice(word.index)).length < 2) return { kind: 'value', value: null };
  const { values, within } = readPrinted(text);
  if (values.length < 2)
    return { error: `Found ${values.length} number${values.length === 1 ? '' : 's'} in the text; the projection is xp and yp.` };
  return { kind: 'value', value: values.slice(-2), within: within.slice(-2) };
}

const point3 = (v: Json): number[] | null => {
  if (!Array.isArray(v) || v.length !== 3) return null;
  const q = v.map((x) => (typeof x === 'number' ? x : NaN));
  return q.every((x) => Number.isFinite(x) && Math.abs(x) <= MAX_SCENE_COORD) ? q : null;
};

/**
 * The hooks of #/projection. `body` is the drawn body (normalised when the page normalises it), or
 * null while the scene polygon is drawn.
 */
export function projectionCode(kit: Kit<typeof schema>, body: () => Body | null): CodeHooks[] {
  const p = kit.p;
  const firstVertex = (): number[] => {
    const b = p.show === 'polygon' ? null : body();
    return b ? Array.from(b.vertices.subarray(0, 3)) : p.poly.slice(0, 3);
  };
  /** Eye and gaze (and the point as the polygon's first vertex) from a case; a value the page cannot hold is said. */
  const show = (eye: Json, gaze: Json, point?: Json) => {
    const e = point3(eye),
      g = point3(gaze),
      q = point === undefined ? null : point3(point);
    kit.notice(
      'code-case',
      e && g && (point === undefined || q) ? null : `This case has a coordinate beyond ±${MAX_SCENE_COORD}: the page cannot show it.`,
    );
    if (e) p.eye = e;
    if (g) p.gaze = g;
    if (q) {
      p.show = 'polygon'; // the case's point is the polygon's first vertex
      p.poly = [...q, ...p.poly.slice(3)];
    }
    kit.refresh(true);
    kit.changed();
  };
  return withSpecs([
    [
      'viewMatrix',
      {
        current: () => [[...p.eye], [...p.gaze]],
        show: ([eye, gaze]) => show(eye, gaze),
        paste: {
          hint: `Paste what your program printed for the eye and gaze on the page: its last 16 numbers are taken as T (5.6), row by row. ${PRECISION_HINT}`,
          parse: parseViewMatrix,
        },
      },
    ],
    [
      'project',
      {
        current: () => [[...p.eye], [...p.gaze], firstVertex()],
        show: ([eye, gaze, point]) => show(eye, gaze, point),
        paste: {
          hint: `Paste what your program printed for the first vertex of the scene on the page: its last two numbers are taken as xp, yp (5.9). ${PRECISION_HINT}`,
          parse: parseProjected,
        },
      },
    ],
  ]);
}
