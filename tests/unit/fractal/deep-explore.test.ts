// The gestures on deep views (src/fractal/deep/explore.ts) as the page uses them: zoom about a
// point, pan, zoom into a rectangle, in exact decimals; float areas converted exactly.
import { describe, it, expect } from 'vitest';
import { zoomAbout, panBy, example } from '../../../src/fractal/index.ts';
import { parseDecimal, isDeep, toFloatView, type DeepView } from '../../../src/fractal/deep/index.ts';
import { deepZoomAbout, deepPanBy, deepZoomToRect, deepFromFloatView } from '../../../src/fractal/deep/explore.ts';

const base: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-30', pixelsX: 200, pixelsY: 100, eps: 2, m: 500 };
const close = (a: string, b: string, tol: number) => {
  const x = parseDecimal(a),
    y = parseDecimal(b);
  const e = Math.min(x.exp, y.exp);
  const d = x.mant * 10n ** BigInt(x.exp - e) - y.mant * 10n ** BigInt(y.exp - e);
  expect(Math.abs(Number(`${d}e${e}`)), `${a} vs ${b}`).toBeLessThanOrEqual(tol);
};

describe('deep gestures in exact decimals', () => {
  it('a float area becomes its exact centre and width', () => {
    const d = deepFromFloatView(example('mandelbrot'));
    expect([d.centerRe, d.centerIm, d.width]).toEqual(['-0.5', '0', '2']);
    // the midpoint of two neighbouring doubles, which a double sum rounds to one of them
    const f = { ...example('mandelbrot'), uMin: 0.1, uMax: 0.10000000000000002, vMin: 0, vMax: 1 };
    expect(String((f.uMin + f.uMax) / 2)).not.toBe('0.10000000000000001');
    const e = deepFromFloatView(f);
    expect([e.centerRe, e.centerIm, e.width]).toEqual(['0.10000000000000001', '0.5', '2e-17']);
  });
  it('zoom about the centre keeps the centre and scales the width', () => {
    const d = deepZoomAbout(base, 100, 50, 0.5);
    expect([d.centerRe, d.centerIm, d.width]).toEqual(['0', '1', '5e-31']);
  });
  it('zoom about a point keeps that point under the cursor (to far below a pixel)', () => {
    const fx = 37.25,
      fy = 81.5;
    const step = 1e-30 / 200;
    const d = deepZoomAbout(base, fx, fy, 0.3);
    // the plane point at (fx, fy) before and after: RE + (fx − X/2)·W/X
    const before = (fx - 100) * step,
      after = Number(d.centerRe) + (fx - 100) * (Number(d.width) / 200);
    expect(Math.abs(after - before)).toBeLessThan(step * 1e-3);
    // IM' = IM + (fy − Y/2)·step·(1 − factor) = 1 + 31.5 · 5e-33 · 0.7, in decimals (a double cannot hold 1 + 1e-31)
    close(d.centerIm, '1.00000000000000000000000000000011025', step * 1e-3);
  });
  it('a pan moves the centre by the drag in pixel steps, in decimals', () => {
    const d = deepPanBy(base, 10, -4);
    close(d.centerRe, '-5e-32', 1e-40);
    close(d.centerIm, '1.00000000000000000000000000000002', 1e-40);
    expect(d.width).toBe('1e-30');
  });
  it('a rectangle zooms into its centre with its width; under 2 pixels it is no zoom', () => {
    const d = deepZoomToRect(base, 50, 25, 150, 75)!;
    expect(d.width).toBe('5e-31');
    close(d.centerRe, '0', 1e-45);
    close(d.centerIm, '1', 1e-45);
    const off = deepZoomToRect(base, 0, 0, 20, 10)!; // centre (10, 5): 90 and 45 steps left of and below the centre
    expect(off.width).toBe('1e-31');
    close(off.centerRe, '-4.5e-31', 1e-45);
    close(off.centerIm, '0.999999999999999999999999999999775', 1e-45);
    expect(deepZoomToRect(base, 1, 1, 2, 2)).toBeNull();
  });
  it('the centre keeps as many digits as the zoom needs', () => {
    let d: DeepView = { ...base, centerRe: '-0.1', centerIm: '0.9', width: '1e-3' };
    for (let i = 0; i < 60; i++) d = deepZoomAbout(d, 133.7, 12.3, 0.5);
    expect(isDeep(d)).toBe(true);
    const digits = d.centerRe.split('.')[1].length;
    const stepExp = Math.log10(Number(d.width) / 200);
    expect(digits).toBeGreaterThanOrEqual(-stepExp);
    expect(digits).toBeLessThanOrEqual(-stepExp + 21);
  });
  it('the same gesture in float64 and in decimals gives the same view while float64 is exact', () => {
    const f = { ...example('mandelbrot'), width: 200, height: 200, uMin: -1, uMax: 0, vMin: -0.5, vMax: 0.5 };
    const z = zoomAbout(f, 40, 70, 0.6),
      e = toFloatView(deepZoomAbout(deepFromFloatView(f), 40, 70, 0.6));
    for (const k of ['uMin', 'uMax', 'vMin', 'vMax'] as const) expect(e[k]).toBeCloseTo(z[k], 12);
    const p = panBy(f, 13, -7),
      q = toFloatView(deepPanBy(deepFromFloatView(f), 13, -7));
    for (const k of ['uMin', 'uMax', 'vMin', 'vMax'] as const) expect(q[k]).toBeCloseTo(p[k], 12);
  });
});
