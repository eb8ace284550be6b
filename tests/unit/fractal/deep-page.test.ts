// What the fractals page needs of deep views (src/fractal/deep/approx.ts, gestures.ts): the nearest
// doubles for the fields, the width for the status, auto m, the switch between float64 and exact
// gestures. The exact gestures themselves: deep-explore.test.ts; the deep strings in the link:
// tests/unit/labs/fractal-deep-link.test.ts.
import { describe, it, expect } from 'vitest';
import { example, float64Exhausted, zoomAbout } from '../../../src/fractal/index.ts';
import { type DeepView } from '../../../src/fractal/deep/index.ts';
import { approxFloat, autoM, widthText } from '../../../src/fractal/deep/approx.ts';
import { gestureView } from '../../../src/fractal/deep/gestures.ts';

const base: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-30', pixelsX: 200, pixelsY: 100, eps: 2, m: 500 };

describe('the page around the exact gestures', () => {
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
  it('a gesture stays in float64 while it is exact there, goes deep past it, and comes back zoomed out', () => {
    const f = { ...example('mandelbrot'), width: 200, height: 100 };
    const a = gestureView({ op: 'zoom', fx: 40, fy: 70, factor: 0.6 }, { float: f, deep: null })!;
    expect(a.deep).toBeNull();
    expect(a.float).toEqual(zoomAbout(f, 40, 70, 0.6));
    const tight = { ...f, uMin: -0.5, uMax: -0.5 + 1e-10, vMin: 0.1, vMax: 0.1 + 5e-11 };
    expect(float64Exhausted(tight)).toBe(false);
    const b = gestureView({ op: 'zoom', fx: 100, fy: 50, factor: 1e-6 }, { float: tight, deep: null })!;
    expect(b.deep).not.toBeNull();
    expect(b.deep!.width).toBe('1e-16');
    const c = gestureView({ op: 'zoom', fx: 100, fy: 50, factor: 1e6 }, b)!;
    expect(c.deep).toBeNull();
    expect(c.float.uMax - c.float.uMin).toBeCloseTo(1e-10, 15);
    expect(gestureView({ op: 'rect', r: [1, 1, 2, 2] }, b)).toBeNull();
    expect(gestureView({ op: 'zoom', fx: 100, fy: 50, factor: 1e9 }, { float: f, deep: null })).toBeNull(); // far out
  });
});
