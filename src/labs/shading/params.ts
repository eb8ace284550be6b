// The lab 7 page's parameters: one plain object, stored in the URL hash.
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { SHADING_MODES, DEFAULT_HALF_EXTENT } from '../../shading/render.ts';
import { lightAtHandle } from '../../shading/light-sphere.ts';
import { defaultLighting, type Lighting } from '../../shading/illumination.ts';
import { type Schema, type Values } from '../../formats/params.ts';
import { numberListParam } from '../../formats/numlist.ts';

/** The page's default eye: three sides of the cube in view (the CLI keeps the assignment's (1, 1, 3)). */
const PAGE_EYE = [2.2, 1.4, 2.6];
const round = (v: number[]) => v.map((x) => Math.round(x * 1000) / 1000);
/** Largest |coordinate| of the eye, gaze and light a link may give (the body is in [−1, 1]). */
export const MAX_SCENE_COORD = 1e4;
/** Most stages of the step-through's walk of one frame (stage 1 the rear faces, then the triangles in chunks). */
export const MAX_STAGES = 200;
/** A point x,y,z of the scene; coordinates beyond ±MAX_SCENE_COORD are refused. */
const point = (def: number[]) => {
  const q = numberListParam(def);
  return {
    ...q,
    parse: (t: string) => {
      const v = q.parse(t);
      return v && v.every((x) => Math.abs(x) <= MAX_SCENE_COORD) ? v : null;
    },
  };
};

export const schema = {
  body: { type: 'enum', default: 'bunny', options: [...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  mode: { type: 'enum', default: 'gouraud', options: SHADING_MODES },
  eye: point(PAGE_EYE),
  gaze: point([0, 0, 0]),
  /** Up and to the right of the eye seen from the body, 30° from it (handle 0.12, 0.12 of light-sphere.ts), as far away as the eye. */
  light: point(round(lightAtHandle(PAGE_EYE, [0, 0, 0], [0.12, 0.12], Math.hypot(...PAGE_EYE))!)),
  /** Viewport: plane units from the centre to the nearer edge (the wheel changes it). */
  extent: { type: 'number', default: DEFAULT_HALF_EXTENT, min: 0.05, max: 50 },
  backfaces: { type: 'enum', default: 'angle', options: ['angle', 'plane', 'projection', 'off'] },
  zbuffer: { type: 'bool', default: true },
  persp: { type: 'bool', default: true },
  minimax: { type: 'bool', default: false },
  // I_a k_a + I_i k_d = 51 + 153 = 204 leaves room for the highlight of (7.9), I_i k_s = 77: a
  // face turned to the light is not white already; the unlit side (51) stands out from the background
  Ia: { type: 'number', default: 255, min: 0, max: 255 },
  ka: { type: 'number', default: 0.2, min: 0, max: 1 },
  Ii: { type: 'number', default: 255, min: 0, max: 1000 },
  kd: { type: 'number', default: 0.6, min: 0, max: 1 },
  specular: { type: 'bool', default: true },
  ks: { type: 'number', default: 0.3, min: 0, max: 1 },
  n: { type: 'number', default: 20, min: 0.1, max: 1000 },
  distance: { type: 'bool', default: false },
  k: { type: 'number', default: 1, min: 0, max: 100 },
  rgb: { type: 'bool', default: false },
  colour: {
    type: 'custom',
    default: '#e0b070',
    parse: (t: string) => (/^#[0-9a-f]{6}$/i.test(t) ? t.toLowerCase() : null),
    format: (v: string) => v,
  },
  lightColour: {
    type: 'custom',
    default: '#ffffff',
    parse: (t: string) => (/^#[0-9a-f]{6}$/i.test(t) ? t.toLowerCase() : null),
    format: (v: string) => v,
  },
  size: { type: 'number', default: 400, min: 64, max: 1024, int: true },
  gl: { type: 'bool', default: true },
  /** The comparison's zoom (CSS pixels a pixel; the toolbar offers 1× and 2×) and its pixel grid, as #/line's. */
  zoom: { type: 'number', default: 1, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
  /** A body whose faces are not consistently wound is shown with them oriented (src/geometry/orient.ts); 0: the file's own winding. */
  orient: { type: 'bool', default: true },
  /** The step-through's stage, 0 = the rear faces, i the first i chunks of triangles (-1: not walking); past the frame's last it clamps. */
  stage: { type: 'number', default: -1, min: -1, max: MAX_STAGES - 1, int: true },
} satisfies Schema;
export type Params = Values<typeof schema>;

/** "#rrggbb" → [r, g, b] in 0..1. */
function hexToUnit(hex: string): [number, number, number] {
  const v = parseInt(hex.slice(1), 16);
  return [((v >> 16) & 255) / 255, ((v >> 8) & 255) / 255, (v & 255) / 255];
}

/** The illumination model's parameters (7.5–7.10) of the page's values; the body and light colours only with RGB. */
export function lightingOf(p: Params): Lighting {
  const L = defaultLighting(p.light, p.eye);
  L.Ia = p.Ia;
  L.ka = p.ka;
  L.Ii = p.Ii;
  L.kd = p.kd;
  L.specular = p.specular;
  L.ks = p.ks;
  L.n = p.n;
  L.distance = p.distance;
  L.k = p.k;
  if (p.rgb) {
    L.body = hexToUnit(p.colour);
    L.lightColor = hexToUnit(p.lightColour);
  }
  return L;
}
