// icg fractal mandelbrot|julia --center RE,IM --width W (lab 8 past float64): the view's centre and
// width as decimal strings of any length, with exponent. Pixel (x0, y0), y0 from the bottom row, is
// u = RE − W/2 + x0·W/x_max, v = IM − H/2 + y0·H/y_max, H = W·y_max/x_max (src/fractal/deep/view.ts).
// While float64 is exact for the view the float kernel renders it (the same area through formula
// (1)); below, every pixel is iterated by perturbation from one BigInt reference orbit. Either way
// the counts are the procedure's (8.3), laid out as `--u/--v` lays them: row-major, top row first.
// fractal.ts hands the command over here when --center or --width is given.
import {
  deepViewProblem,
  isDeep,
  toFloatView,
  deepReference,
  deepBits,
  formatDecimal,
  parseDecimal,
  type DeepView,
} from '../fractal/deep/index.ts';
import { quoteValue } from '../fractal/deep/decimal.ts';
import { deepWorkProblem } from '../fractal/deep/work.ts';
import { renderOnThreads, workerLostNote } from './fractal-workers.ts';
import { progressLines, type ProgressTiming } from './fractal-progress.ts';
import { fractalOutputFlags, writeFractalOutput } from './fractal-output.ts';
import { example, type FractalKind } from '../fractal/index.ts';
import { num, size, InputError, UsageError } from './args.ts';
import type { Io } from './io.ts';

/** The flags that make a view deep-capable (decimal centre and width). */
const DEEP_FLAGS = ['center', 'width'] as const;

export function wantsDeep(flags: Map<string, string | true>): boolean {
  return DEEP_FLAGS.some((f) => flags.has(f));
}

export interface DeepCliLimits {
  maxSide: number;
  /** pixels × m at most. */
  maxWork: number;
}

/** "RE,IM" as two decimal strings (checked by the deep view's parser). */
function pair(text: string, what: string): [string, string] {
  const parts = text.split(',');
  if (parts.length !== 2 || parts.some((p) => p.trim() === ''))
    throw new InputError(`${what} must be two decimal numbers separated by a comma (RE,IM), not "${quoteValue(text)}"`);
  return [parts[0].trim(), parts[1].trim()];
}

/** The deep view the flags describe (defaults: the assignment's example's centre, width, eps, m, c, 600 × 600). */
function deepViewFromFlags(kind: FractalKind, flags: Map<string, string | true>, limits: DeepCliLimits): DeepView {
  const str = (name: string) => {
    const f = flags.get(name);
    if (f === true) throw new UsageError(`--${name} needs a value`);
    return f;
  };
  for (const f of ['u', 'v'])
    if (flags.has(f)) throw new UsageError(`--${f} is for float views; give the area either as --center and --width or as --u and --v`);
  const ex = example(kind);
  const v: DeepView = {
    kind,
    centerRe: String((ex.uMin + ex.uMax) / 2),
    centerIm: String((ex.vMin + ex.vMax) / 2),
    width: String(ex.uMax - ex.uMin),
    pixelsX: ex.width,
    pixelsY: ex.height,
    eps: ex.eps,
    m: ex.m,
    ...(kind === 'julia' ? { cRe: String(ex.cRe), cIm: String(ex.cIm) } : {}),
  };
  const center = str('center'),
    width = str('width'),
    eps = str('eps'),
    max = str('max'),
    c = str('c'),
    sz = str('size');
  if (center !== undefined) [v.centerRe, v.centerIm] = pair(center, '--center');
  if (width !== undefined) v.width = width.trim();
  if (eps !== undefined) v.eps = num(eps, '--eps');
  if (max !== undefined) {
    v.m = num(max, '--max');
    if (!Number.isInteger(v.m) || v.m < 1) throw new InputError(`--max (m) must be a whole number ≥ 1, not ${max}`);
  }
  if (c !== undefined) {
    if (kind !== 'julia') throw new InputError('--c is the Julia set’s c; the Mandelbrot set takes c from each pixel');
    [v.cRe, v.cIm] = pair(c, '--c');
  }
  if (sz !== undefined) [v.pixelsX, v.pixelsY] = size(sz, limits.maxSide);
  if (flags.has('no-bla') || /^(0|off|no|false)$/i.test(process.env.ICG_BLA ?? '')) v.bla = false;
  const problem = deepViewProblem(v, { maxSide: limits.maxSide, maxPixels: limits.maxSide * limits.maxSide });
  if (problem) throw new InputError(problem.replace(/^the width\b/, '--width').replace(/^the centre’s/, '--center:'));
  // pixels × m at worst, and past float64 the reference orbit: m steps of BigInt products at the view's bits
  if (isDeep(v)) {
    const work = deepWorkProblem(v, limits.maxWork);
    if (work) throw new InputError(work);
  } else if (v.pixelsX * v.pixelsY * v.m > limits.maxWork)
    throw new InputError(
      `${v.pixelsX}×${v.pixelsY} pixels at m = ${v.m} is too much work: pixels × m must be ≤ ${limits.maxWork.toExponential()} (m up to ${Math.floor(limits.maxWork / (v.pixelsX * v.pixelsY))} at this size)`,
    );
  return v;
}

