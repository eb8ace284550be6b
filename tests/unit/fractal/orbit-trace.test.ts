// The orbit behind one pixel's k (src/fractal/orbit-trace.ts): the procedure of 8.3 at that pixel's
// point by formula (1), so its k is the image's k; past float64 it is the exact orbit of the pixel's
// exact point.
import { describe, it, expect } from 'vitest';
import { example, pixelCount, renderTile, escapeCount, type FractalView } from '../../../src/fractal/index.ts';
import { escapeOrbit, orbitArrays } from '../../../src/fractal/orbit.ts';
import { deepFromFloatView, deepReference, renderDeepTile, pixelCenter, type DeepView } from '../../../src/fractal/deep/index.ts';
import { traceFloat, traceDeep, outside } from '../../../src/fractal/orbit-trace.ts';

const M: FractalView = { ...example('mandelbrot'), width: 480, height: 480 };
const J: FractalView = { ...example('julia'), width: 400, height: 480 };

describe('the orbit of a pixel (float views)', () => {
  it('has the k of the image at every pixel of a coarse grid of both default views, and at eps = 2', () => {
    for (const v of [M, J, { ...M, eps: 2 }, { ...J, eps: 2, m: 50 }]) {
      const img = new Uint32Array(v.width * v.height);
      renderTile(v, { x: 0, y: 0, w: v.width, h: v.height }, img); // the image's kernel
      for (let y = 0; y < v.height; y += 23)
        for (let x = 0; x < v.width; x += 17) {
          const t = traceFloat(v, x, y);
          expect(t.k, `${v.kind} (${x}, ${y})`).toBe(pixelCount(v, x, y));
          expect(t.k).toBe(img[(v.height - 1 - y) * v.width + x]);
          expect(t.n).toBe(t.k + 2);
        }
    }
  });

  it('is the core trace (escapeOrbit) number for number, z_0 first', () => {
    const t = traceFloat(M, 134, 322);
    const o = escapeOrbit(t.c[0], t.c[1], 0, 0, M.eps, M.m);
    expect(t.k).toBe(10);
    expect(Array.from({ length: t.n }, (_, i) => [t.re[i], t.im[i]])).toEqual(o.orbit);
    const j = traceFloat(J, 100, 240); // z_0 = −0.5, c = 0.32 + 0.043i
    expect([j.z0[0], j.z0[1]]).toEqual([-0.5, 0]);
    expect(Array.from({ length: j.n }, (_, i) => [j.re[i], j.im[i]])).toEqual(escapeOrbit(0.32, 0.043, -0.5, 0, 100, 16).orbit);
  });

  it('keeps a million steps of an orbit that stays (c = −1, period 2) in two Float64Arrays', () => {
    const o = orbitArrays(-1, 0, 0, 0, 2, 1_000_000);
    expect(o.k).toBe(1_000_000);
    expect(o.n).toBe(1_000_002);
    expect(o.re.length).toBe(1_000_002);
    expect([o.re[o.n - 1], o.re[o.n - 2]]).toEqual([-1, 0]);
    expect(o.escaped).toBe(false);
  });
});

describe('the orbit of a pixel past float64 (exact point, BigInt orbit)', () => {
  it('on a float-sized view given as a deep one, has the float k away from the boundary and follows z_k+1 = z_k² + c', () => {
    const d = deepFromFloatView(M);
    let same = 0,
      all = 0;
    for (let y = 5; y < 480; y += 47)
      for (let x = 3; x < 480; x += 41) {
        const t = traceDeep(d, x, y);
        const p = pixelCenter(d, x, y);
        all++;
        if (t.k === escapeCount(Number(p.re), Number(p.im), 0, 0, 100, 16)) same++;
        expect(t.n).toBe(t.k + 2);
        expect(outside(t, t.n - 1)).toBe(t.k < t.m);
        for (let i = 1; i < t.n - 1; i++) expect(outside(t, i)).toBe(false);
      }
    expect(same).toBeGreaterThanOrEqual(all - 2); // only a rounding on the boundary may differ
    const t = traceDeep(d, 60, 240); // c = −1.25 exactly: inside, and z_{m+1} added in doubles
    expect(t.k).toBe(16);
    expect(t.n).toBe(18);
    expect(t.re[2]).toBeCloseTo(-1.25 * -1.25 - 1.25, 14);
  });

  it('at depth (width 1e-20) has the k the page’s perturbation tiles give the pixel', () => {
    const d: DeepView = {
      kind: 'mandelbrot',
      centerRe: '-0.743643887037151',
      centerIm: '0.13182590420533',
      width: '1e-20',
      pixelsX: 60,
      pixelsY: 40,
      eps: 2,
      m: 1500,
    };
    const ref = deepReference(d);
    for (const [x, y] of [
      [0, 0],
      [30, 20],
      [59, 39],
      [12, 33],
    ]) {
      const img = renderDeepTile(d, ref, { x, y, w: 1, h: 1 });
      const t = traceDeep(d, x, y);
      expect(t.k, `(${x}, ${y})`).toBe(img[0]);
      expect(t.exact!.re.startsWith('-0.74364388703715')).toBe(true);
    }
  });

  it('with eps < 2 stops at the first |z| ≥ eps (the doubles tested), and for Julia from z_0 outside eps', () => {
    const d = deepFromFloatView({ ...M, eps: 1.5 });
    for (const [x, y] of [
      [479, 479],
      [0, 0],
      [100, 100],
    ])
      expect(traceDeep(d, x, y).k).toBe(pixelCount({ ...M, eps: 1.5 }, x, y));
    // Julia, eps = 1: z_0 = −1 + 1.2i is outside eps; the procedure does not test z_0
    const j = deepFromFloatView({ ...J, eps: 1, m: 30 });
    const t = traceDeep(j, 0, 479);
    const p = pixelCenter(j, 0, 479);
    expect(t.k).toBe(escapeCount(0.32, 0.043, Number(p.re), Number(p.im), 1, 30));
  });
});
