// Exploring a deep view (the page's zoom and pan gestures) in exact decimal arithmetic: the centre
// keeps as many digits as the zoom needs (20 digits below the new pixel step), the width keeps 17
// significant digits. Window positions are continuous pixels (x to the right, y up from the bottom
// row, as planePoint of view.ts), taken to 1/1024 of a pixel.
import type { FractalView } from '../view.ts';
import { parseDecimal, formatDecimal, formatRational, divRound, log2Abs, pow10, LOG2_10, type Decimal } from './decimal.ts';
import type { DeepView } from './view.ts';

const Q = 1024;
/** Significant digits kept of the width. */
const WIDTH_DIGITS = 17;

/** c + W · num / den, rounded to `frac` digits after the point, as a decimal string. */
function shifted(c: Decimal, w: Decimal, num: bigint, den: bigint, frac: number): string {
  const e = Math.min(c.exp, w.exp);
  return rational(c.mant * pow10(c.exp - e) * den + w.mant * pow10(w.exp - e) * num, e, den, frac);
}

/** n·10^e / den, rounded to `frac` digits after the point, as a decimal string. */
function rational(n: bigint, e: number, den: bigint, frac: number): string {
  return e >= 0 ? formatRational(n * pow10(e), den, frac) : formatRational(n, den * pow10(-e), frac);
}

/** Digits after the point the centre keeps for a view of width w: 20 below the pixel step. */
function fracDigits(w: Decimal, pixels: number): number {
  return Math.max(0, Math.ceil(-(log2Abs(w) - Math.log2(pixels)) / LOG2_10) + 20);
}

/** A window position in 1/Q pixels. */
const q = (f: number): bigint => BigInt(Math.round(f * Q));

/** The view scaled by `factor` (< 1 zooms in) about the window point (fx, fy), which stays put. */
export function deepZoomAbout(v: DeepView, fx: number, fy: number, factor: number): DeepView {
  if (!(factor > 0) || !Number.isFinite(factor)) throw new RangeError(`the zoom factor must be > 0, not ${factor}`);
  const w = parseDecimal(v.width, 'the width');
  const f = parseDecimal(String(factor));
  const w2 = parseDecimal(formatDecimal({ mant: w.mant * f.mant, exp: w.exp + f.exp }, WIDTH_DIGITS));
  // centre' = centre + W·g·(1 − f), g = (2fx − x_max) / (2 x_max); 1 − f = (10^-fe − fm) · 10^fe
  const fe = Math.min(0, f.exp);
  const oneMinus = pow10(-fe) - f.mant * pow10(f.exp - fe); // (1 − f) · 10^-fe
  const den = BigInt(2 * v.pixelsX * Q) * pow10(-fe);
  const frac = fracDigits(w2, v.pixelsX);
  const gx = 2n * q(fx) - BigInt(v.pixelsX * Q),
    gy = 2n * q(fy) - BigInt(v.pixelsY * Q);
  return {
    ...v,
    centerRe: shifted(parseDecimal(v.centerRe), w, gx * oneMinus, den, frac),
    centerIm: shifted(parseDecimal(v.centerIm), w, gy * oneMinus, den, frac),
    width: formatDecimal(w2),
  };
}

/** The view moved so that the content follows a drag of (dx, dy) window pixels (y up). */
export function deepPanBy(v: DeepView, dx: number, dy: number): DeepView {
  const w = parseDecimal(v.width, 'the width');
  const den = BigInt(v.pixelsX * Q);
  const frac = fracDigits(w, v.pixelsX);
  return {
    ...v,
    centerRe: shifted(parseDecimal(v.centerRe), w, -q(dx), den, frac),
    centerIm: shifted(parseDecimal(v.centerIm), w, -q(dy), den, frac),
  };
}

/**
 * The view of the window rectangle (fx0, fy0)–(fx1, fy1) (already of the view's aspect): its centre
 * and W·|fx1 − fx0|/x_max as the width; null when it is under 2 pixels either way.
 */
export function deepZoomToRect(v: DeepView, fx0: number, fy0: number, fx1: number, fy1: number): DeepView | null {
  if (!(Math.abs(fx1 - fx0) >= 2) || !(Math.abs(fy1 - fy0) >= 2)) return null;
  const w = parseDecimal(v.width, 'the width');
  const span = q(Math.abs(fx1 - fx0));
  const K = 24; // digits of the quotient past the width's own: ≥ 17 significant ones (span/x_max ≥ 2/8192)
  const w2 = parseDecimal(formatDecimal({ mant: divRound(w.mant * span * pow10(K), BigInt(v.pixelsX * Q)), exp: w.exp - K }, WIDTH_DIGITS));
  // centre' = centre + W·((fx0 + fx1) − x_max) / (2 x_max)
  const den = BigInt(2 * v.pixelsX * Q);
  const frac = fracDigits(w2, v.pixelsX);
  const gx = q(fx0) + q(fx1) - BigInt(v.pixelsX * Q),
    gy = q(fy0) + q(fy1) - BigInt(v.pixelsY * Q);
  return {
    ...v,
    centerRe: shifted(parseDecimal(v.centerRe), w, gx, den, frac),
    centerIm: shifted(parseDecimal(v.centerIm), w, gy, den, frac),
    width: formatDecimal(w2),
  };
}

/**
 * A float view as a deep view: the exact centre of its area and u_max − u_min as the width (the
 * height follows the pixels' aspect, H = W·y_max/x_max), from the doubles in their shortest exact
 * form; the centre rounded to 20 digits below the pixel step, the width to 17 significant digits.
 */
export function deepFromFloatView(v: FractalView): DeepView {
  const a = parseDecimal(String(v.uMin)),
    b = parseDecimal(String(v.uMax)),
    c = parseDecimal(String(v.vMin)),
    d = parseDecimal(String(v.vMax));
  const e = Math.min(a.exp, b.exp);
  const w = parseDecimal(formatDecimal({ mant: b.mant * pow10(b.exp - e) - a.mant * pow10(a.exp - e), exp: e }, WIDTH_DIGITS));
  const frac = fracDigits(w, v.width);
  const mid = (lo: Decimal, hi: Decimal): string => {
    const x = Math.min(lo.exp, hi.exp);
    return rational(lo.mant * pow10(lo.exp - x) + hi.mant * pow10(hi.exp - x), x, 2n, frac); // (lo + hi)/2
  };
  return {
    kind: v.kind,
    centerRe: mid(a, b),
    centerIm: mid(c, d),
    width: formatDecimal(w),
    pixelsX: v.width,
    pixelsY: v.height,
    eps: v.eps,
    m: v.m,
    ...(v.kind === 'julia' ? { cRe: String(v.cRe), cIm: String(v.cIm) } : {}),
  };
}
