import { describe, it, expect } from 'vitest';
import {
  renderDeep,
  renderDeepTile,
  deepReference,
  deepViewProblem,
  isDeep,
  toFloatView,
  pixelCenter,
  parseDecimal,
  deepZoomAbout,
  deepPanBy,
  deepFromFloatView,
  type DeepView,
} from '../../../src/fractal/deep/index.ts';
import { renderFast, float64Exhausted, placeTile, planTiles } from '../../../src/fractal/index.ts';
import { exactPixel } from './deep-procedure.ts';
import { deepBits } from '../../../src/fractal/deep/index.ts';

const SEAHORSE = ['-0.743643887037158704752191506114774', '0.131825904205311970493132056385139'] as const;
const view = (width: string, extra: Partial<DeepView> = {}): DeepView => ({
  kind: 'mandelbrot',
  centerRe: SEAHORSE[0],
  centerIm: SEAHORSE[1],
  width,
  pixelsX: 48,
  pixelsY: 32,
  eps: 100,
  m: 1000,
  ...extra,
});

describe('deep views: the API around the perturbation', () => {
  // Nearly, not exactly: the float kernel's point is formula (1) in doubles, u_min + x0·du, which is
  // the pixel's exact point only to the last bits; near the boundary a few pixels are that chaotic
  // (3 of 1536 at eps 100 here). Where the two differ, the deep count is the exact procedure's.
  it('at a float64 width (1e-6) the deep renderer gives the float kernel’s counts but for a few pixels, where it is exact', () => {
    for (const v of [
      view('1e-6'),
      view('1e-6', { eps: 2 }),
      view('1e-6', { kind: 'julia', centerRe: '0', centerIm: '1', cRe: '0', cIm: '1', m: 500 }),
    ]) {
      const deep = renderDeep(v);
      const fast = renderFast(toFloatView(v));
      let same = 0;
      for (let i = 0; i < deep.length; i++) {
        if (deep[i] === fast[i]) same++;
        else expect(deep[i]).toBe(exactPixel(v, i % v.pixelsX, v.pixelsY - 1 - Math.floor(i / v.pixelsX), deepBits(v) + 64));
      }
      expect(same / deep.length).toBeGreaterThanOrEqual(0.995);
      expect(new Set(deep).size).toBeGreaterThan(10);
    }
  });

  it('tiles put together are the whole view, row-major with the top row first', () => {
    const v = view('1e-25', { pixelsX: 40, pixelsY: 30, m: 3000 });
    const ref = deepReference(v);
    const whole = renderDeep(v, ref);
    const frame = new Uint32Array(whole.length);
    for (const t of planTiles(40, 30, 16, 8)) placeTile(frame, 40, 30, t, renderDeepTile(v, ref, t));
    expect(Array.from(frame)).toEqual(Array.from(whole));
    // top row first: pixel (x0, y0 = 29) is the first row
    const top = renderDeepTile(v, ref, { x: 0, y: 29, w: 40, h: 1 });
    expect(Array.from(top)).toEqual(Array.from(whole.subarray(0, 40)));
  });

  it('the reference: Z_0 = 0 for Mandelbrot, z0 for Julia; a Float64Array of re, im; the bits follow the width', () => {
    const r = deepReference(view('1e-50'));
    expect(r.orbit).toBeInstanceOf(Float64Array);
    expect(r.orbit.length).toBe(2 * r.length);
    expect([r.orbit[0], r.orbit[1], r.orbit[2], r.orbit[3]]).toEqual([0, 0, Number(SEAHORSE[0]), Number(SEAHORSE[1])]);
    expect(r.bits).toBeGreaterThan(170 + 64);
    const j = deepReference(view('1e-5', { kind: 'julia', centerRe: '0.5', centerIm: '0.25', cRe: '0', cIm: '0', m: 40 }));
    expect([j.orbit[0], j.orbit[1], j.orbit[2], j.orbit[3]]).toEqual([0.5, 0.25, 0.25 - 0.0625, 0.25]);
    expect(j.length).toBe(41); // stays (|z0| < 1, c = 0): all m steps
    expect(j.escapedAt).toBe(-1);
  });

  it('isDeep matches float64Exhausted where the float view exists', () => {
    for (const w of ['1e-3', '1e-10', '3e-13', '1e-13', '1e-14', '1e-20'])
      expect(isDeep(view(w, { pixelsX: 600, pixelsY: 400 }))).toBe(float64Exhausted(toFloatView(view(w, { pixelsX: 600, pixelsY: 400 }))));
    expect(isDeep(view('1e-12'))).toBe(false);
    expect(isDeep(view('1e-16'))).toBe(true);
    expect(isDeep(view('1e-400'))).toBe(true);
    // Julia around z0 = 0: z1 = z0² + c keeps the pixels apart only while (2|z0| + step)·step is 16 ulps of |c|
    const julia = (w: string) => view(w, { kind: 'julia', centerRe: '0', centerIm: '0', cRe: '0', cIm: '1' });
    expect(isDeep(julia('1e-3'))).toBe(false);
    expect(isDeep(julia('1e-9'))).toBe(true);
    expect(float64Exhausted(toFloatView(julia('1e-9')))).toBe(false); // the area alone would still pass
  });

  it('pixelCenter: u = RE − W/2 + x0·W/x_max, v = IM − H/2 + y0·H/y_max, as exact decimals', () => {
    const v: DeepView = { ...view('1e-40'), centerRe: '-1.5', centerIm: '0.25', pixelsX: 1000, pixelsY: 500 };
    expect(pixelCenter(v, 0, 0)).toEqual({
      re: '-1.50000000000000000000000000000000000000005',
      im: '0.249999999999999999999999999999999999999975',
    });
    expect(pixelCenter(v, 500, 250)).toEqual({ re: '-1.5', im: '0.25' });
    // −1.5 + 1e-40·(1998 − 1000)/2000 = −1.5 + 4.99e-41; 0.25 + 1e-40·(998 − 500)/2000 = 0.25 + 2.49e-41
    expect(pixelCenter(v, 999, 499)).toEqual({
      re: '-1.4999999999999999999999999999999999999999501',
      im: '0.2500000000000000000000000000000000000000249',
    });
    // x_max = 3: 1/3 of the width does not end; rounded 20 digits below the pixel step
    const t = pixelCenter({ ...v, width: '1', pixelsX: 3, pixelsY: 3, centerRe: '0', centerIm: '0' }, 2, 0);
    expect(t.re).toBe('0.166666666666666666667');
    expect(t.im).toBe('-0.5');
    expect(parseDecimal(t.re).exp).toBe(-21);
  });

  it('deepViewProblem says what is wrong', () => {
    expect(deepViewProblem(view('1e-50'))).toBeNull();
    expect(deepViewProblem(view('0'))).toMatch(/width must be > 0/);
    expect(deepViewProblem(view('-1e-5'))).toMatch(/width must be > 0/);
    expect(deepViewProblem(view('1e-20000'))).toMatch(/at least 1e-10000/);
    expect(deepViewProblem(view('abc'))).toMatch(/the width must be a decimal number/);
    expect(deepViewProblem(view('1e-5', { centerRe: '1.2.3' }))).toMatch(/centre’s real part must be a decimal/);
    expect(deepViewProblem(view('1e-5', { m: 0 }))).toMatch(/m must be/);
    expect(deepViewProblem(view('1e-5', { eps: -1 }))).toMatch(/eps must be/);
    expect(deepViewProblem(view('1e-5', { pixelsX: 0 }))).toMatch(/x_max/);
    expect(deepViewProblem(view('1e-5', { kind: 'julia' }))).toMatch(/c’s real part/);
    expect(() => deepReference(view('nope'))).toThrow(RangeError);
  });
});

