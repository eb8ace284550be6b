// The point-list and scene text format (labs 5 and 6). One statement per line:
//   eye x y z        the eye O
//   gaze x y z       the gaze G
//   v x y z          a point (a polygon vertex, a control point); `x y z` alone is the same
//   body NAME        (scenes only) a bundled body, e.g. `body cube`, drawn instead of / with the polygon
//   # ...            a comment, also after a statement; blank lines are ignored
// Numbers are separated by blanks or commas. Errors name the line. Never throws.
// Written by formatScene and formatPointFile with String(), which reads back to the same double,
// so save → open is exact.
// A scene may also be plain numbers, as assignment 5.3 reads its input: one `x y z` a line, the
// eye, the gaze, then the polygon's vertices, optionally after a first line with their number.

import { isDecimal, parseNumber } from './number.ts';

export type PointListResult =
  | { ok: true; points: number[][]; eye?: [number, number, number]; gaze?: [number, number, number]; body?: string }
  | { ok: false; line: number; error: string };

export type SceneResult =
  | { ok: true; eye: [number, number, number]; gaze: [number, number, number]; points: number[][]; body?: string }
  | { ok: false; line: number; error: string };

/**
 * Largest |coordinate| a scene or point list may give (as the CLI's --eye, --gaze, --points): far
 * beyond any view, and H, T and the projections of 5.9 stay finite with it.
 */
export const MAX_SCENE_COORD = 1e6;

/** Longest accepted text (characters). */
export const MAX_SCENE_CHARS = 4 * 1024 * 1024;

/** Three coordinates x y z, each a number within ±MAX_SCENE_COORD, or why not. */
function readTriple(toks: string[], what: string): [number, number, number] | string {
  if (toks.length !== 3) return `${what} needs 3 coordinates x y z, this one has ${toks.length}`;
  const v = toks.map((t) => parseNumber(t) ?? NaN);
  const bad = v.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) return `${what}: "${toks[bad].slice(0, 20)}" is not a number`;
  const far = v.findIndex((x) => Math.abs(x) > MAX_SCENE_COORD);
  if (far >= 0) return `${what}: ${toks[far].slice(0, 20)} is beyond ±1e6`;
  return [v[0], v[1], v[2]];
}

function parse(text: string, allowBody: boolean): PointListResult {
  if (typeof text !== 'string') return { ok: false, line: 0, error: 'not text' };
  if (text.length > MAX_SCENE_CHARS) return { ok: false, line: 0, error: `the file is too large (over ${MAX_SCENE_CHARS / 1048576} MB)` };
  const points: number[][] = [];
  let eye: [number, number, number] | undefined, gaze: [number, number, number] | undefined, body: string | undefined;
  for (const { line, toks } of contentLines(text)) {
    const kw = toks[0].toLowerCase();
    if (kw === 'eye' || kw === 'gaze') {
      if ((kw === 'eye' ? eye : gaze) !== undefined) return { ok: false, line, error: `a second "${kw}" line` };
      const r = readTriple(toks.slice(1), kw);
      if (typeof r === 'string') return { ok: false, line, error: r };
      if (kw === 'eye') eye = r;
      else gaze = r;
    } else if (kw === 'v' || isDecimal(toks[0])) {
      const r = readTriple(kw === 'v' ? toks.slice(1) : toks, 'a point');
      if (typeof r === 'string') return { ok: false, line, error: r };
      points.push(r);
    } else if (kw === 'body' && allowBody) {
      if (body !== undefined) return { ok: false, line, error: 'a second "body" line' };
      if (toks.length !== 2) return { ok: false, line, error: '"body" needs one name, e.g. body cube' };
      body = toks[1];
    } else {
      const shown = toks[0].slice(0, 20);
      return {
        ok: false,
        line,
        error: `unknown statement "${shown}" (expected eye, gaze, v, x y z${allowBody ? ', body' : ''} or a # comment)`,
      };
    }
  }
  return { ok: true, points, eye, gaze, body };
}

/** Points (v lines and bare x y z lines), and the eye and gaze if the text has them. */
export function parsePointList(text: string): PointListResult {
  return parse(text, false);
}

/** The two scene formats, for the messages. */
const SCENE_FORMATS =
  'a scene is either this app\'s format ("eye x y z", "gaze x y z", then "v x y z" lines and/or "body NAME") ' +
  'or plain numbers as 5.3 reads them (one "x y z" a line: the eye, the gaze, then the polygon\'s vertices, optionally after a line with their number)';

/** The content lines (comments and blanks removed) of a text, as tokens with their line numbers. */
function contentLines(text: string): { line: number; toks: string[] }[] {
  const out: { line: number; toks: string[] }[] = [];
  text.split(/\r?\n|\r/).forEach((raw, i) => {
    const hash = raw.indexOf('#');
    const toks = (hash >= 0 ? raw.slice(0, hash) : raw)
      .trim()
      .split(/[\s,]+/)
      .filter(Boolean);
    if (toks.length) out.push({ line: i + 1, toks });
  });
  return out;
}

