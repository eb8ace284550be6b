// Deep views of lab 8: the centre and width as exact decimal strings, so a view can be 1e-100 wide
// (float views stop near 1e-13). Pixel (x0, y0), y0 counted from the bottom row, is
//   u = RE − W/2 + x0·W/x_max,  v = IM − H/2 + y0·H/y_max,  H = W·y_max/x_max,
// which is formula (1) of 8 with u_min = RE − W/2, u_max = RE + W/2 (x_max the pixel count, as the
// float views use it). Counts are laid out as the float kernels lay them: row-major, top row first.
//
// The API, all DOM-free (page, workers and CLI):
//   deepViewProblem(view)          what is wrong with a view, or null
//   isDeep(view)                   float64 kernels are no longer exact here (use perturbation)
//   toFloatView(view)              the same view for the float kernels (when !isDeep)
//   deepReference(view)            the reference orbit (once per view; transferable to workers)
//   renderDeepTile(view, ref, tile, out)   counts of one tile
//   renderDeep(view)               counts of the whole view
//   pixelCenter(view, x0, y0)      the pixel's point as decimal strings (Julia's c at depth)
//   deepZoomAbout, deepPanBy, deepFromFloatView (explore.ts)   gestures in exact decimals
import { escapeThreshold, type Tile } from '../escape.ts';
import { MIN_STEPS_PER_ULP, type FractalKind, type FractalView } from '../view.ts';
import {
  DecimalError,
  parseDecimal,
  precisionBits,
  toFixed,
  log2Abs,
  decimalToNumber,
  formatRational,
  pow10,
  LOG2_10,
  type Decimal,
} from './decimal.ts';
import { DEEP_LIMITS, widthValueProblem, coordinateValueProblem } from './limits.ts';
import { normalizeFE, ldexp } from './floatexp.ts';
import { referenceOrbit, type DeepReference } from './reference.ts';
import { perturbTile, bla, EXTENDED_BELOW_EXP, type PreparedDeep } from './perturb.ts';

export interface DeepView {
  kind: FractalKind;
  /** The centre RE, IM as decimal strings of any length ("-0.7436438870371587047521915", "1.5e-3"). */
  centerRe: string;
  centerIm: string;
  /** The width W of the view (u_max − u_min) as a decimal string, exponent allowed ("3.2e-87"). */
  width: string;
  /** x_max, y_max: the pixel counts. */
  pixelsX: number;
  pixelsY: number;
  eps: number;
  m: number;
  /** Julia's c as decimal strings (ignored for Mandelbrot). */
  cRe?: string;
  cIm?: string;
  /** false: no jumps by bivariate linear approximation (the same counts, step by step); on unless false. */
  bla?: boolean;
}

export type { DeepReference } from './reference.ts';
export { DecimalError } from './decimal.ts';

interface Parsed {
  re: Decimal;
  im: Decimal;
  w: Decimal;
  cRe: Decimal;
  cIm: Decimal;
}

const ZERO: Decimal = { mant: 0n, exp: 0 };

function parse(v: DeepView): Parsed {
  const julia = v.kind === 'julia';
  return {
    re: parseDecimal(v.centerRe, 'the centre’s real part'),
    im: parseDecimal(v.centerIm, 'the centre’s imaginary part'),
    w: parseDecimal(v.width, 'the width'),
    cRe: julia ? parseDecimal(v.cRe ?? '', 'c’s real part') : ZERO,
    cIm: julia ? parseDecimal(v.cIm ?? '', 'c’s imaginary part') : ZERO,
  };
}

