// icg bezier (lab 6): points of a Bezier curve for t = 0, step, …, 1 by one of the three methods.
import { BEZIER_METHODS, DEFAULT_STEP, bezierCurve, stepProblem, tValues, type BezierMethod } from '../../geometry/bezier.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, num, pointList, toJson, InputError, UsageError } from '../args.ts';
import type { Command } from './index.ts';

export const bezierCommand: Command = {
  name: 'bezier',
  usage: 'bezier --points "x,y,z x,y,z ..." [--step 0.01] [--method bernstein|weights|casteljau] [--json]',
  run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['points', 'step', 'method']);
    if (positionals.length) throw new UsageError(`bezier takes no positional arguments, got "${positionals[0]}"`);
    const text = flags.get('points');
    if (typeof text !== 'string') throw new UsageError('--points is required');
    const points = pointList(text, 3, '--points', true);
    if (points.length < 2) throw new InputError(`--points: a Bezier curve needs at least two control points, got ${points.length}`);
    const stepFlag = flags.get('step');
    const step = typeof stepFlag === 'string' ? num(stepFlag, '--step') : DEFAULT_STEP;
    const problem = stepProblem(step);
    if (problem) throw new InputError(`--step: ${problem}`);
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
