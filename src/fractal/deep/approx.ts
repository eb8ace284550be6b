// What the fractals page needs of a deep view besides its rendering: the nearest doubles for the
// fields, the width for the status, auto m. A view past float64 is kept as its centre and width in
// exact decimal strings (DeepView, view.ts), moved by the exact gestures (explore.ts, gestures.ts).
import { parseDecimal, formatDecimal, type Decimal } from './decimal.ts';
import { isDeep, toFloatView, deepBits, type DeepView } from './view.ts';
import type { FractalView } from '../view.ts';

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

const log10Abs = (d: Decimal): number => {
  if (d.mant === 0n) return -Infinity;
  const s = (d.mant < 0n ? -d.mant : d.mant).toString();
  return Math.log10(Number(s.slice(0, 17))) + s.length - Math.min(17, s.length) + d.exp;
};

/** "auto m": m for a view of width W, raised as the zoom deepens (about 250 more per factor of 10), never lowered. */
export function autoM(m: number, width: string, most = 100000): number {
  const depth = Math.max(0, -log10Abs(parseDecimal(width)) + Math.log10(4));
  return Math.min(most, Math.max(m, Math.round(250 * (1 + depth))));
}

export { isDeep, toFloatView, deepBits, type DeepView };
