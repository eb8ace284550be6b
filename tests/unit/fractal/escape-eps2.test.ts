// The cardioid and bulb skip from eps = 2 on (r < 2 holds on the region, so eps = 2 never stops it). The fast kernel must
// still give the procedure's k pixel for pixel, and the float orbits of skipped points must stay
// below r = 2 (the argument is in src/fractal/escape.ts, above insideCardioidOrBulb).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import {
  renderPlain,
  renderFast,
  renderTile,
  insideCardioidOrBulb,
  skipAllowed,
  SKIP_MULTIPLIER,
  procedureIterations,
  type FractalView,
} from '../../../src/fractal/index.ts';

function differing(a: Uint32Array, b: Uint32Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) d++;
  return d;
}

function prevDouble(x: number): number {
  const f = new Float64Array([x]);
  new BigUint64Array(f.buffer)[0] -= 1n;
  return f[0];
}

function mandel(
  eps: number,
  m: number,
  uMin: number,
  uMax: number,
  vMin: number,
  vMax: number,
  width: number,
  height: number,
): FractalView {
  return { kind: 'mandelbrot', eps, m, uMin, uMax, vMin, vMax, width, height, cRe: 0, cIm: 0 };
}

/** The largest |z|² of the float orbit of 0 under z² + c (escapeCount's expressions), until it cycles. */
function orbitMaxR2(cr: number, ci: number, maxSteps: number): { maxR2: number; cycled: boolean } {
  let zr = 0,
    zi = 0,
    maxR2 = 0;
  let pr = 0,
    pi = 0,
    nextSave = 1;
  for (let n = 1; n <= maxSteps; n++) {
    const t = zr * zr - zi * zi + cr;
    zi = 2 * zr * zi + ci;
    zr = t;
    const r2 = zr * zr + zi * zi;
    if (r2 > maxR2) maxR2 = r2;
    if (zr === pr && zi === pi) return { maxR2, cycled: true };
    if (n === nextSave) {
      pr = zr;
      pi = zi;
      nextSave *= 2;
    }
  }
  return { maxR2, cycled: false };
}

describe('the skip from eps = 2 on', () => {
  it('is on exactly from eps = 2 (not just below)', () => {
    expect(skipAllowed(2)).toBe(true);
    expect(skipAllowed(2.05)).toBe(true);
    expect(skipAllowed(prevDouble(2))).toBe(false);
    expect(skipAllowed(1.9)).toBe(false);
  });

  it('float orbits of skipped points stay far below r = 2: a grid over the region and its edge', () => {
    let worst = 0,
      points = 0,
      notCycled = 0;
    const check = (cr: number, ci: number) => {
      if (!insideCardioidOrBulb(cr, ci)) return false;
      const { maxR2, cycled } = orbitMaxR2(cr, ci, 200_000);
      points++;
      if (!cycled) notCycled++;
      if (maxR2 > worst) worst = maxR2;
      return true;
    };
    // a grid over the bounding box of the cardioid and the bulb
    for (let i = 0; i <= 300; i++) for (let j = 0; j <= 150; j++) check(-1.26 + (1.52 * i) / 300, (0.7 * j) / 150);
    // the region's edge, just inside (slowest convergence): multiplier SKIP_MULTIPLIER·(1 − 1e-9)·e^{iθ}
    let edge = 0;
    const r = SKIP_MULTIPLIER * (1 - 1e-9);
    for (let s = 0; s <= 2000; s++) {
      const th = (Math.PI * s) / 2000;
      const lr = r * Math.cos(th),
        li = r * Math.sin(th);
      // cardioid: c = λ/2 − λ²/4
      if (check(lr / 2 - (lr * lr - li * li) / 4, li / 2 - (lr * li) / 2)) edge++;
      // bulb: c = −1 + λ/4
      if (check(-1 + lr / 4, li / 4)) edge++;
    }
    expect(edge).toBeGreaterThan(3900); // the edge points are indeed in the region (as floats)
    expect(points).toBeGreaterThan(10_000);
    expect(notCycled).toBe(0);
    expect(worst).toBeLessThan(3); // |z| < 1.74 < 2 (the bound for exact orbits: 1.725; measured: 1.249, z_1 = c)
    expect(worst).toBeGreaterThan(1.5); // the check sees the bulb's wide orbits (c ≈ −1.245)
  });

  it('the points just outside the region and the set around it are iterated: c = −2 and c = 1/4 are not skipped', () => {
    expect(insideCardioidOrBulb(-2, 0)).toBe(false);
    expect(insideCardioidOrBulb(-1.25, 0)).toBe(false);
    expect(insideCardioidOrBulb(0.25, 0)).toBe(false);
    expect(insideCardioidOrBulb(-0.75, 0)).toBe(false);
    expect(insideCardioidOrBulb(-1.24, 0)).toBe(true);
  });
});

