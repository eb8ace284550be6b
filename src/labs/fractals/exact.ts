// The page's deep views (issue 14): a view past float64 is kept as its centre and width in exact
// decimal strings (DeepView, src/fractal/deep), and the gestures move it in exact decimal
// arithmetic: zoom about a point, pan, zoom into a rectangle. The results are rounded to what the
// zoom needs: the centre to 1/10 000 of a pixel step, the width to 12 significant digits.
// DOM-free (unit-tested).
import {
  parseDecimal,
  formatDecimal,
  isDeep,
  deepViewProblem,
  toFloatView,
  deepBits,
  type DeepView,
  type Decimal,
} from '../../fractal/deep/index.ts';
import type { FractalView } from '../../fractal/index.ts';

const D = (s: string) => parseDecimal(s);
/** A double as the exact decimal of its shortest round-trip string. */
const num = (x: number): Decimal => parseDecimal(String(x));
const add = (a: Decimal, b: Decimal): Decimal => {
  const e = Math.min(a.exp, b.exp);
  return { mant: a.mant * 10n ** BigInt(a.exp - e) + b.mant * 10n ** BigInt(b.exp - e), exp: e };
};
const mul = (a: Decimal, b: Decimal): Decimal => ({ mant: a.mant * b.mant, exp: a.exp + b.exp });
const neg = (a: Decimal): Decimal => ({ mant: -a.mant, exp: a.exp });
const log10Abs = (d: Decimal): number => {
  if (d.mant === 0n) return -Infinity;
  const s = (d.mant < 0n ? -d.mant : d.mant).toString();
  return Math.log10(Number(s.slice(0, 17))) + s.length - Math.min(17, s.length) + d.exp;
};
/** d rounded to a multiple of 10^e (half away from zero). */
function roundTo(d: Decimal, e: number): Decimal {
  if (d.exp >= e) return d;
  const q = 10n ** BigInt(e - d.exp);
  const n = d.mant < 0n ? -d.mant : d.mant;
  let r = n / q;
  if ((n % q) * 2n >= q) r += 1n;
  return { mant: d.mant < 0n ? -r : r, exp: e };
}

/** Significant digits kept of the width. */
const WIDTH_DIGITS = 12;
/** Digits of the centre below the pixel step. */
const CENTRE_GUARD = 4;

/** A deep view with its centre and width rounded to what its zoom needs. */
export function tidy(re: Decimal, im: Decimal, w: Decimal, base: DeepView): DeepView {
  const width = formatDecimal(w, WIDTH_DIGITS);
  const stepExp = Math.floor(log10Abs(parseDecimal(width)) - Math.log10(base.pixelsX)) - CENTRE_GUARD;
  return { ...base, centerRe: formatDecimal(roundTo(re, stepExp)), centerIm: formatDecimal(roundTo(im, stepExp)), width };
}

/** The deep view of a float view: its centre and width, exactly (the area's aspect becomes the pixels'). */
export function exactOfFloat(v: FractalView, cRe?: string, cIm?: string): DeepView {
  const a = num(v.uMin),
    b = num(v.uMax),
    c = num(v.vMin),
    d = num(v.vMax);
  const half: Decimal = { mant: 5n, exp: -1 };
  return tidy(mul(add(a, b), half), mul(add(c, d), half), add(b, neg(a)), {
    kind: v.kind,
    centerRe: '0',
    centerIm: '0',
    width: '1',
    pixelsX: v.width,
    pixelsY: v.height,
    eps: v.eps,
    m: v.m,
    ...(v.kind === 'julia' ? { cRe: cRe ?? String(v.cRe), cIm: cIm ?? String(v.cIm) } : {}),
  });
}

/** The offset of window position (fx, fy) from the centre, in the plane: ((fx − X/2)·W/X, (fy − Y/2)·W/X). */
function offset(v: DeepView, fx: number, fy: number): [Decimal, Decimal] {
  const step = mul(D(v.width), num(1 / v.pixelsX)); // W/X rounded to a double's digits: below a pixel step's 1e-15
  return [mul(num(fx - v.pixelsX / 2), step), mul(num(fy - v.pixelsY / 2), step)];
}

/** The view scaled by `factor` (< 1 zooms in) about window point (fx, fy), which stays put. */
export function zoomAboutExact(v: DeepView, fx: number, fy: number, factor: number): DeepView {
  const [dx, dy] = offset(v, fx, fy);
  const keep = num(1 - factor);
  return tidy(add(D(v.centerRe), mul(dx, keep)), add(D(v.centerIm), mul(dy, keep)), mul(D(v.width), num(factor)), v);
}

/** The view moved so that the content follows a drag of (dx, dy) window pixels (y up). */
export function panByExact(v: DeepView, dx: number, dy: number): DeepView {
  const [ox, oy] = offset(v, v.pixelsX / 2 + dx, v.pixelsY / 2 + dy);
  return tidy(add(D(v.centerRe), neg(ox)), add(D(v.centerIm), neg(oy)), D(v.width), v);
}

/** The view of the window rectangle (fx0, fy0)–(fx1, fy1) (already of the view's aspect); null when degenerate. */
export function zoomToRectExact(v: DeepView, fx0: number, fy0: number, fx1: number, fy1: number): DeepView | null {
  if (Math.abs(fx1 - fx0) < 2 || Math.abs(fy1 - fy0) < 2) return null;
  const [cx, cy] = offset(v, (fx0 + fx1) / 2, (fy0 + fy1) / 2);
  const w = mul(D(v.width), num(Math.abs(fx1 - fx0) / v.pixelsX));
  return tidy(add(D(v.centerRe), cx), add(D(v.centerIm), cy), w, v);
}

/** The nearest doubles of a deep view's area (for the fields and u/v of the link), always min < max. */
export function approxFloat(v: DeepView): FractalView {
  if (!isDeep(v)) return toFloatView(v);
  const re = Number(v.centerRe),
    im = Number(v.centerIm),
    w = Number(v.width);
  const h = (w * v.pixelsY) / v.pixelsX;
  const span = (c: number, half: number): [number, number] => {
    const a = c - half,
      b = c + half;
    if (a < b) return [a, b];
    const ulp = Math.max(Math.abs(c) * 2 ** -52, 2 ** -1074);
    return [c - ulp, c + ulp];
  };
  const [uMin, uMax] = span(re, w / 2),
    [vMin, vMax] = span(im, h / 2);
  return {
    kind: v.kind,
    eps: v.eps,
    m: v.m,
    uMin,
    uMax,
    vMin,
    vMax,
    width: v.pixelsX,
    height: v.pixelsY,
    cRe: Number(v.cRe ?? 0),
    cIm: Number(v.cIm ?? 0),
  };
}

/** A view's width for the status: "3.2e-87" (3 significant digits). */
export function widthText(v: DeepView): string {
  return formatDecimal(parseDecimal(v.width), 3);
}

/** "auto m": m for a view of width W, raised as the zoom deepens (about 250 more per factor of 10), never lowered. */
export function autoM(m: number, width: string, most = 100000): number {
  const depth = Math.max(0, -log10Abs(parseDecimal(width)) + Math.log10(4));
  return Math.min(most, Math.max(m, Math.round(250 * (1 + depth))));
}

export { isDeep, deepViewProblem, toFloatView, deepBits, type DeepView };