/** A scene of plain numbers (assignment 5.3): [n], eye, gaze, then the vertices, x y z a line. */
function parsePlainScene(rows: { line: number; toks: string[] }[]): SceneResult {
  let i = 0,
    count: number | undefined;
  if (rows[0].toks.length === 1) {
    const t = rows[0].toks[0];
    if (!/^\d{1,7}$/.test(t))
      return {
        ok: false,
        line: rows[0].line,
        error: `a plain scene's first line is the eye "x y z" or the number of vertices, not "${t.slice(0, 20)}"`,
      };
    count = Number(t);
    i = 1;
  }
  const triple = (k: number, what: string): [number, number, number] | SceneResult => {
    const r = readTriple(rows[k].toks, what);
    return typeof r === 'string' ? { ok: false, line: rows[k].line, error: r } : r;
  };
  const lastLine = rows[rows.length - 1].line;
  if (i >= rows.length)
    return { ok: false, line: lastLine, error: `the plain scene has no eye x y z line after the number of vertices; ${SCENE_FORMATS}` };
  const eye = triple(i++, 'the eye');
  if (!Array.isArray(eye)) return eye;
  if (i >= rows.length) return { ok: false, line: lastLine, error: `the plain scene has the eye but no gaze x y z line; ${SCENE_FORMATS}` };
  const gaze = triple(i++, 'the gaze');
  if (!Array.isArray(gaze)) return gaze;
  const points: number[][] = [];
  for (; i < rows.length; i++) {
    const pt = triple(i, 'a vertex');
    if (!Array.isArray(pt)) return pt;
    points.push(pt);
  }
  if (points.length === 0)
    return { ok: false, line: lastLine, error: `the plain scene has the eye and the gaze but no polygon vertices; ${SCENE_FORMATS}` };
  if (count !== undefined && count !== points.length)
    return { ok: false, line: lastLine, error: `the first line says ${count} vertices, the file has ${points.length}` };
  return { ok: true, eye, gaze, points };
}

/** Whether a text is a scene rather than an OBJ: it has an eye or gaze line, or is plain numbers. */
export function looksLikeScene(text: string): boolean {
  if (/^\s*(eye|gaze)\s/m.test(text)) return true;
  if (text.length > MAX_SCENE_CHARS) return false;
  const rows = contentLines(text);
  return rows.length > 0 && rows.every((r) => isDecimal(r.toks[0]));
}

/**
 * A lab 5 scene: eye and gaze required, and a polygon (v lines) and/or a `body NAME`; or the same
 * as plain numbers (SCENE_FORMATS), recognised by every line starting with a number.
 */
export function parseScene(text: string): SceneResult {
  if (typeof text === 'string' && text.length <= MAX_SCENE_CHARS) {
    const rows = contentLines(text);
    if (rows.length && rows.every((r) => isDecimal(r.toks[0]))) return parsePlainScene(rows);
  }
  const r = parse(text, true);
  if (!r.ok) return r;
  const last = Math.max(1, text.split(/\r?\n|\r/).length);
  if (!r.eye) return { ok: false, line: last, error: `the scene has no "eye x y z" line; ${SCENE_FORMATS}` };
  if (!r.gaze) return { ok: false, line: last, error: `the scene has no "gaze x y z" line; ${SCENE_FORMATS}` };
  if (r.points.length === 0 && r.body === undefined)
    return { ok: false, line: last, error: 'the scene has neither polygon vertices (v x y z) nor a "body NAME" line' };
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

/** Most polygon vertices a scene may bring (the link keeps at most 1000 × 3 numbers). */
export const MAX_SCENE_POINTS = 1000;

const num = (x: number) => String(x + 0); // -0 → 0

export function formatScene(
  eye: readonly number[],
  gaze: readonly number[],
  points: readonly (readonly number[])[],
  body?: string,
  comment?: string,
): string {
  const lines = ['# ICG Lab, lab 5 scene (#/projection): eye, gaze, polygon vertices v x y z' + (body ? ', body' : '')];
  if (comment) lines.push(`# ${comment.replace(/[\r\n]+/g, ' ')}`);
  lines.push(`eye ${eye.map(num).join(' ')}`, `gaze ${gaze.map(num).join(' ')}`);
  for (const p of points) lines.push(`v ${p.map(num).join(' ')}`);
  if (body) lines.push(`body ${body}`);
  return lines.join('\n') + '\n';
}

/** The flat [x y z x y z …] of the page's polygon as points. */
export function pointsOf(flat: readonly number[]): number[][] {
  const out: number[][] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push([flat[i], flat[i + 1], flat[i + 2]]);
  return out;
}

/** The control points of lab 6 as a point-list file (`v x y z` a line; read back by parsePointList). */
export function formatPointFile(points: readonly (readonly number[])[]): string {
  return `# ICG Lab, lab 6 control points (#/bezier): v x y z, one a line, in order\n${points.map((q) => `v ${q.map(num).join(' ')}`).join('\n')}\n`;
}
