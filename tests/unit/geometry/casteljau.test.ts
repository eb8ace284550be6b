import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { casteljauLevels } from '../../../src/geometry/casteljau.ts';
import { bezierPoint } from '../../../src/geometry/bezier.ts';
import { expectClose } from '../../test-utils.ts';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const polygon = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 9 });
const t01 = fc.double({ min: 0, max: 1, noNaN: true });

describe('casteljauLevels', () => {
  it('by hand: (0,0) (1,2) (3,2) (4,0) at t = 0.25', () => {
    const L = casteljauLevels(
      [
        [0, 0, 0],
        [1, 2, 0],
        [3, 2, 0],
        [4, 0, 0],
      ],
      0.25,
    );
    expect(L.map((l) => l.length)).toEqual([4, 3, 2, 1]);
    expect(L[1]).toEqual([
      [0.25, 0.5, 0],
      [1.5, 2, 0],
      [3.25, 1.5, 0],
    ]);
    expect(L[3]).toEqual([[0.90625, 1.125, 0]]);
  });

  it('level 0 is the polygon; each level (1 − t)·P_i + t·P_i+1 of the one before; the last is p(t)', () => {
    fc.assert(
      fc.property(polygon, t01, (pts, t) => {
        const L = casteljauLevels(pts, t);
        expect(L.length).toBe(pts.length);
        expect(L[0]).toEqual(pts);
        for (let j = 1; j < L.length; j++) {
          expect(L[j].length).toBe(pts.length - j);
          L[j].forEach((p, i) =>
            expectClose(
              p,
              [0, 1, 2].map((c) => (1 - t) * L[j - 1][i][c] + t * L[j - 1][i + 1][c]),
              1e-9,
            ),
          );
        }
        expect(L[L.length - 1][0]).toEqual(bezierPoint(pts, t, 'casteljau'));
        expectClose(L[L.length - 1][0], bezierPoint(pts, t, 'bernstein'), 1e-8 * 100);
      }),
      { numRuns: 200 },
    );
  });

  it('t = 0 and t = 1 give the end points; 2D points get z = 0', () => {
    const pts = [
      [1, 2],
      [5, -1],
      [7, 7],
    ];
    expect(casteljauLevels(pts, 0).at(-1)).toEqual([[1, 2, 0]]);
    expect(casteljauLevels(pts, 1).at(-1)).toEqual([[7, 7, 0]]);
  });
});
