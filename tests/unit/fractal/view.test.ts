import { describe, it, expect } from 'vitest';
import {
  example,
  zoomAbout,
  panBy,
  zoomToRect,
  planePoint,
  float64Exhausted,
  float32Exhausted,
  viewProblem,
  windowPoint,
  epsCircleWhere,
} from '../../../src/fractal/index.ts';
import { expectClose } from '../../test-utils.ts';

describe('exploring the view', () => {
  const v = { ...example('mandelbrot'), width: 400, height: 400 };

  it('zooming about a window point keeps that point of the plane under it', () => {
    const before = planePoint(v, 123.4, 321.5);
    const z = zoomAbout(v, 123.4, 321.5, 0.5);
    expectClose(planePoint(z, 123.4, 321.5), before, 1e-12);
    expectClose([z.uMax - z.uMin, z.vMax - z.vMin], [1, 1], 1e-12);
  });

  it('dragging right by 40 pixels moves the area left by 40 pixel steps (y up: dragging up moves it down)', () => {
    const p = panBy(v, 40, 20);
    expectClose([p.uMin, p.uMax, p.vMin, p.vMax], [-1.5 - 0.2, 0.5 - 0.2, -1 - 0.1, 1 - 0.1], 1e-12);
  });

  it('a rectangle zoom takes the corners in any order and ignores a tiny rectangle', () => {
    const r = zoomToRect(v, 300, 100, 100, 300)!;
    expectClose([r.uMin, r.uMax, r.vMin, r.vMax], [-1, 0, -0.5, 0.5], 1e-12);
    expect(zoomToRect(v, 10, 10, 11, 40)).toBeNull();
  });

  it('float64 runs out near a pixel step of 1e-14 at |u| ≈ 0.75; float32 much earlier', () => {
    const deep = (span: number) => ({ ...v, uMin: -0.75, uMax: -0.75 + span, vMin: 0.1, vMax: 0.1 + span });
    expect(float64Exhausted(deep(1e-9))).toBe(false);
    expect(float64Exhausted(deep(1e-13))).toBe(true);
    expect(float32Exhausted(deep(1e-3))).toBe(false);
    expect(float32Exhausted(deep(1e-5))).toBe(true);
  });

  it('bad views are named', () => {
    expect(viewProblem(v)).toBeNull();
    expect(viewProblem({ ...v, m: 0 })).toMatch(/m must be/);
    expect(viewProblem({ ...v, eps: 0 })).toMatch(/eps/);
    expect(viewProblem({ ...v, uMin: 1 })).toMatch(/u_min/);
    expect(viewProblem({ ...v, width: 1.5 })).toMatch(/x_max/);
  });
});

describe('the plane on the view', () => {
  const M = { ...example('mandelbrot'), width: 480, height: 480 };
  it('puts u0 + i·v0 of pixel (x0, y0) at its centre (formula (1) backwards), and places the eps circle against the area', () => {
    expect(windowPoint(M, -1.5, -1)).toEqual([0.5, 0.5]);
    expectClose(windowPoint(M, planePoint(M, 123, 45)[0], planePoint(M, 123, 45)[1]), [123.5, 45.5], 1e-9);
    expect(epsCircleWhere(M, 100)).toBe('encloses');
    expect(epsCircleWhere(M, 1)).toBe('crosses');
    expect(epsCircleWhere({ ...M, uMin: 10, uMax: 11, vMin: 10, vMax: 11 }, 2)).toBe('apart');
  });
});
