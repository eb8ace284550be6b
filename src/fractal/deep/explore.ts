// Exploring a deep view (the page's zoom and pan gestures) in exact decimal arithmetic: the centre
// keeps as many digits as the zoom needs (20 digits below the new pixel step), the width keeps 17
// significant digits. Window positions are continuous pixels (x to the right, y up from the bottom
// row, as planePoint of view.ts), taken to 1/1024 of a pixel.
import type { FractalView } from '../view.ts';
import { parseDecimal, formatDecimal, formatRational, log2Abs, pow10, LOG2_10, type Decimal } from './decimal.ts';
import type { DeepView } from './view.ts';

const Q = 1024;

/** c + W · num / den, rounded to `frac` digits after the point, as a decimal string. */
function shifted(c: Decimal, w: Decimal, num: bigint, den: bigint, frac: number): string {
  const e = Math.min(c.exp, w.exp);
  const n = c.mant * pow10(c.exp - e) * den + w.mant * pow10(w.exp - e) * num;
  return e >= 0 ? formatRational(n * pow10(e), den, frac) : formatRational(n, den * pow10(-e), frac);
}

function fracDigits(w: Decimal, pixels: number): number {
  return Math.max(0, Math.ceil(-(log2Abs(w) - Math.log2(pixels)) / LOG2_10) + 20);
}

/** The view scaled by `factor` (< 1 zooms in) about the window point (fx, fy), which stays put. */
export function deepZoomAbout(v: DeepView, fx: number, fy: number, factor: number): DeepView {
  if (!(factor > 0) || !Number.isFinite(factor)) throw new RangeError(`the zoom factor must be > 0, not ${factor}`);
  const w = parseDecimal(v.width, 'the width');
  const f = parseDecimal(String(factor));
  const w2 = parseDecimal(formatDecimal({ mant: w.mant * f.mant, exp: w.exp + f.exp }, 17));
  // centre' = centre + W·g·(1 − f), g = (2fx − x_max) / (2 x_max); 1 − f = (10^-fe − fm) · 10^fe
  const fe = Math.min(0, f.exp);
  const oneMinus = pow10(-fe) - f.mant * pow10(f.exp - fe); // (1 − f) · 10^-fe
  const den = BigInt(2 * v.pixelsX * Q) * pow10(-fe);
  const frac = fracDigits(w2, v.pixelsX);
  const gx = BigInt(2 * Math.round(fx * Q) - v.pixelsX * Q),
    gy = BigInt(2 * Math.round(fy * Q) - v.pixelsY * Q);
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
    centerRe: shifted(parseDecimal(v.centerRe), w, BigInt(-Math.round(dx * Q)), den, frac),
    centerIm: shifted(parseDecimal(v.centerIm), w, BigInt(-Math.round(dy * Q)), den, frac),
  };
}

/**
 * A float view as a deep view: the centre of its area and u_max − u_min as the width (the height
 * follows the pixels' aspect, H = W·y_max/x_max), the doubles written in their shortest exact form.
 */
export function deepFromFloatView(v: FractalView): DeepView {
  return {
    kind: v.kind,
    centerRe: String((v.uMin + v.uMax) / 2),
    centerIm: String((v.vMin + v.vMax) / 2),
    width: String(v.uMax - v.uMin),
    pixelsX: v.width,
    pixelsY: v.height,
    eps: v.eps,
    m: v.m,
    ...(v.kind === 'julia' ? { cRe: String(v.cRe), cIm: String(v.cIm) } : {}),
  };
}
