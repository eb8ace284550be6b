import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { escapeOrbit } from '../../../src/fractal/orbit.ts';
import { escapeCount } from '../../../src/fractal/escape.ts';

const c = fc.double({ min: -2.5, max: 2.5, noNaN: true });

describe('escapeOrbit', () => {
  it('k equals escapeCount for many points, Mandelbrot and Julia; k + 2 points; the last the first outside eps unless k = m', () => {
    fc.assert(
      fc.property(c, c, c, c, fc.constantFrom(2, 4, 100), fc.integer({ min: 1, max: 60 }), (cr, ci, zr, zi, eps, m) => {
        for (const [z0r, z0i] of [
          [0, 0],
          [zr, zi],
        ]) {
          const o = escapeOrbit(cr, ci, z0r, z0i, eps, m);
          expect(o.k).toBe(escapeCount(cr, ci, z0r, z0i, eps, m));
          expect(o.orbit.length).toBe(o.k + 2);
          expect(o.orbit[0]).toEqual([z0r, z0i]);
          const abs = o.orbit.map(([a, b]) => Math.sqrt(a * a + b * b));
          // z_1 … z_k inside the circle (the loop went on), z_{k+1} outside unless k = m
          for (let j = 1; j <= o.k; j++) expect(abs[j]).toBeLessThan(eps);
          if (o.k < m) expect(abs[o.k + 1] >= eps || Number.isNaN(abs[o.k + 1])).toBe(true);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('each z is z² + c of the one before (formula 2), by hand for c = 0.3 + 0.5i', () => {
    const { k, orbit } = escapeOrbit(0.3, 0.5, 0, 0, 100, 16);
    expect(orbit[1]).toEqual([0.3, 0.5]);
    expect(orbit[2][0]).toBeCloseTo(0.09 - 0.25 + 0.3, 15);
    expect(orbit[2][1]).toBeCloseTo(2 * 0.3 * 0.5 + 0.5, 15);
    for (let j = 1; j < orbit.length; j++) {
      const [a, b] = orbit[j - 1];
      expect(orbit[j][0]).toBeCloseTo(a * a - b * b + 0.3, 12);
      expect(orbit[j][1]).toBeCloseTo(2 * a * b + 0.5, 12);
    }
    expect(k).toBe(16);
  });

  it('k = m: z_1 … z_m+1 are computed (m + 2 points), and z_m+1 may already be outside', () => {
    // c = 2: z = 0, 2, 6, 38 … with eps = 10 and m = 2 the loop stops at k = 2 after computing z_3 = 38
    const o = escapeOrbit(2, 0, 0, 0, 10, 2);
    expect(o.k).toBe(2);
    expect(o.orbit).toEqual([
      [0, 0],
      [2, 0],
      [6, 0],
      [38, 0],
    ]);
    expect(escapeCount(2, 0, 0, 0, 10, 2)).toBe(2);
    // an escape at the first step: k = 0, z_0 and z_1
    expect(escapeOrbit(200, 0, 0, 0, 100, 16)).toEqual({
      k: 0,
      orbit: [
        [0, 0],
        [200, 0],
      ],
    });
  });
});
