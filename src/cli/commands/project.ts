// icg project (lab 5): T = T1..T5 and P for the eye and the gaze, and the points (--points, a body
// by NAME or OBJ FILE, or a scene file) projected onto the plane by formula 5.9, before the pixel
// viewport; points at or behind the eye are null.
import { parseObj } from '../../formats/obj.ts';
import { createBody, normalizeBody } from '../../geometry/body.ts';
import { parseScene, looksLikeScene } from '../../formats/scene.ts';
import { isBodyName, BODY_NAMES } from '../../geometry/bodies.ts';
import { loadBundledBody } from '../../formats/obj-build.ts';
import { yUpToZUp } from '../../geometry/up-axis.ts';
import { viewTransform, perspective, matrixRows } from '../../view/transform.ts';
import { projectScenePoints, notProjected, toEyeAt } from '../../view/project.ts';
import { viewStages } from '../../view/stages.ts';
import { parseArgs, tuple, pointList, toJson, InputError, UsageError } from '../args.ts';
import { shownName } from '../io.ts';
import { readTextFile, upFlag } from '../shared.ts';
import type { Command } from '../command.ts';

/** x to `digits` significant digits; 0 when it is rounding noise next to `scale` (|x| ≤ 1e-12 · scale; scale 0: exact). */
function readable(x: number, scale: number, digits = 8): string {
  if (Math.abs(x) <= 1e-12 * scale) return '0';
  return String(Number(x.toPrecision(digits)) + 0);
}

/** Points per stage in the plain --steps output (--json lists them all). */
const STEPS_TABLE_POINTS = 20;

export const projectCommand: Command = {
  name: 'project',
  usage:
    'project --eye x,y,z --gaze x,y,z (--points "x,y,z x,y,z ..." | FILE|NAME) [--normalize] [--up y|z] [--steps] [--json]   T, P, H and 5.9; --steps: the points after T1, T1 T2, …, T, then projected (FILE: a regular file up to 128 MB; --up y: a body read y-up, turned to z-up, default z)',
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['eye', 'gaze', 'points', 'up'], ['json', 'normalize', 'steps']);
    const pts = flags.get('points');
    if (positionals.length > 1) throw new UsageError(`project takes at most one FILE or NAME, got ${positionals.length}`);
    if (typeof pts === 'string' && positionals.length) throw new UsageError('give either --points or a FILE/NAME, not both');
    if (typeof pts !== 'string' && !positionals.length) throw new UsageError('project needs --points or a FILE or NAME');
    const e = flags.get('eye'),
      g = flags.get('gaze');
    let eye = typeof e === 'string' ? tuple(e, 3, '--eye') : null;
    let gaze = typeof g === 'string' ? tuple(g, 3, '--gaze') : null;
    const up = upFlag(flags.get('up'));
    let points: number[][];
    if (typeof pts === 'string') {
      points = pointList(pts, 3, '--points');
      if (!points.length) throw new InputError('--points: no points given');
    } else {
      const src = await readSource(positionals[0], io);
      eye ??= src.eye;
      gaze ??= src.gaze;
      points = sourcePoints(src, up, flags.has('normalize'));
    }
    if (!eye) throw new UsageError('--eye x,y,z is required');
    if (!gaze) throw new UsageError('--gaze x,y,z is required');
    const v = checkedView(eye, gaze);
    const raw = projectScenePoints(points, v.T, v.H, eye);
    const far = raw.findIndex((q) => q !== null && !(Number.isFinite(q[0]) && Number.isFinite(q[1])));
    if (far >= 0) throw new InputError(`point ${far + 1} (${points[far].join(', ')}) is too large to project: formula 5.9 overflows`);
    // the JSON carries the doubles as they are (JSON.stringify writes the shortest text that reads
    // back to the same double); the plain output rounds for reading (formatNumber)
    const projected = raw.map((q) => (q ? [q[0] + 0, q[1] + 0] : null));
    const T = matrixRows(v.T).map((r) => r.map((x) => x + 0)),
      P = matrixRows(perspective(v.H)).map((r) => r.map((x) => x + 0));
    const plain = plainParts(points, v, eye);
    let text: string;
    if (flags.has('steps')) text = stepsOutput(points, v, P, projected, plain, flags.has('json'));
    else if (flags.has('json')) text = toJson({ T, P, H: v.H, projected });
    else
      text = [
        ...plain.mat('T', T),
        ...plain.mat('P', P),
        `H = ${readable(v.H, 0, 10)}`,
        'projected (x_p, y_p):',
        ...projected.map((q, i) => plain.row(q, i, true)),
      ].join('\n');
    io.out(text);
  },
};

