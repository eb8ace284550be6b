// icg fractal mandelbrot|julia (lab 8): the assignment's procedure over a view; counts as JSON or
// a PNG coloured by k (the fast kernel, which gives the same k as the procedure).
import { example, viewProblem, float64Exhausted, MIN_STEPS_PER_ULP, type FractalKind, type FractalView } from '../../fractal/index.ts';
import { renderOnThreads, workerLostNote } from '../fractal-workers.ts';
import { wantsDeep, runDeepFractal } from '../fractal-deep.ts';
import { runFractalOrbit, ORBIT_USAGE } from './fractal-orbit.ts';
import { fractalOutputFlags, writeFractalOutput } from '../fractal-output.ts';
import { progressLines } from '../fractal-progress.ts';
import { parseArgs, num, tuple, size, InputError, UsageError } from '../args.ts';
import type { Command } from '../command.ts';

/** Largest side of the CLI's image (the JSON of 4096² counts is already ~50 MB). */
const CLI_MAX_SIDE = 4096;
/** Work budget: pixels × m, the procedure's iterations at worst (every pixel in the set); a few seconds on two cores. */
const CLI_MAX_WORK = 5e9;

type Flags = ReturnType<typeof parseArgs>['flags'];

/** The assignment's example view of the set with --eps, --max, --u, --v, --c and --size applied. */
function viewFromFlags(kind: FractalKind, flags: Flags): FractalView {
  const v = example(kind);
  const str = (name: string) => {
    const f = flags.get(name);
    if (f === true) throw new UsageError(`--${name} needs a value`);
    return f;
  };
  const eps = str('eps'),
    max = str('max'),
    u = str('u'),
    w = str('v'),
    c = str('c'),
    sz = str('size');
  if (eps !== undefined) v.eps = num(eps, '--eps');
  if (max !== undefined) {
    v.m = num(max, '--max');
    if (!Number.isInteger(v.m) || v.m < 1) throw new InputError(`--max (m) must be a whole number ≥ 1, not ${max}`);
  }
  if (u !== undefined) [v.uMin, v.uMax] = tuple(u, 2, '--u');
  if (w !== undefined) [v.vMin, v.vMax] = tuple(w, 2, '--v');
  if (c !== undefined) {
    if (kind !== 'julia') throw new InputError('--c is the Julia set’s c; the Mandelbrot set takes c from each pixel');
    [v.cRe, v.cIm] = tuple(c, 2, '--c');
  }
  if (sz !== undefined) [v.width, v.height] = size(sz, CLI_MAX_SIDE);
  return v;
}

/** Throws an InputError when the view cannot be rendered here: its area, the work budget or float64's resolution. */
function checkWork(v: FractalView): void {
  if (!Number.isFinite(v.uMax - v.uMin) || !Number.isFinite(v.vMax - v.vMin))
    throw new InputError('the area is too large: u_max − u_min and v_max − v_min must be finite');
  const problem = viewProblem(v, { maxSide: CLI_MAX_SIDE, maxPixels: CLI_MAX_SIDE * CLI_MAX_SIDE });
  if (problem) throw new InputError(problem);
  if (v.width * v.height * v.m > CLI_MAX_WORK)
    throw new InputError(
      `${v.width}×${v.height} pixels at m = ${v.m} is too much work: pixels × m must be ≤ 5e9 (m up to ${Math.floor(CLI_MAX_WORK / (v.width * v.height))} at this size)`,
    );
  // The page's zoom limit: below this neighbouring pixels share a float64 point (blocks, not the set).
  if (float64Exhausted(v))
    throw new InputError(
      `the area is too small for float64: a pixel step below ${MIN_STEPS_PER_ULP} units in the last place (neighbouring pixels would share a point); widen --u / --v or lower --size, or give the view as --center re,im --width W (deep zoom)`,
    );
}

export const fractalCommand: Command = {
  name: 'fractal',
  usage: `fractal mandelbrot|julia [--eps 100] [--max 16] [--u min,max] [--v min,max] [--c re,im] [--size WxH] [--palette name] [--json] [--out FILE.png]   sides up to ${CLI_MAX_SIDE}, pixels × m ≤ 5e9 (deep views: plus the reference orbit), a pixel step of at least 16 units in the last place (float64); deep zoom past float64: --center re,im --width W instead of --u/--v, decimal strings of any length (--width 1e-50), --c re,im too, --no-bla (or ICG_BLA=off) iterates every step instead of jumping by linear approximation; or ${ORBIT_USAGE}`,
  async run(argv, io) {
    if (argv[0] === 'orbit') return runFractalOrbit(argv.slice(1), io); // src/cli/commands/fractal-orbit.ts
    const { positionals, flags } = parseArgs(
      argv,
      ['eps', 'max', 'u', 'v', 'c', 'size', 'out', 'palette', 'center', 'width'],
      ['json', 'no-bla'],
    );
    if (positionals.length !== 1)
      throw new UsageError(positionals.length ? `expected one set, got "${positionals.join(' ')}"` : 'name the set: mandelbrot or julia');
    const kind = positionals[0];
    if (kind !== 'mandelbrot' && kind !== 'julia') throw new InputError(`the set must be mandelbrot or julia, not "${kind}"`);
    if (wantsDeep(flags)) return runDeepFractal(kind, flags, io, { maxSide: CLI_MAX_SIDE, maxWork: CLI_MAX_WORK }); // src/cli/fractal-deep.ts
    const v = viewFromFlags(kind, flags);
    checkWork(v);
    const output = await fractalOutputFlags(flags, io); // before any work

    // the fast kernel on every core (worker_threads); row-major, top row first: the top row is v_max
    const progress = progressLines(io); // long work says how far it is on stderr
    const counts = await renderOnThreads(v, {
      onWorkerLost: (e) => io.err(workerLostNote(e)),
      onProgress: (done, total) => progress(() => `rendering: ${done} of ${total} tiles`),
    });
    const area = `${kind} ${v.width}×${v.height}, eps = ${v.eps}, m = ${v.m}, u ∈ (${v.uMin}, ${v.uMax}), v ∈ (${v.vMin}, ${v.vMax})`;
    const julia = kind === 'julia' ? `, c = ${v.cRe} ${v.cIm < 0 ? '−' : '+'} ${Math.abs(v.cIm)}i` : '';
    await writeFractalOutput(io, output, v, counts, {}, [area + julia]);
  },
};
