// A c picked on the Mandelbrot view is the shortest decimal that maps back to
// the picked pixel, not formula (1)'s float noise.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { shortestInPixel } from '../../../src/fractal/pick.ts';

describe('shortestInPixel', () => {
  it('pixel 384 of the default view [-1.5, 0.5] at 480 wide is 0.1, not 0.10000000000000009', () => {
    expect((2 / 480) * 384 - 1.5).toBe(0.10000000000000009); // what formula (1) gives in float64
    expect(shortestInPixel(-1.5, 0.5, 480, 384)).toBe(0.1);
    expect(shortestInPixel(-1.5, 0.5, 480, 1)).toBe(-1.496); // -1.4958333…: -1.496 is the nearest 3-decimal value in the pixel;
    expect(shortestInPixel(-1.5, 0.5, 480, 60)).toBe(-1.25);
    expect(shortestInPixel(-1, 1, 480, 240)).toBe(0);
  });
  it('property: the result maps back to the same pixel and has no more digits than formula (1)’s value', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: 1e-9, max: 1e3, noNaN: true }),
        fc.integer({ min: 1, max: 2048 }),
        fc.nat(),
        (min, span, n, r) => {
          const max = min + Math.max(span, Math.abs(min) * 1e-6),
            i = r % n; // pixels float64 can tell apart
          const step = (max - min) / n,
            own = step * i + min;
          const v = shortestInPixel(min, max, n, i);
          expect(Number.isFinite(v)).toBe(true);
          expect(Math.abs(v - own)).toBeLessThan(step / 2);
          expect(Math.round((v - min) / step) + 0).toBe(i);
          expect(String(v).replace(/^-/, '').length).toBeLessThanOrEqual(String(own).replace(/^-/, '').length);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
