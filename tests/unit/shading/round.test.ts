// roundHalfUp (src/shading/round.ts) is Math.round, bit for bit: on the values the frame rounds
// (snapped window coordinates, intensities), at every half and next to it, around zero (the sign
// of a zero result), near 2^52 and 2^53, and on NaN and the infinities.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { roundHalfUp } from '../../../src/shading/round.ts';

const same = (x: number): void => expect(Object.is(roundHalfUp(x), Math.round(x)), `x = ${x}`).toBe(true);

describe('roundHalfUp equals Math.round', () => {
  it('on special values, halves and their neighbours', () => {
    const specials = [0, -0, NaN, Infinity, -Infinity, Number.MIN_VALUE, -Number.MIN_VALUE, Number.MAX_VALUE, -Number.MAX_VALUE];
    for (const x of specials) same(x);
    for (let k = -2000; k <= 2000; k++) {
      const h = k + 0.5;
      for (const x of [h, k, k + 0.25, k + 0.75]) {
        same(x);
        // the neighbours one unit in the last place either side
        const up = x + Math.abs(x) * Number.EPSILON || Number.MIN_VALUE,
          down = x - Math.abs(x) * Number.EPSILON || -Number.MIN_VALUE;
        same(up);
        same(down);
      }
    }
    same(0.49999999999999994); // 0.5 − 2⁻⁵⁴: x + 0.5 rounds to 1, Math.round gives 0
    same(-0.49999999999999994);
    same(-0.3); // −0
    same(-0.5); // −0
    for (const p of [2 ** 52, 2 ** 53])
      for (let d = -4; d <= 4; d++) {
        same(p + d);
        same(-(p + d));
        same(p + d + 0.5);
        same(-(p + d + 0.5));
      }
  });

  it('on random doubles of every size and on window-sized values', () => {
    fc.assert(
      fc.property(fc.double(), (x) => Object.is(roundHalfUp(x), Math.round(x))),
      { numRuns: 20000 },
    );
    fc.assert(
      fc.property(fc.double({ min: -1e7, max: 1e7, noNaN: true }), (x) => Object.is(roundHalfUp(x), Math.round(x))),
      { numRuns: 20000 },
    );
    fc.assert(
      fc.property(fc.double({ min: -2, max: 2, noNaN: true }), (x) => Object.is(roundHalfUp(x), Math.round(x))),
      { numRuns: 20000 },
    );
  });
});
