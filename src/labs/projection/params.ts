// Lab 5's parameters, as the link stores them: the eye and the gaze, what is drawn (the scene
// polygon, a bundled body or the user's file) and its up axis, the polygon, normalising, the
// plane's half-width, whether WebGL draws beside ours, the comparison's zoom and grid and the
// step-through's step.
import { parseScene, DEFAULT_SCENE, MAX_SCENE_COORD } from '../../formats/scene.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import type { Schema } from '../../formats/params.ts';
import { STEP_COUNT } from '../../view/step-scene.ts';
import { parseNumberList, formatNumberList, numberListParam } from '../../formats/numlist.ts';

const DEFAULT = parseScene(DEFAULT_SCENE);
if (!DEFAULT.ok) throw new Error('the default scene does not parse');

export const schema = {
  // coordinates within ±1e6 (as the CLI and scene files): H, T and every projection stay finite
  eye: numberListParam(DEFAULT.eye, MAX_SCENE_COORD),
  gaze: numberListParam(DEFAULT.gaze, MAX_SCENE_COORD),
  show: { type: 'enum', default: 'polygon', options: ['polygon', ...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  poly: {
    type: 'custom',
    default: DEFAULT.points.flat(),
    parse: (t: string) => {
      const v = parseNumberList(t);
      return v && v.length >= 9 && v.length % 3 === 0 && v.length <= 3000 && v.every((x) => Math.abs(x) <= MAX_SCENE_COORD) ? v : null;
    },
    format: (v: number[]) => formatNumberList(v),
    explain: (t: string) => {
      const v = parseNumberList(t);
      if (!v) return 'cannot be read';
      if (v.length < 9 || v.length % 3 !== 0 || v.length > 3000)
        return `cannot be read (it needs 3 to 1000 vertices of 3 numbers, it has ${v.length} numbers)`;
      return 'has a number beyond ±1e6';
    },
  },
  norm: { type: 'bool', default: true },
  // 2 (as lab 7's default): from the assignment's eye (1 1 3) the normalised cube reaches 1.88
  // plane units from the centre, so the example of 5.3 is seen whole (1.5 cropped it)
  extent: { type: 'number', default: 2, min: 0.01, max: 1000 },
  gl: { type: 'bool', default: true },
  /** The comparison's zoom (CSS pixels a pixel; the toolbar offers 1× and 2×) and its pixel grid, as #/line's. */
  zoom: { type: 'number', default: 1, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
  /** The step-through's step: 0 the world, 1 … 5 after T1 … T5, 6 P (-1: not walking). */
  step: { type: 'number', default: -1, min: -1, max: STEP_COUNT - 1, int: true },
} satisfies Schema;
