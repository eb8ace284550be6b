// The point-list and scene text format (labs 5 and 6). One statement per line:
//   eye x y z        the eye O
//   gaze x y z       the gaze G
//   v x y z          a point (a polygon vertex, a control point); `x y z` alone is the same
//   body NAME        (scenes only) a bundled body, e.g. `body cube`, drawn instead of / with the polygon
//   # ...            a comment, also after a statement; blank lines are ignored
// Numbers are separated by blanks or commas. Errors name the line. Never throws.

export type PointListResult =
  | { ok: true; points: number[][]; eye?: [number, number, number]; gaze?: [number, number, number]; body?: string }
  | { ok: false; line: number; error: string };

export type SceneResult =
  | { ok: true; eye: [number, number, number]; gaze: [number, number, number]; points: number[][]; body?: string }
  | { ok: false; line: number; error: string };

/** Longest accepted text (characters). */
export const MAX_SCENE_CHARS = 4 * 1024 * 1024;
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

function parse(text: string, allowBody: boolean): PointListResult {
  if (typeof text !== 'string') return { ok: false, line: 0, error: 'not text' };
  if (text.length > MAX_SCENE_CHARS) return { ok: false, line: 0, error: `the file is too large (over ${MAX_SCENE_CHARS / 1048576} MB)` };
  const lines = text.split(/\r?\n|\r/);
  const points: number[][] = [];
  let eye: [number, number, number] | undefined, gaze: [number, number, number] | undefined, body: string | undefined;
  const triple = (toks: string[], what: string, line: number): [number, number, number] | string => {
    if (toks.length !== 3) return `${what} needs 3 coordinates x y z, this one has ${toks.length}`;
    const v = toks.map((t) => (NUMBER.test(t) ? Number(t) : NaN));
    const bad = v.findIndex((x) => !Number.isFinite(x));
    if (bad >= 0) return `${what}: "${toks[bad].slice(0, 20)}" is not a number`;
    void line;
    return [v[0], v[1], v[2]];
  };
  for (let i = 0; i < lines.length; i++) {
    const line = i + 1;
    const hash = lines[i].indexOf('#');
    const content = (hash >= 0 ? lines[i].slice(0, hash) : lines[i]).trim();
    if (!content) continue;
    const toks = content.split(/[\s,]+/).filter(Boolean);
    if (toks.length === 0) continue; // a line of commas only
    const kw = toks[0].toLowerCase();
    if (kw === 'eye' || kw === 'gaze') {
      if ((kw === 'eye' ? eye : gaze) !== undefined) return { ok: false, line, error: `a second "${kw}" line` };
      const r = triple(toks.slice(1), kw, line);
      if (typeof r === 'string') return { ok: false, line, error: r };
      if (kw === 'eye') eye = r; else gaze = r;
    } else if (kw === 'v' || NUMBER.test(toks[0])) {
      const r = triple(kw === 'v' ? toks.slice(1) : toks, 'a point', line);
      if (typeof r === 'string') return { ok: false, line, error: r };
      points.push(r);
    } else if (kw === 'body' && allowBody) {
      if (body !== undefined) return { ok: false, line, error: 'a second "body" line' };
      if (toks.length !== 2) return { ok: false, line, error: '"body" needs one name, e.g. body cube' };
      body = toks[1];
    } else {
      const shown = toks[0].slice(0, 20);
      return { ok: false, line, error: `unknown statement "${shown}" (expected eye, gaze, v, x y z${allowBody ? ', body' : ''} or a # comment)` };
    }
  }
  return { ok: true, points, eye, gaze, body };
}

/** Points (v lines and bare x y z lines), and the eye and gaze if the text has them. */
export function parsePointList(text: string): PointListResult {
  return parse(text, false);
}

/** A lab 5 scene: eye and gaze required, and a polygon (v lines) and/or a `body NAME`. */
export function parseScene(text: string): SceneResult {
  const r = parse(text, true);
  if (!r.ok) return r;
  const last = Math.max(1, text.split(/\r?\n|\r/).length);
  if (!r.eye) return { ok: false, line: last, error: 'the scene has no "eye x y z" line' };
  if (!r.gaze) return { ok: false, line: last, error: 'the scene has no "gaze x y z" line' };
  if (r.points.length === 0 && r.body === undefined) return { ok: false, line: last, error: 'the scene has neither polygon vertices (v x y z) nor a "body NAME" line' };
  return { ok: true, eye: r.eye, gaze: r.gaze, points: r.points, body: r.body };
}

/** The bundled default scene of assignment 5.3: O = (1 1 3), G = origin, a square in z = 0. */
export const DEFAULT_SCENE = `# Lab 5 scene: eye, gaze and the vertices of a polygon (assignment 5.3)
eye 1 1 3
gaze 0 0 0
v -0.5 -0.5 0
v 0.5 -0.5 0
v 0.5 0.5 0
v -0.5 0.5 0
`;