/** What is wrong with a deep view, in words, or null when it can be rendered. */
export function deepViewProblem(v: DeepView, limits: { maxSide: number; maxPixels: number } = DEEP_LIMITS): string | null {
  if (v.kind !== 'mandelbrot' && v.kind !== 'julia') return `the set must be mandelbrot or julia, not "${String(v.kind)}"`;
  let p: Parsed;
  try {
    p = parse(v);
  } catch (e) {
    if (e instanceof DecimalError) return e.message;
    throw e;
  }
  if (!(Number.isFinite(v.eps) && v.eps > 0)) return `eps must be a number > 0, not ${v.eps}`;
  if (!Number.isInteger(v.m) || v.m < 1 || v.m > DEEP_LIMITS.maxIterations)
    return `m must be a whole number from 1 to ${DEEP_LIMITS.maxIterations}, not ${v.m}`;
  for (const [name, s] of [
    ['x_max', v.pixelsX],
    ['y_max', v.pixelsY],
  ] as const)
    if (!Number.isInteger(s) || s < 1 || s > limits.maxSide) return `${name} must be a whole number from 1 to ${limits.maxSide}, not ${s}`;
  if (v.pixelsX * v.pixelsY > limits.maxPixels) return `${v.pixelsX}×${v.pixelsY} has more than ${limits.maxPixels} pixels`;
  const wrong = widthValueProblem(p.w, v.width);
  if (wrong) return wrong;
  for (const [name, d] of [
    ['the centre’s real part', p.re],
    ['the centre’s imaginary part', p.im],
    ['c’s real part', p.cRe],
    ['c’s imaginary part', p.cIm],
  ] as const) {
    const bad = coordinateValueProblem(d, name);
    if (bad) return bad;
  }
  return null;
}

function check(v: DeepView): Parsed {
  const problem = deepViewProblem(v);
  if (problem) throw new RangeError(problem);
  return parse(v);
}

/**
 * Fractional bits of the reference's fixed point for this view: −log2(pixel step) + 64. For Julia
 * with the centre z0 near 0 the pixels' first differences are about 2|z0|·step + step² (the square
 * of the offsets), which must be resolved too: −log2 of that instead, up to twice the bits. And at
 * least the digits the centre (and Julia's c) were given with, plus 64: the reference is the orbit
 * of that exact point, whose count can depend on every digit (a repelling point's orbit leaves it
 * after as many steps as it has digits), and the pixels' offsets are taken from it.
 */
export function deepBits(v: DeepView): number {
  const p = parse(v);
  return bitsOf(v, p);
}

/** Bits that hold a decimal's digits after the point (0 for an integer). */
const placesBits = (d: Decimal): number => (d.exp < 0 ? Math.ceil(-d.exp * LOG2_10) : 0);

function bitsOf(v: DeepView, p: Parsed): number {
  let bits = precisionBits(p.w, v.pixelsX);
  const julia = v.kind === 'julia';
  if (julia) {
    const step = log2Abs(p.w) - Math.log2(v.pixelsX);
    const z0 = Math.max(log2Abs(p.re), log2Abs(p.im)) + 1; // log2 of about 2|z0|
    bits += Math.ceil(Math.max(0, -Math.max(z0, step)));
  }
  const given = Math.max(placesBits(p.re), placesBits(p.im), julia ? Math.max(placesBits(p.cRe), placesBits(p.cIm)) : 0);
  return Math.max(bits, given + 64);
}

/**
 * Whether the float64 kernels are no longer exact for this view: the pixel step is below
 * MIN_STEPS_PER_ULP (16) units in the last place of the largest coordinate of the area (the test
 * float64Exhausted makes for float views), or the area does not fit doubles at all. For Julia also
 * when the first step loses the pixels: z1 = z0² + c differs from pixel to pixel by about
 * (2|z0| + step)·step, which must be 16 ulps of |z1| too (a view around z0 = 0 narrower than ~1e-8).
 */