/** The points of a bundled body, an OBJ file or a scene file (with the scene's eye and gaze, if it has them). */
async function readSource(arg: string, io: Parameters<Command['run']>[1]) {
  let eye: number[] | null = null,
    gaze: number[] | null = null;
  if (isBodyName(arg)) return { vertices: (await loadBundledBody(arg)).vertices, isBody: true, eye, gaze };
  const text = await readTextFile(arg, io).catch((err: unknown) => {
    if (err instanceof InputError && /no such file/.test(err.message))
      throw new InputError(`${err.message} (and not a bundled body: ${BODY_NAMES.join(', ')})`);
    throw err;
  });
  if (!looksLikeScene(text)) {
    const r = parseObj(text);
    if (!r.ok) throw new InputError(`${shownName(arg)}:${r.line}: ${r.error}`);
    return { vertices: r.mesh.vertices, isBody: true, eye, gaze };
  }
  const s = parseScene(text);
  if (!s.ok) throw new InputError(`${shownName(arg)}:${s.line}: ${s.error}`);
  eye = s.eye ?? null;
  gaze = s.gaze ?? null;
  if (s.body !== undefined && !isBodyName(s.body))
    throw new InputError(`${shownName(arg)}: unknown body "${shownName(s.body).slice(0, 20)}"`);
  // a body's vertices are turned by --up; a scene's polygon is not
  const vertices = s.points.length
    ? Float64Array.from(s.points.flat())
    : (await loadBundledBody(s.body as (typeof BODY_NAMES)[number])).vertices;
  return { vertices, isBody: !s.points.length, eye, gaze };
}

/** The source's points, turned to z-up when read y-up (a body's; a scene's polygon is not) and normalized on request. */
function sourcePoints(src: { vertices: Float64Array; isBody: boolean }, up: string, normalize: boolean): number[][] {
  let vertices = src.vertices;
  if (src.isBody && up === 'y') vertices = yUpToZUp(vertices);
  if (normalize) vertices = normalizeBody(createBody({ vertices, faces: new Uint32Array(0) })).vertices;
  const points: number[][] = [];
  for (let i = 0; i < vertices.length; i += 3) points.push([vertices[i], vertices[i + 1], vertices[i + 2]]);
  return points;
}

/** T and H for the eye and the gaze, refused when they overflow (no NaN or Infinity is printed, plain or JSON). */
function checkedView(eye: number[], gaze: number[]) {
  const v = viewTransform(eye, gaze);
  if (!v.ok) throw new InputError(v.error);
  if (!Number.isFinite(v.H) || !Array.from(v.T).every(Number.isFinite))
    throw new InputError(
      'the coordinates of --eye / --gaze are too large to compute T and H (formulas 5.2–5.8 overflow); keep them within about ±1e150',
    );
  return v;
}

type View = ReturnType<typeof checkedView>;

/**
 * The plain output's point rows and matrices: 8 digits, and rounding noise shown as 0 relative to
 * the size of what it is next to (not to 1: at the 1e-100 scale every value is below 1e-12).
 */
function plainParts(points: number[][], v: View, at: number[]) {
  const size = (p: ArrayLike<number>) => Math.max(Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]));
  const eyeSize = size(at);
  const o = [0, 0, 0];
  const row = (q: readonly number[] | null, i: number, projectedRow: boolean) => {
    toEyeAt(o, v.T, at, points[i][0], points[i][1], points[i][2]);
    // x_p carries the rounding of x_o (≈ |P − O|) times H / z_o; a stage's point that of P and O
    const scale = projectedRow ? (v.H * Math.hypot(o[0], o[1], o[2])) / o[2] : Math.max(eyeSize, size(points[i]));
    return `  ${String(i + 1).padStart(6)}: ${q ? q.map((x) => readable(x, scale)).join(' ') : (notProjected(o) ?? 'behind the eye')}`;
  };
  // T (a product: noise) relative to 1 in its rotation and to |O| in its translation; the others exact
  const mat = (name: string, m: number[][]) => [
    `${name} =`,
    ...m.map(
      (r, i) => '  [' + r.map((x) => (name === 'T' ? readable(x, i < 3 ? 1 : eyeSize) : readable(x, 0)).padStart(12)).join(' ') + ' ]',
    ),
  ];
  return { row, mat };
}

/** --steps: each stage the previous times its matrix; the last is the eye coordinates, then P's (5.9). */
function stepsOutput(
  points: number[][],
  v: View,
  P: number[][],
  projected: (number[] | null)[],
  plain: ReturnType<typeof plainParts>,
  json: boolean,
): string {
  const stages = [
    ...viewStages(points, v).map((s) => ({
      name: s.name,
      matrix: matrixRows(s.matrix).map((r) => r.map((x) => x + 0)),
      points: s.points,
    })),
    { name: 'P', matrix: P, points: projected },
  ];
  if (json) return toJson({ stages });
  const shown = Math.min(points.length, STEPS_TABLE_POINTS);
  const lines = [`H = ${readable(v.H, 0, 10)}; ${points.length} points, the first ${shown} listed (--json lists them all)`];
  for (const s of stages) {
    lines.push(
      '',
      ...plain.mat(s.name, s.matrix),
      s.name === 'P' ? 'projected (x_p, y_p):' : `after ${s.name === 'T1' ? 'T1' : 'T1 … ' + s.name}:`,
    );
    for (let i = 0; i < shown; i++) lines.push(plain.row(s.points[i], i, s.name === 'P'));
  }
  return lines.join('\n');
}
