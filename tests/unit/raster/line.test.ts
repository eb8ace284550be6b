import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { bresenham, drawLine, linePixels } from '../../../src/raster/line.ts';
import { bresenhamFloat, floatProcedureLimit } from '../../../src/raster/line-float.ts';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';

const collect = (x1: number, y1: number, x2: number, y2: number, f = bresenham) => {
  const out: [number, number][] = [];
  f(x1, y1, x2, y2, (x, y) => out.push([x, y]));
  return out;
};
const key = (p: readonly number[]) => `${p[0]},${p[1]}`;

/** The first property the line breaks, or null; checked with plain code (expect per pixel is slow). */
function lineProblem(x1: number, y1: number, x2: number, y2: number, px: [number, number][]): string | null {
  const dx = x2 - x1,
    dy = y2 - y1;
  const major = Math.max(Math.abs(dx), Math.abs(dy));
  if (px.length !== major + 1) return `${px.length} pixels, not max(|dx|,|dy|)+1 = ${major + 1}`;
  if (key(px[0]) !== key([x1, y1])) return `first pixel ${key(px[0])} is not V1`;
  if (key(px[px.length - 1]) !== key([x2, y2])) return `last pixel ${key(px[px.length - 1])} is not V2`;
  const xMajor = Math.abs(dx) >= Math.abs(dy);
  for (let i = 0; i < px.length; i++) {
    const [x, y] = px[i];
    // one pixel per step of the major axis, in order from V1
    if (xMajor ? x !== x1 + i * Math.sign(dx) : y !== y1 + i * Math.sign(dy)) return `pixel ${i} (${key(px[i])}) is not one major step on`;
    // within half a pixel of the ideal line, measured along the minor axis
    if (major > 0) {
      const off = xMajor ? Math.abs(y - (y1 + (dy * (x - x1)) / dx)) : Math.abs(x - (x1 + (dx * (y - y1)) / dy));
      if (off > 0.5) return `pixel ${key(px[i])} is ${off} from the ideal line`;
    }
  }
  return null;
}
function checkLine(x1: number, y1: number, x2: number, y2: number) {
  const px = collect(x1, y1, x2, y2);
  expect(lineProblem(x1, y1, x2, y2, px), `line (${x1},${y1}) → (${x2},${y2})`).toBeNull();
  return px;
}