describe('deep views: zoom and pan in exact decimals', () => {
  const v: DeepView = {
    kind: 'mandelbrot',
    centerRe: '-0.5',
    centerIm: '0.25',
    width: '1e-40',
    pixelsX: 1000,
    pixelsY: 500,
    eps: 2,
    m: 100,
  };
  it('zooming about a window point keeps that point put, with digits enough for the new step', () => {
    const z = deepZoomAbout(v, 0, 0, 0.5); // about the bottom-left corner
    expect(z.width).toBe('5e-41');
    expect(pixelCenter(z, 0, 0)).toEqual(pixelCenter(v, 0, 0));
    expect(z.centerRe).toBe('-0.500000000000000000000000000000000000000025');
    const deeper = deepZoomAbout(v, 500, 250, 1e-60);
    expect(deeper.width).toBe('1e-100');
    expect([deeper.centerRe, deeper.centerIm]).toEqual(['-0.5', '0.25']);
    const z3 = deepZoomAbout(v, 1000, 500, 0.8);
    expect(pixelCenter(z3, 1000, 500)).toEqual(pixelCenter(v, 1000, 500));
  });
  it('panning moves the content with the drag', () => {
    const p = deepPanBy(v, 10, -5);
    // −0.5 − 10·1e-40/1000 and 0.25 + 5·1e-40/1000
    expect(p.centerRe).toBe('-0.5' + '0'.repeat(40) + '1');
    expect(p.centerIm).toBe('0.25' + '0'.repeat(40) + '5');
    expect(pixelCenter(p, 20, 20)).toEqual(pixelCenter(v, 10, 25));
  });
  it('a float view becomes the deep view of the same area', () => {
    const d = deepFromFloatView({
      kind: 'julia',
      eps: 4,
      m: 50,
      uMin: -1.5,
      uMax: 0.5,
      vMin: -1,
      vMax: 1,
      width: 60,
      height: 60,
      cRe: 0.32,
      cIm: 0.043,
    });
    expect(d).toEqual({
      kind: 'julia',
      centerRe: '-0.5',
      centerIm: '0',
      width: '2',
      pixelsX: 60,
      pixelsY: 60,
      eps: 4,
      m: 50,
      cRe: '0.32',
      cIm: '0.043',
    });
    expect(toFloatView(d)).toMatchObject({ uMin: -1.5, uMax: 0.5, vMin: -1, vMax: 1 });
  });
});
