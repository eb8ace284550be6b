// The page's deep views (src/labs/fractals/exact.ts): gestures in exact decimals, old float areas
// converted, the nearest doubles for the fields, auto m; and the deep strings in the link.
import { describe, it, expect } from 'vitest';
import { readParams, writeParams } from '../../../src/formats/params.ts';
import { zoomAbout, panBy, example } from '../../../src/fractal/index.ts';
import { parseDecimal, isDeep, type DeepView } from '../../../src/fractal/deep/index.ts';
import {
  exactOfFloat,
  zoomAboutExact,
  panByExact,
  zoomToRectExact,
  approxFloat,
  autoM,
  widthText,
} from '../../../src/labs/fractals/exact.ts';
import { schema, deepOf, setDeep } from '../../../src/labs/fractals/params.ts';

const base: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-30', pixelsX: 200, pixelsY: 100, eps: 2, m: 500 };
const close = (a: string, b: string, tol: number) => {
  const x = parseDecimal(a),
    y = parseDecimal(b);
  const e = Math.min(x.exp, y.exp);
  const d = x.mant * 10n ** BigInt(x.exp - e) - y.mant * 10n ** BigInt(y.exp - e);
  expect(Math.abs(Number(`${d}e${e}`)), `${a} vs ${b}`).toBeLessThanOrEqual(tol);
};

describe('exact gestures', () => {
  it('a float area becomes its exact centre and width', () => {
    const d = exactOfFloat(example('mandelbrot'));
    expect([d.centerRe, d.centerIm, d.width]).toEqual(['-0.5', '0', '2']);
  });
  it('zoom about the centre keeps the centre and scales the width', () => {
    const d = zoomAboutExact(base, 100, 50, 0.5);
    expect(d.centerRe).toBe('0');
    expect(d.centerIm).toBe('1');
    expect(d.width).toBe('5e-31');
  });
  it('zoom about a point keeps that point under the cursor (to far below a pixel)', () => {
    const fx = 37.25,
      fy = 81.5;
    const step = 1e-30 / 200;
    const d = zoomAboutExact(base, fx, fy, 0.3);
    // the plane point at (fx, fy) before and after: RE + (fx − X/2)·W/X
    const before = (fx - 100) * step,
      after = Number(d.centerRe) + (fx - 100) * (Number(d.width) / 200);
    expect(Math.abs(after - before)).toBeLessThan(step * 1e-3);
    // IM' = IM + (fy − Y/2)·step·(1 − factor) = 1 + 31.5 · 5e-33 · 0.7, in decimals (a double cannot hold 1 + 1e-31)
    close(d.centerIm, '1.00000000000000000000000000000011025', step * 1e-3);
  });
  it('a pan moves the centre by the drag in pixel steps, in decimals', () => {
    const d = panByExact(base, 10, -4);
    close(d.centerRe, '-5e-32', 1e-40);
    close(d.centerIm, '1.00000000000000000000000000000002', 1e-40);
    expect(d.width).toBe('1e-30');
  });
  it('a rectangle zooms into its centre with its width', () => {
    const d = zoomToRectExact(base, 50, 25, 150, 75)!;
    expect(d.width).toBe('5e-31');
    close(d.centerRe, '0', 1e-45);
    expect(zoomToRectExact(base, 1, 1, 2, 2)).toBeNull();
  });
  it('the centre keeps as many digits as the zoom needs', () => {
    let d = { ...base, centerRe: '-0.1', centerIm: '0.9', width: '1e-3' };
    for (let i = 0; i < 60; i++) d = zoomAboutExact(d, 133.7, 12.3, 0.5);
    expect(isDeep(d)).toBe(true);
    const digits = d.centerRe.split('.')[1].length;
    const stepExp = Math.log10(Number(d.width) / 200);
    expect(digits).toBeGreaterThanOrEqual(-stepExp);
    expect(digits).toBeLessThanOrEqual(-stepExp + 6);
  });
  it('the same gesture in float64 and in decimals gives the same view while float64 is exact', () => {
    const f = { ...example('mandelbrot'), width: 200, height: 200, uMin: -1, uMax: 0, vMin: -0.5, vMax: 0.5 };
    const z = zoomAbout(f, 40, 70, 0.6),
      e = approxFloat(zoomAboutExact(exactOfFloat(f), 40, 70, 0.6));
    for (const k of ['uMin', 'uMax', 'vMin', 'vMax'] as const) expect(e[k]).toBeCloseTo(z[k], 12);
    const p = panBy(f, 13, -7),
      q = approxFloat(panByExact(exactOfFloat(f), 13, -7));
    for (const k of ['uMin', 'uMax', 'vMin', 'vMax'] as const) expect(q[k]).toBeCloseTo(p[k], 12);
  });
  it('the nearest doubles of a deep view always have min < max', () => {
    const f = approxFloat(base);
    expect(f.uMin).toBeLessThan(f.uMax);
    expect(f.vMin).toBeLessThan(f.vMax);
    expect(f.vMin).toBeLessThan(1);
    expect(f.vMax).toBeGreaterThan(1);
  });
  it('the width for the status', () => {
    expect(widthText({ ...base, width: '3.21987e-87' })).toBe('3.22e-87');
  });
  it('auto m grows with the depth and never lowers m', () => {
    expect(autoM(16, '2')).toBeGreaterThan(16);
    expect(autoM(100, '1e-30')).toBeGreaterThan(autoM(100, '1e-10'));
    expect(autoM(90000, '1e-3')).toBe(90000);
    expect(autoM(16, '1e-1000')).toBe(100000);
  });
});

describe('deep views in the link', () => {
  it('mre, mim, mw read back as the deep view; empty or bad strings leave the float area in charge', () => {
    const q = new URLSearchParams({ mre: '0', mim: '1', mw: '1e-30', mm: '300', msize: '100x80' });
    const p = readParams(schema, q).values;
    expect(deepOf(p, 'mandelbrot')).toMatchObject({ centerRe: '0', centerIm: '1', width: '1e-30', m: 300, pixelsX: 100, pixelsY: 80 });
    const again = readParams(schema, writeParams(schema, p)).values;
    expect(deepOf(again, 'mandelbrot')).toEqual(deepOf(p, 'mandelbrot'));
    expect(deepOf(readParams(schema, new URLSearchParams({ mre: 'x', mim: '1', mw: '1e-30' })).values, 'mandelbrot')).toBeNull();
    expect(deepOf(readParams(schema, new URLSearchParams({ mu: '-1,0' })).values, 'mandelbrot')).toBeNull();
    setDeep(p, 'mandelbrot', null);
    expect([p.mre, p.mim, p.mw]).toEqual(['', '', '']);
  });
  it("Julia's exact c (cre, cim) goes into the Julia deep view", () => {
    const p = readParams(schema, new URLSearchParams({ jre: '0', jim: '0', jw: '1e-20', cre: '-0.1', cim: '0.9', c: '5,5' })).values;
    expect(deepOf(p, 'julia')).toMatchObject({ cRe: '-0.1', cIm: '0.9' });
  });
});
