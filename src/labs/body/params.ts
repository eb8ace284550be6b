// Lab 4's link parameters: the body (bundled or the opened file) and its up axis, the test point V,
// how the body is drawn (from an eye, or with z, y or x = 0), the planes' page, the orientation
// fix and the step-through's step.
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { MAX_ORBIT_COORD } from '../../view/orbit.ts';
import type { Schema } from '../../formats/params.ts';
import { numberListParam, parseNumberList, formatNumberList } from '../../formats/numlist.ts';
import { MAX_OBJ_FACES } from '../../formats/obj-build.ts';

/** The default direction of the eye from the body's centre: in front, to the right, a little above (elevation 24°). */
export const DEFAULT_EYE = [1, -2, 1];

/** The link's `eye`: three numbers within ±1e6, not all zero (a zero direction is refused with a message). */
export const eyeParam = (() => {
  const base = numberListParam(DEFAULT_EYE, MAX_ORBIT_COORD);
  return {
    ...base,
    parse: (t: string) => {
      const v = base.parse(t);
      return v && v.some((x) => x !== 0) ? v : null;
    },
    explain: (t: string) => (base.parse(t) ? 'is no direction (0, 0, 0)' : base.explain(t)),
  };
})();

export const schema = {
  body: { type: 'enum', default: 'cube', options: [...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  /** The test point V; "centre" = the body's centre. */
  test: {
    type: 'custom',
    default: [] as number[],
    parse: (t: string) => (t === 'centre' || t === '' ? [] : parseNumberList(t, 3)),
    format: (v: number[]) => (v.length === 3 ? formatNumberList(v) : 'centre'),
  },
  /** How the body is drawn: from the eye (standing, z up; the default) or with z = 0, y = 0, x = 0 (the links from before the eye view). */
  drop: { type: 'enum', default: 'eye', options: ['eye', 'z', 'y', 'x'] },
  /** The eye's direction from the body's centre (only the direction counts: the drawing is a parallel projection scaled to fit). */
  eye: eyeParam,
  page: { type: 'number', default: 0, min: 0, int: true },
  /** Orient the faces of a body not consistently wound (src/geometry/orient.ts); off: the planes follow the file. */
  orient: { type: 'bool', default: false },
  /** The step-through's step, 0 = the first plane or the ray (-1: not walking); past the walk's last step it clamps. */
  step: { type: 'number', default: -1, min: -1, max: MAX_OBJ_FACES, int: true },
} satisfies Schema;