describe('the fast kernel at eps = 2 gives the procedure’s k pixel for pixel', () => {
  it('on strips across the edges of the cardioid and the bulb, with long orbits', () => {
    const strips: [number, number, number, number][] = [
      [0.24, 0.26, -0.02, 0.02], // the cusp c = 1/4
      [-0.76, -0.74, -0.02, 0.02], // cardioid meets the bulb
      [-1.26, -1.24, -0.02, 0.02], // left end of the bulb
      [-1.01, -0.99, 0.23, 0.26], // top of the bulb
      [-0.2, 0.0, 0.6, 0.7], // top of the cardioid
      [0.3, 0.4, 0.3, 0.6],
      [-2.01, -1.99, -0.01, 0.01], // c = −2, where |z_n| = 2 exactly
    ];
    for (const eps of [2, 2.05]) {
      for (const [u0, u1, v0, v1] of strips) {
        const v = mandel(eps, 2000, u0, u1, v0, v1, 80, 60);
        expect(differing(renderPlain(v), renderFast(v)), `eps ${eps}, ${u0}..${u1} × ${v0}..${v1}`).toBe(0);
      }
    }
  });

  it('on the whole set and on views that cover the region’s edge, eps = 2 and 2 … 2.11', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.constant(2), fc.double({ min: 2, max: 2.11, noNaN: true })),
        fc.integer({ min: 100, max: 1500 }),
        fc.constantFrom<[number, number, number, number]>(
          [-2.1, 0.6, -1.2, 1.2], // the whole set
          [-1.3, -0.7, -0.3, 0.3], // the bulb
          [-0.8, 0.3, -0.8, 0.8], // the cardioid
        ),
        (eps, m, [u0, u1, v0, v1]) =>
          differing(renderPlain(mandel(eps, m, u0, u1, v0, v1, 61, 53)), renderFast(mandel(eps, m, u0, u1, v0, v1, 61, 53))) === 0,
      ),
      { numRuns: 15 },
    );
  });

  it('just below eps = 2 (no skip) too, and the iteration count stays the procedure’s', () => {
    for (const eps of [prevDouble(2), 1.9, 1.2]) {
      const v = mandel(eps, 500, -2.1, 0.6, -1.2, 1.2, 61, 53);
      expect(differing(renderPlain(v), renderFast(v)), `eps ${eps}`).toBe(0);
    }
    // c = −0.7 is in the cardioid and skipped from eps = 2, but at eps 0.7 its z_1 = −0.7 escapes
    expect(renderFast(mandel(0.7, 50, -0.7, -0.6, 0, 0.1, 1, 1))[0]).toBe(0);
    const v = mandel(2, 1000, -2.5, 1, -1, 1, 96, 54);
    const plain = renderPlain(v);
    const fast = new Uint32Array(plain.length);
    expect(renderTile(v, { x: 0, y: 0, w: v.width, h: v.height }, fast)).toBe(procedureIterations(plain));
    expect(differing(plain, fast)).toBe(0);
  });
});