/**
 * Counts of a deep-capable view, on every core: the float kernel while float64 is exact,
 * perturbation from one reference orbit (computed on the main thread, sent once to each worker) below.
 * Long work says how far it is on stderr (`timing`: when and how often).
 */
export async function renderDeepCapable(
  v: DeepView,
  io?: Io,
  timing?: Partial<ProgressTiming>,
): Promise<{ counts: Uint32Array; deep: boolean; bits: number; referenceLength: number; skipped: number }> {
  const flat = toFloatView(v);
  const onWorkerLost = (e: Error) => io?.err(workerLostNote(e));
  const progress = io ? progressLines(io, timing) : () => {};
  const onProgress = (done: number, total: number) => progress(() => `rendering: ${done} of ${total} tiles`);
  if (!isDeep(v))
    return { counts: await renderOnThreads(flat, { onWorkerLost, onProgress }), deep: false, bits: 52, referenceLength: 0, skipped: 0 };
  const ref = deepReference(v, (n, m) => progress(() => `reference orbit: ${n} of up to ${m} steps at ${deepBits(v)} bits`));
  const deepStats = { iterations: 0, skipped: 0 };
  const counts = await renderOnThreads(flat, { deep: { view: v, ref }, onWorkerLost, onProgress, deepStats });
  const skipped = deepStats.iterations > 0 ? deepStats.skipped / deepStats.iterations : 0;
  return { counts, deep: true, bits: ref.bits, referenceLength: ref.length, skipped };
}

/** The --center/--width form of icg fractal (flags already parsed by fractal.ts). */
export async function runDeepFractal(kind: FractalKind, flags: Map<string, string | true>, io: Io, limits: DeepCliLimits): Promise<void> {
  const v = deepViewFromFlags(kind, flags, limits);
  const output = await fractalOutputFlags(flags, io); // before any work
  const r = await renderDeepCapable(v, io);
  const short = (s: string) => formatDecimal(parseDecimal(s), 20);
  const skipped = Math.round(r.skipped * 1e4) / 1e4;
  const extra = r.deep ? { skipped } : {};
  await writeFractalOutput(io, output, { width: v.pixelsX, height: v.pixelsY, m: v.m }, r.counts, extra, [
    `${kind} ${v.pixelsX}×${v.pixelsY}, eps = ${v.eps}, m = ${v.m}, centre ${short(v.centerRe)}, ${short(v.centerIm)}, width ${formatDecimal(parseDecimal(v.width), 6)}` +
      (kind === 'julia' ? `, c = ${short(v.cRe!)}, ${short(v.cIm!)}` : ''),
    r.deep
      ? `perturbation from a reference orbit of ${r.referenceLength} points at ${r.bits} bits (below float64), ` +
        (v.bla === false
          ? 'every step iterated (--no-bla)'
          : `${(r.skipped * 100).toFixed(1)} % of the iterations jumped by linear approximation`)
      : 'float64 kernel (the view is within float64)',
  ]);
}