export function isDeep(v: DeepView): boolean {
  const p = parse(v);
  const step = log2Abs(p.w) - Math.log2(v.pixelsX); // log2 of the pixel step
  const halfW = decimalToNumber(p.w) / 2,
    halfH = (halfW * v.pixelsY) / v.pixelsX;
  const re = Math.abs(decimalToNumber(p.re)),
    im = Math.abs(decimalToNumber(p.im));
  const mag = Math.max(re + halfW, im + halfH, 2 ** -1000);
  const ulp = Math.floor(Math.log2(mag)) - 52; // log2 of the spacing of doubles there
  const minSteps = Math.log2(MIN_STEPS_PER_ULP);
  if (!(step - ulp >= minSteps) || !(halfW > 0)) return true;
  if (v.kind !== 'julia') return false;
  const z0 = Math.max(re, im);
  const d1 = Math.log2(2 * z0 + 2 ** step) + step; // log2 of the differences of z1
  const c = Math.max(Math.abs(decimalToNumber(p.cRe)), Math.abs(decimalToNumber(p.cIm)));
  const z1 = Math.max(c, z0 * z0, 2 ** -1000);
  return !(d1 - (Math.floor(Math.log2(z1)) - 52) >= minSteps);
}

/** The same area as a float view (u_min = RE − W/2 …), for the float64 kernels while !isDeep(v). */
export function toFloatView(v: DeepView): FractalView {
  const p = check(v);
  const den = BigInt(2 * v.pixelsX);
  const edge = (c: Decimal, num: number) => rationalToNumber(offsetRational(c, p.w, num, den));
  return {
    kind: v.kind,
    eps: v.eps,
    m: v.m,
    uMin: edge(p.re, -v.pixelsX),
    uMax: edge(p.re, v.pixelsX),
    vMin: edge(p.im, -v.pixelsY),
    vMax: edge(p.im, v.pixelsY),
    width: v.pixelsX,
    height: v.pixelsY,
    cRe: decimalToNumber(p.cRe),
    cIm: decimalToNumber(p.cIm),
  };
}

/** c + W·num/den as an exact rational [numerator, denominator, power of ten]. */
function offsetRational(c: Decimal, w: Decimal, num: number, den: bigint): [bigint, bigint, number] {
  const e = Math.min(c.exp, w.exp);
  const n = c.mant * pow10(c.exp - e) * den + w.mant * pow10(w.exp - e) * BigInt(num);
  return [n, den, e];
}

/** The nearest double to a rational from offsetRational (through 30 more digits than it has). */
function rationalToNumber([n, d, e]: [bigint, bigint, number]): number {
  return Number(e >= 0 ? formatRational(n * pow10(e), d, 30) : formatRational(n, d * pow10(-e), -e + 30));
}

/**
 * The reference orbit of the view: from its centre, m steps or until it is well past the escape
 * radius (reference.ts); `progress(n, m)` every few hundred steps (long orbits at great depths).
 */
export function deepReference(v: DeepView, progress?: (n: number, m: number) => void): DeepReference {
  const p = check(v);
  const bits = bitsOf(v, p);
  const re = toFixed(p.re, bits),
    im = toFixed(p.im, bits);
  return v.kind === 'mandelbrot'
    ? referenceOrbit(0n, 0n, re, im, bits, v.m, v.eps, progress)
    : referenceOrbit(re, im, toFixed(p.cRe, bits), toFixed(p.cIm, bits), bits, v.m, v.eps, progress);
}

