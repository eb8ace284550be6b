// Deep views at the edges of the perturbation, each against the procedure of 8.3 run per pixel in
// BigInt fixed point (deep-procedure.ts): a reference orbit on the eps circle, a Julia reference
// that escapes early, deltas whose squares leave the double range, a centre given with more digits
// than the view needs.
import { describe, it, expect } from 'vitest';
import { renderDeep, renderDeepTile, deepReference, deepBits, formatFixed, type DeepView } from '../../../src/fractal/deep/index.ts';
import { exactRender, exactPixel, misiurewicz } from './deep-procedure.ts';

/** The view's counts beside the procedure's at 64 bits more than the reference (and 256 more where they differ). */
function against(v: DeepView, extraBits = 0): { got: number[]; want: number[] } {
  const got = Array.from(renderDeep(v, deepReference(v)));
  const bits = deepBits(v) + 64 + extraBits;
  const want = Array.from(exactRender(v, bits));
  for (let i = 0; i < got.length; i++)
    if (got[i] !== want[i]) want[i] = exactPixel(v, i % v.pixelsX, v.pixelsY - 1 - Math.floor(i / v.pixelsX), bits + 256);
  return { got, want };
}

describe('deep views at the edges: the procedure’s k pixel for pixel', () => {
  it('eps = 2 at the tip −2: the reference sits on |z| = 2, the pixels right of it are decided exactly', () => {
    const v: DeepView = { kind: 'mandelbrot', centerRe: '-2', centerIm: '0', width: '1e-20', pixelsX: 8, pixelsY: 6, eps: 2, m: 3000 };
    const { got, want } = against(v);
    expect(new Set(want)).toEqual(new Set([0, 35, 36, 3000])); // 35–36 right of −2, 3000 on the real axis
    expect(got).toEqual(want);
  });

  it('a Julia view centred on a repelling periodic point (the reference escapes after 95 steps)', () => {
    const v: DeepView = {
      kind: 'julia',
      cRe: '-0.125',
      cIm: '0.75',
      centerRe: '1.27894977102584128564821947347562762195847683',
      centerIm: '-0.481417434022917961126637169048714012428412906',
      width: '1e-20',
      pixelsX: 8,
      pixelsY: 6,
      eps: 2,
      m: 3000,
    };
    const { got, want } = against(v);
    expect(Math.min(...want)).toBe(45);
    expect(Math.max(...want)).toBe(3000);
    expect(got).toEqual(want);
  });

  // Around z0 = 0 the first step squares the offsets: z1 − Z1 = 2 Z0 δ0 + δ0², below the doubles from
  // a width of about 1e-162 (a subnormal); past 1e-308 δ0 is below them too, and so may be Z0.
  it.each([
    ['1e-165', '0', '0'],
    ['1e-200', '0', '0'],
    ['1e-330', '0', '0'],
    ['1e-400', '1e-401', '3e-401'],
  ])('Julia c = i around 0 at width %s (centre %s, %s): the first delta keeps its own exponent', (width, re, im) => {
    const v: DeepView = { kind: 'julia', cRe: '0', cIm: '1', centerRe: re, centerIm: im, width, pixelsX: 9, pixelsY: 7, eps: 2, m: 3000 };
    const { got, want } = against(v);
    expect(new Set(want).size).toBeGreaterThan(5);
    expect(got).toEqual(want);
  });

  it('a centre given to 420 digits: the reference carries them, so the centre pixel gets its exact count', () => {
    const B = 1600;
    const [cr, ci] = misiurewicz('-0.2282', '1.1151', 3, 1, B, 80); // M(3,1), repelling
    const v: DeepView = {
      kind: 'mandelbrot',
      centerRe: formatFixed(cr, B, 420),
      centerIm: formatFixed(ci, B, 420),
      width: '1e-20',
      pixelsX: 8,
      pixelsY: 6,
      eps: 2,
      m: 3000,
    };
    // pixel (4, 3) of 8×6 is the centre itself; the procedure far beyond the 420 digits
    const want = exactPixel(v, 4, 3, 1800);
    expect(want).toBe(858);
    expect(exactPixel(v, 4, 3, 2200)).toBe(want);
    expect(renderDeepTile(v, deepReference(v), { x: 4, y: 3, w: 1, h: 1 })[0]).toBe(want);
  });
});
