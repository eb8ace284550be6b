// The keyboard of #/body: moving the test point V with the arrows and Page Up / Down.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { moveTestPoint, testStep, AXES } from '../../../src/labs/body/keys.ts';

describe('#/body: moving V with the keys', () => {
  it('the step is a power of ten near 1/100 of the body', () => {
    expect(testStep([1, 1, 1])).toBeCloseTo(0.01, 15);
    expect(testStep([2, 0.5, 30])).toBeCloseTo(0.1, 15);
    expect(testStep([0, 0, 0])).toBe(0.01);
  });
  it('arrows move along the drawn axes, Page Up / Down along the dropped one, on the step grid', () => {
    expect(moveTestPoint([0.5, 0.5, 0.5], [1, 0, 0], 'z', 0.01)).toEqual([0.51, 0.5, 0.5]);
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, -10, 0], 'z', 0.01)).toEqual([0.5, 0.4, 0.5]);
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, 1, 0], 'y', 0.01)).toEqual([0.5, 0.5, 0.51]); // y = 0 drawing: up is z
    expect(moveTestPoint([0.5, 0.5, 0.5], [0, 0, 1], 'x', 0.01)).toEqual([0.51, 0.5, 0.5]); // x dropped
    expect(moveTestPoint([0.123, 0, 0], [1, 0, 0], 'z', 0.01)).toEqual([0.13, 0, 0]);
  });
  it('property: n presses then n presses back return to the grid point; the result stays finite', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('x', 'y', 'z') as fc.Arbitrary<'x' | 'y' | 'z'>,
        fc.integer({ min: -500, max: 500 }),
        fc.integer({ min: -50, max: 50 }),
        fc.integer({ min: 0, max: 2 }),
        (axis, start, n, k) => {
          const step = 0.01,
            v = [start * step, start * step, start * step];
          const d: [number, number, number] = [0, 0, 0];
          d[k] = n;
          const there = moveTestPoint(v, d, axis, step);
          expect(there[AXES[axis][k]]).toBeCloseTo((start + n) * step, 12);
          d[k] = -n;
          const back = moveTestPoint(there, d, axis, step);
          back.forEach((x, i) => expect(x).toBeCloseTo(v[i], 12));
        },
      ),
    );
  });
});