/** What the per-pixel loop needs (parsed once per tile call; cheap beside the tile). */
export function prepareDeep(v: DeepView): PreparedDeep {
  const p = check(v);
  // W as m · 2^e from its decimal: the mantissa from the leading digits, the exponent exactly
  const digits = p.w.mant.toString();
  const lead = digits.slice(0, 17);
  const e10 = p.w.exp + digits.length - lead.length; // W ≈ lead · 10^e10
  const l2 = log2Abs(p.w);
  const e2 = Math.floor(l2) - 1;
  // W / 2^e2 = lead · 10^e10 / 2^e2, computed in BigInt to stay exact before the one rounding
  const num = BigInt(lead) * (e10 >= 0 ? pow10(e10) : 1n) * (e2 < 0 ? 1n << BigInt(-e2) : 1n);
  const den = (e10 < 0 ? pow10(-e10) : 1n) * (e2 > 0 ? 1n << BigInt(e2) : 1n);
  const scaled = Number((num << 60n) / den) / 2 ** 60;
  const fe = normalizeFE(scaled, e2);
  return {
    mandel: v.kind === 'mandelbrot',
    T: escapeThreshold(v.eps),
    m: v.m,
    xMax: v.pixelsX,
    yMax: v.pixelsY,
    wM: fe.m,
    wE: fe.e,
    extended: fe.e < EXTENDED_BELOW_EXP || (v.kind === 'julia' && firstDeltaLog2(p, fe.e) < EXTENDED_BELOW_EXP),
    bla: v.bla !== false,
    dcMax: v.kind === 'mandelbrot' ? ldexp(fe.m * 0.5 * Math.hypot(1, v.pixelsY / v.pixelsX) * (1 + 2 ** -20), fe.e) : 0,
    eps: v.eps,
  };
}

/** log2 of a Julia pixel's first delta, about 2|z0|·W + W² (W = 2^wE): around z0 = 0 the square of the offsets. */
function firstDeltaLog2(p: Parsed, wE: number): number {
  const z0 = Math.max(log2Abs(p.re), log2Abs(p.im)) + 1;
  return Math.max(z0 + wE, 2 * wE);
}

/**
 * The counts of one tile (x0 ∈ [x, x + w), y0 ∈ [y, y + h), y0 from the bottom row) into `out`,
 * row-major, top row first (as renderTile); each the procedure's k (8.3) by perturbation from `ref`.
 * `step` > 1: one pixel per step × step block (the coarse preview); `smooth`: continuous escape values.
 */
export function renderDeepTile(
  v: DeepView,
  ref: DeepReference,
  tile: Tile,
  out = new Uint32Array(tile.w * tile.h),
  stats?: { skipped: number },
  step = 1,
  smooth: Float32Array | null = null,
): Uint32Array {
  perturbTile(prepareDeep(v), ref, tile, out, step, smooth);
  if (stats) stats.skipped += bla.skipped; // iterations jumped by BLA, not done one by one
  return out;
}

/** The counts of the whole view (row-major, top row first). */
export function renderDeep(
  v: DeepView,
  ref = deepReference(v),
  out = new Uint32Array(v.pixelsX * v.pixelsY),
  stats?: { skipped: number },
): Uint32Array {
  return renderDeepTile(v, ref, { x: 0, y: 0, w: v.pixelsX, h: v.pixelsY }, out, stats);
}

/**
 * The point of pixel (x0, y0) (y0 from the bottom row; fractional positions are taken to 1/1024 of
 * a pixel) as decimal strings, rounded 20 digits below the pixel step (exact when the decimal ends
 * there, e.g. for x_max = 1024 or 1000). Use it for Julia's c picked at depth.
 */
export function pixelCenter(v: DeepView, x0: number, y0: number): { re: string; im: string } {
  const p = check(v);
  const q = 1024;
  const den = BigInt(2 * v.pixelsX * q);
  const ax = Math.round(x0 * q),
    ay = Math.round(y0 * q);
  const stepLog10 = (log2Abs(p.w) - Math.log2(v.pixelsX)) / LOG2_10;
  const frac = Math.max(0, Math.ceil(-stepLog10) + 20);
  const str = ([n, d, e]: [bigint, bigint, number]) =>
    e >= 0 ? formatRational(n * pow10(e), d, frac) : formatRational(n, d * pow10(-e), frac);
  return {
    re: str(offsetRational(p.re, p.w, 2 * ax - v.pixelsX * q, den)),
    im: str(offsetRational(p.im, p.w, 2 * ay - v.pixelsY * q, den)),
  };
}