describe('integer Bresenham (2.7)', () => {
  it('draws the assignment example (10,10) → (200,100) with 191 pixels, both ends included', () => {
    const px = checkLine(10, 10, 200, 100);
    expect(px.length).toBe(191);
    expect(px[1]).toEqual([11, 10]); // slope 90/190 < 0.5: the second pixel stays on row 10
  });

  it('holds for thousands of random lines in every octant', () => {
    const octants = new Array(8).fill(0);
    fc.assert(
      fc.property(
        fc.integer({ min: -300, max: 300 }),
        fc.integer({ min: -300, max: 300 }),
        fc.integer({ min: -300, max: 300 }),
        fc.integer({ min: -300, max: 300 }),
        (x1, y1, x2, y2) => {
          const dx = x2 - x1,
            dy = y2 - y1;
          octants[(dx >= 0 ? 0 : 4) + (dy >= 0 ? 0 : 2) + (Math.abs(dx) >= Math.abs(dy) ? 0 : 1)]++;
          checkLine(x1, y1, x2, y2);
        },
      ),
      { numRuns: 4000 },
    );
    for (const n of octants) expect(n).toBeGreaterThan(200);
  });

  it('handles horizontal, vertical, 45° and single-point lines in both directions', () => {
    for (const [x1, y1, x2, y2] of [
      [0, 5, 9, 5],
      [9, 5, 0, 5],
      [3, 0, 3, 12],
      [3, 12, 3, 0],
      [0, 0, 7, 7],
      [7, 7, 0, 0],
      [0, 7, 7, 0],
      [7, 0, 0, 7],
      [4, 4, 4, 4],
    ]) {
      const px = checkLine(x1, y1, x2, y2);
      if (y1 === y2) expect(px.every(([, y]) => y === y1)).toBe(true);
      if (x1 === x2) expect(px.every(([x]) => x === x1)).toBe(true);
      if (Math.abs(x2 - x1) === Math.abs(y2 - y1)) px.forEach(([x, y]) => expect(Math.abs(x - x1)).toBe(Math.abs(y - y1)));
    }
    expect(collect(4, 4, 4, 4)).toEqual([[4, 4]]);
  });

  it('gives the same set V2 → V1 as V1 → V2, with ties going to the pixel left of the line', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -60, max: 60 }),
        fc.integer({ min: -60, max: 60 }),
        fc.integer({ min: -60, max: 60 }),
        fc.integer({ min: -60, max: 60 }),
        (x1, y1, x2, y2) => {
          const a = collect(x1, y1, x2, y2).map(key).sort();
          const b = collect(x2, y2, x1, y1).map(key).sort();
          expect(b).toEqual(a);
        },
      ),
      { numRuns: 3000 },
    );
    // (0,0) → (2,1): at x = 1 the ideal y is 0.5, a tie: the upper pixel is left of a rising line.
    expect(collect(0, 0, 2, 1)[1]).toEqual([1, 1]);
    expect(collect(2, 1, 0, 0)[1]).toEqual([1, 1]);
    // (0,1) → (2,0), falling: the lower pixel is left of the line.
    expect(collect(0, 1, 2, 0)[1]).toEqual([1, 0]);
    expect(collect(2, 0, 0, 1)[1]).toEqual([1, 0]);
    // (0,0) → (1,2): at y = 1 the ideal x is 0.5, a tie: the left pixel.
    expect(collect(0, 0, 1, 2)[1]).toEqual([0, 1]);
    expect(collect(1, 2, 0, 0)[1]).toEqual([0, 1]);
  });

  it('linePixels and drawLine give the same pixels as bresenham, clipped to the framebuffer', () => {
    const ink = rgba(255, 0, 0);
    fc.assert(
      fc.property(
        fc.integer({ min: -20, max: 60 }),
        fc.integer({ min: -20, max: 50 }),
        fc.integer({ min: -20, max: 60 }),
        fc.integer({ min: -20, max: 50 }),
        (x1, y1, x2, y2) => {
          const fb = new Framebuffer(40, 30);
          drawLine(fb, x1, y1, x2, y2, ink);
          const expected = collect(x1, y1, x2, y2)
            .filter(([x, y]) => fb.inside(x, y))
            .map(key);
          expect(fb.pixelsOf(ink).map(key).sort()).toEqual([...new Set(expected)].sort());
          const flat = linePixels(x1, y1, x2, y2);
          expect(Array.from(flat)).toEqual(collect(x1, y1, x2, y2).flat());
        },
      ),
      { numRuns: 1500 },
    );
  });
});

describe("the assignment's floating-point procedure (2.6.1)", () => {
  it('is right for lines of 0–45°: same count, both ends, within half a pixel', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 200 }),
        fc.integer({ min: 0, max: 200 }),
        fc.integer({ min: 1, max: 200 }),
        fc.integer({ min: 0, max: 200 }),
        (x1, y1, dx, dyRaw) => {
          const dy = Math.min(dx, dyRaw);
          expect(floatProcedureLimit(x1, y1, x1 + dx, y1 + dy)).toBeNull();
          const px = collect(x1, y1, x1 + dx, y1 + dy, bresenhamFloat);
          expect(px.length).toBe(dx + 1);
          expect(px[px.length - 1]).toEqual([x1 + dx, y1 + dy]);
          const worst = Math.max(...px.map(([x, y]) => Math.abs(y - (y1 + (dy * (x - x1)) / dx))));
          expect(worst).toBeLessThanOrEqual(0.5 + 1e-9);
        },
      ),
      { numRuns: 1500 },
    );
  });

  it('breaks outside 0–45°, and says why', () => {
    const steep = collect(0, 0, 10, 40, bresenhamFloat);
    expect(steep.length).toBe(11);
    expect(steep[steep.length - 1]).not.toEqual([10, 40]);
    expect(floatProcedureLimit(0, 0, 10, 40)).toMatch(/steeper/);
    expect(collect(10, 0, 0, 5, bresenhamFloat)).toEqual([]);
    expect(floatProcedureLimit(10, 0, 0, 5)).toMatch(/does not go right/);
    const down = collect(0, 10, 20, 0, bresenhamFloat);
    expect(down.every(([, y]) => y === 10)).toBe(true);
    expect(floatProcedureLimit(0, 10, 20, 0)).toMatch(/goes down/);
  });

  it('sends ties down (D > 0 is strict) where the integer version takes the pixel left of the line', () => {
    expect(collect(0, 0, 2, 1, bresenhamFloat)[1]).toEqual([1, 0]);
    expect(collect(0, 0, 2, 1)[1]).toEqual([1, 1]);
  });
});
