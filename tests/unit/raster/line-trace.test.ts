import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { bresenham } from '../../../src/raster/line.ts';
import { bresenhamFloat } from '../../../src/raster/line-float.ts';
import { bresenhamTrace, bresenhamFloatTrace, type LineTrace } from '../../../src/raster/line-trace.ts';

type Plotter = typeof bresenham;
const collect = (f: Plotter, x1: number, y1: number, x2: number, y2: number) => {
  const out: [number, number][] = [];
  f(x1, y1, x2, y2, (x, y) => out.push([x, y]));
  return out;
};
const coord = fc.integer({ min: -60, max: 60 });
const line = fc.tuple(coord, coord, coord, coord);

/** The checks every trace must pass: one step per pixel, at that pixel; stepped says what the next pixel does. */
function traceProblem(tr: LineTrace): string | null {
  if (tr.steps.length !== tr.pixels.length) return `${tr.steps.length} steps for ${tr.pixels.length} pixels`;
  for (let i = 0; i < tr.steps.length; i++) {
    const s = tr.steps[i];
    if (s.x !== tr.pixels[i][0] || s.y !== tr.pixels[i][1]) return `step ${i} is at ${s.x},${s.y}, pixel ${tr.pixels[i]}`;
    if (i + 1 < tr.steps.length) {
      const next = tr.pixels[i + 1];
      const want = s.stepped ? s.diagonal : s.straight;
      if (next[0] !== want[0] || next[1] !== want[1]) return `step ${i}: stepped=${s.stepped} but the next pixel is ${next}`;
      if (tr.steps[i + 1].d !== s.dAfter) return `step ${i}: dAfter ${s.dAfter} is not the next d ${tr.steps[i + 1].d}`;
    }
  }
  return null;
}

describe('bresenhamTrace', () => {
  it('draws the same pixels as bresenham, in the same order, for many lines', () => {
    fc.assert(
      fc.property(line, ([x1, y1, x2, y2]) => {
        const tr = bresenhamTrace(x1, y1, x2, y2);
        expect(tr.pixels).toEqual(collect(bresenham, x1, y1, x2, y2));
        expect(traceProblem(tr)).toBeNull();
      }),
      { numRuns: 400 },
    );
  });

  it('d is e = 2·|dy|·(i+1) − 2·|dx|·(minor steps so far) − |dx| (x-major; swapped when y-major), recomputed from its definition', () => {
    for (const [x1, y1, x2, y2] of [
      [10, 10, 200, 100],
      [0, 0, 7, 3],
      [5, 5, -3, 9],
      [2, 1, 4, 9],
      [0, 0, -4, -11],
      [3, 3, 3, 3],
    ]) {
      const tr = bresenhamTrace(x1, y1, x2, y2);
      const dx = Math.abs(x2 - x1),
        dy = Math.abs(y2 - y1);
      const xMajor = dx >= dy;
      expect(tr.major).toBe(xMajor ? 'x' : 'y');
      const [n, m] = xMajor ? [dx, dy] : [dy, dx];
      tr.steps.forEach((s, i) => {
        const minorDone = xMajor ? Math.abs(s.y - y1) : Math.abs(s.x - x1);
        expect(s.d).toBe(2 * m * (i + 1) - 2 * n * minorDone - n);
        // d1, d2: distances of the ideal line from the two candidates at the next major coordinate
        if (n > 0) {
          const next = i + 1;
          const ideal = xMajor
            ? y1 + ((y2 - y1) * next * Math.sign(x2 - x1)) / (x2 - x1)
            : x1 + ((x2 - x1) * next * Math.sign(y2 - y1)) / (y2 - y1);
          const [a, b] = xMajor ? [s.straight[1], s.diagonal[1]] : [s.straight[0], s.diagonal[0]];
          expect(s.d1).toBeCloseTo(Math.abs(ideal - a), 12);
          expect(s.d2).toBeCloseTo(Math.abs(ideal - b), 12);
        }
        // the nearer candidate is taken; at a tie d is 0 and the tie rule decides
        if (s.d !== 0 && i < n) expect(s.stepped).toBe(s.d2! < s.d1!);
      });
    }
  });

  it('the first step of (10,10) → (200,100) by hand: e = 2·90 − 190 = −10, no step; then e = 170', () => {
    const s = bresenhamTrace(10, 10, 200, 100).steps;
    expect(s[0]).toMatchObject({ x: 10, y: 10, d: -10, stepped: false, dAfter: 170, straight: [11, 10], diagonal: [11, 11] });
    expect(s[0].d1).toBeCloseTo(90 / 190, 12);
    expect(s[1]).toMatchObject({ x: 11, y: 10, d: 170, stepped: true, dAfter: 170 - 380 + 180 });
  });
});

describe('bresenhamFloatTrace', () => {
  it('draws the same pixels as bresenhamFloat for many lines, also where the procedure breaks', () => {
    fc.assert(
      fc.property(line, ([x1, y1, x2, y2]) => {
        const tr = bresenhamFloatTrace(x1, y1, x2, y2);
        expect(tr.pixels).toEqual(collect(bresenhamFloat, x1, y1, x2, y2));
        expect(traceProblem(tr)).toBeNull();
      }),
      { numRuns: 400 },
    );
  });

  it('d is the D of 2.6.1: D = y0/x0 − 0.5, minus 1 after a step, plus y0/x0 after every pixel', () => {
    for (const [x1, y1, x2, y2] of [
      [10, 10, 200, 100],
      [0, 0, 7, 3],
      [0, 0, 5, 20],
      [0, 0, 6, -2],
    ]) {
      const tr = bresenhamFloatTrace(x1, y1, x2, y2);
      const m = (y2 - y1) / (x2 - x1);
      let D = m - 0.5;
      tr.steps.forEach((s) => {
        expect(s.d).toBe(D);
        expect(s.stepped).toBe(D > 0);
        if (D > 0) D -= 1;
        D += m;
        expect(s.dAfter).toBe(D);
        // and D + 0.5 is (within rounding) the ideal line's height over the current row at x + 1
        expect(s.d! + 0.5).toBeCloseTo(y1 + m * (s.x + 1 - x1) - s.y, 9);
      });
    }
  });

  it('a line going left draws nothing; a vertical line one pixel with no D', () => {
    expect(bresenhamFloatTrace(5, 0, 0, 3).steps).toEqual([]);
    const v = bresenhamFloatTrace(2, 2, 2, 9);
    expect(v.pixels).toEqual([[2, 2]]);
    expect(v.steps[0]).toMatchObject({ d: null, dAfter: null, stepped: false });
  });
});
