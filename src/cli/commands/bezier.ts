// icg bezier (lab 6): points of a Bezier curve for t = 0, step, …, 1 by one of the three methods.
import { BEZIER_METHODS, DEFAULT_STEP, MIN_STEP, bezierCurve, stepProblem, tValues, type BezierMethod } from '../../geometry/bezier.ts';
import { parsePointList, MAX_SCENE_CHARS } from '../../formats/scene.ts';
import { casteljauLevels } from '../../geometry/casteljau.ts';
import { readTextFile, shownName, type Io } from '../io.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, num, pointList, toJson, InputError, UsageError } from '../args.ts';
import type { Command } from '../command.ts';

/** Most control points (the page's limit). */
const MAX_CONTROL_POINTS = 100;
/** Work budget: control points² × intervals of t (de Casteljau is O(n²) per point: about 1 s at the budget). */
const MAX_BEZIER_WORK = 1e8;

/** Levels the plain --casteljau-at output lists before the last one (--json lists them all). */
const CASTELJAU_TABLE_LEVELS = 8;

type Flags = ReturnType<typeof parseArgs>['flags'];

/** The control points of --points or --file (2 to MAX_CONTROL_POINTS of them). */
async function controlPoints(flags: Flags, io: Io): Promise<number[][]> {
  const text = flags.get('points'),
    file = flags.get('file');
  if (typeof text === 'string' && typeof file === 'string') throw new UsageError('give --points or --file, not both');
  let points: number[][];
  let what = '--points';
  if (typeof file === 'string') {
    // The point-list format: one control point a line, `x y z` or `v x y z`, # comments.
    const r = parsePointList(await readTextFile(io, file, MAX_SCENE_CHARS));
    if (!r.ok) throw new InputError(`${shownName(file)}:${r.line}: ${r.error}`);
    points = r.points;
    what = shownName(file);
  } else if (typeof text === 'string') points = pointList(text, 3, '--points', true);
  else throw new UsageError('--points or --file is required');
  if (points.length < 2) throw new InputError(`${what}: a Bezier curve needs at least two control points, got ${points.length}`);
  if (points.length > MAX_CONTROL_POINTS)
    throw new InputError(`${what}: at most ${MAX_CONTROL_POINTS} control points, got ${points.length}`);
  return points;
}

/** --casteljau-at T: every level of de Casteljau's construction at t = T, as a table or --json. */
function casteljauTable(points: number[][], at: string, flags: Flags, io: Io): void {
  if (flags.has('step') || flags.has('method')) throw new UsageError('--casteljau-at takes one t: --step and --method do not apply');
  const t = num(at, '--casteljau-at');
  if (!(t >= 0 && t <= 1)) throw new InputError(`--casteljau-at: t must be in [0, 1], not ${at}`);
  const levels = casteljauLevels(points, t);
  if (flags.has('json')) {
    io.out(toJson({ t, levels }));
    return;
  }
  const lines = [
    `# de Casteljau at t = ${formatNumber(t, 10)}: level j has ${points.length} − j points (1 − t)·P_i + t·P_i+1 of level j − 1; the last is p(t)`,
  ];
  const shown = Math.min(levels.length, CASTELJAU_TABLE_LEVELS);
  for (let j = 0; j < shown; j++) lines.push(`level ${j}: ` + levels[j].map((p) => p.map((v) => formatNumber(v, 8)).join(',')).join('  '));
  if (levels.length > shown) {
    lines.push(`… ${levels.length - shown - 1} more levels (--json lists them all)`);
    lines.push(`level ${levels.length - 1}: ` + levels[levels.length - 1][0].map((v) => formatNumber(v, 8)).join(','));
  }
  io.out(lines.join('\n'));
}

export const bezierCommand: Command = {
  name: 'bezier',
  usage: `bezier (--points "x,y,z x,y,z ..." | --file FILE) [--step 0.01] [--method bernstein|weights|casteljau] [--casteljau-at T] [--json]   --casteljau-at: every level of de Casteljau's construction at t = T in [0, 1]; at most ${MAX_CONTROL_POINTS} control points, step ≥ ${MIN_STEP}, control points² × intervals ≤ 1e8, FILE up to 4 MB`,
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['points', 'file', 'step', 'method', 'casteljau-at']);
    if (positionals.length) throw new UsageError(`bezier takes no positional arguments, got "${positionals[0]}"`);
    const points = await controlPoints(flags, io);
    const at = flags.get('casteljau-at');
    if (typeof at === 'string') return casteljauTable(points, at, flags, io);
    const stepFlag = flags.get('step');
    const step = typeof stepFlag === 'string' ? num(stepFlag, '--step') : DEFAULT_STEP;
    const problem = stepProblem(step);
    if (problem) throw new InputError(`--step: ${problem}`);
    const n = points.length,
      intervals = tValues(step).length - 1;
    if (n * n * intervals > MAX_BEZIER_WORK) {
      const minStep = Number(((n * n) / MAX_BEZIER_WORK).toPrecision(2));
      throw new InputError(
        `--step ${typeof stepFlag === 'string' ? stepFlag : step} with ${n} control points is too much work: control points² × intervals of t must be ≤ 1e8; give --step of at least ${minStep}`,
      );
    }
    const methodFlag = flags.get('method') ?? 'bernstein';
    if (!BEZIER_METHODS.includes(methodFlag as BezierMethod))
      throw new InputError(`--method must be one of ${BEZIER_METHODS.join(', ')}, not "${String(methodFlag)}"`);
    const curve = bezierCurve(points, step, methodFlag as BezierMethod);
    if (flags.has('json')) {
      io.out(toJson({ curve }));
      return;
    }
    const t = tValues(step);
    const lines = [`# ${curve.length} points of the degree-${points.length - 1} Bezier curve (${methodFlag}); columns: t x y z`];
    for (let k = 0; k < curve.length; k++) lines.push([t[k], ...curve[k]].map((v) => formatNumber(v, 10)).join(' '));
    io.out(lines.join('\n'));
  },
};
