// icg fractal orbit (lab 8): the orbit behind one k of the procedure of 8.3, z_0 and
// every z it computes (k + 2 points, see src/fractal/orbit.ts). Mandelbrot: --c re,im (z_0 = 0);
// Julia: --julia re,im (its c) and --z0 re,im. `icg fractal orbit …` reaches it through one line
// at the top of fractal.ts.
import { LIMITS } from '../../fractal/view.ts';
import { escapeOrbit } from '../../fractal/orbit.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, num, tuple, toJson, InputError, UsageError } from '../args.ts';
import type { Io } from '../io.ts';

export const ORBIT_USAGE =
  'fractal orbit (--c re,im | --julia re,im --z0 re,im) [--eps 100] [--max 16] [--json]   z_0 … z_k+1 of the procedure of 8.3 for one point, and its k';

/** Rows the plain table lists before the last one (--json lists them all). */
const ORBIT_TABLE_ROWS = 40;

/**
 * A coordinate for JSON: numbers as they are; "Infinity" / "-Infinity" / "NaN" strings where z² + c
 * overflowed (possible only with a c or z_0 near 1e154 and beyond; the loop then stops at once, as r = ∞).
 */
const jsonNumber = (v: number): number | string => (Number.isFinite(v) ? v : String(v));

/** One of --c (Mandelbrot, z_0 = 0) and --julia with its --z0. */
function checkStart(c: string | undefined, julia: string | undefined, z0: string | undefined): void {
  if (c !== undefined && julia !== undefined) throw new UsageError('give --c re,im (Mandelbrot) or --julia re,im --z0 re,im, not both');
  if (c === undefined && julia === undefined)
    throw new UsageError('fractal orbit needs --c re,im (Mandelbrot) or --julia re,im --z0 re,im');
  if (c !== undefined && z0 !== undefined) throw new UsageError('--z0 is for --julia; the Mandelbrot set starts at z_0 = 0');
  if (julia !== undefined && z0 === undefined) throw new UsageError('--julia re,im needs the starting point --z0 re,im');
}

/** Runs `icg fractal orbit` (argv without "fractal orbit"). */
export function runFractalOrbit(argv: string[], io: Io): void {
  const { positionals, flags } = parseArgs(argv, ['c', 'julia', 'z0', 'eps', 'max']);
  if (positionals.length) throw new UsageError(`fractal orbit takes no positional arguments, got "${positionals[0]}"`);
  const str = (name: string): string | undefined => {
    const f = flags.get(name);
    if (f === true) throw new UsageError(`--${name} needs a value`);
    return f;
  };
  const c = str('c'),
    julia = str('julia'),
    z0 = str('z0'),
    epsText = str('eps'),
    maxText = str('max');
  checkStart(c, julia, z0);
  const [cRe, cIm] = tuple((c ?? julia)!, 2, c !== undefined ? '--c' : '--julia');
  const [zRe, zIm] = z0 !== undefined ? tuple(z0, 2, '--z0') : [0, 0];
  const eps = epsText !== undefined ? num(epsText, '--eps') : 100;
  if (!Number.isFinite(eps) || !(eps > 0)) throw new InputError(`--eps must be a number > 0, not ${epsText}`);
  const m = maxText !== undefined ? num(maxText, '--max') : 16;
  if (!Number.isInteger(m) || m < 1 || m > LIMITS.maxIterations)
    throw new InputError(`--max (m) must be a whole number from 1 to ${LIMITS.maxIterations}, not ${maxText}`);
  const { k, orbit } = escapeOrbit(cRe, cIm, zRe, zIm, eps, m);
  if (flags.has('json')) {
    io.out(toJson({ k, orbit: orbit.map(([re, im]) => [jsonNumber(re), jsonNumber(im)]) }));
    return;
  }
  // |z| as the procedure computes it, r = √(re² + im²): it overflows to ∞ above about 1.3e154
  const r = ([re, im]: [number, number]) => Math.sqrt(re * re + im * im);
  const escaped = !(r(orbit[orbit.length - 1]) < eps);
  const lines = [
    `${c !== undefined ? `Mandelbrot, c = ${cRe}, ${cIm}` : `Julia, c = ${cRe}, ${cIm}, z_0 = ${zRe}, ${zIm}`}; eps = ${eps}, m = ${m}`,
    `k = ${k}${k === m ? ' (= m: did not escape' + (escaped ? `; z_${m + 1}, computed before the test of k, is outside` : '') + ')' : `: |z_${k + 1}| ≥ eps`}; ${orbit.length} points z_0 … z_${orbit.length - 1}`,
    `${'j'.padStart(7)} ${'re z_j'.padStart(16)} ${'im z_j'.padStart(16)} ${'|z_j|'.padStart(16)}`,
  ];
  const row = (j: number) => {
    const [re, im] = orbit[j];
    return `${String(j).padStart(7)} ${formatNumber(re, 10).padStart(16)} ${formatNumber(im, 10).padStart(16)} ${formatNumber(r(orbit[j]), 10).padStart(16)}`;
  };
  const shown = Math.min(orbit.length - 1, ORBIT_TABLE_ROWS);
  for (let j = 0; j < shown; j++) lines.push(row(j));
  if (orbit.length - 1 > shown) lines.push(`      … ${orbit.length - 1 - shown} more (--json lists them all)`);
  lines.push(row(orbit.length - 1));
  io.out(lines.join('\n'));
}
