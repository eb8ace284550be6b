import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import {
  BezierCurve,
  BEZIER_METHODS,
  bernstein,
  bernsteinBasis,
  binomialRow,
  bezierCurve,
  bezierPoint,
  controlVectors,
  maxMethodDifference,
  tValues,
  weightFunction,
  weightFunctions,
} from '../../../src/geometry/bezier.ts';
import { expectClose } from '../../test-utils.ts';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const point3 = fc.tuple(coord, coord, coord);
/** Control polygons of degree 1 to 40. */
const polygon = fc.array(point3, { minLength: 2, maxLength: 41 });
const unitT = fc.double({ min: 0, max: 1, noNaN: true });

describe("the assignment's cubic weight functions (6.2)", () => {
  it('b0,3 = (1-t)^3, b1,3 = 3t(1-t)^2, b2,3 = 3t^2(1-t), b3,3 = t^3', () => {
    fc.assert(
      fc.property(unitT, (t) => {
        const s = 1 - t;
        expectClose(
          [0, 1, 2, 3].map((i) => bernstein(i, 3, t)),
          [s ** 3, 3 * t * s * s, 3 * t * t * s, t ** 3],
          1e-14,
        );
      }),
    );
  });
  it('b_{i,n} is zero outside 0 ≤ i ≤ n', () => {
    expect(bernstein(-1, 3, 0.5)).toBe(0);
    expect(bernstein(4, 3, 0.5)).toBe(0);
  });
});

describe('binomials without factorials', () => {
  const exact = (n: number, k: number) => {
    let c = 1n;
    for (let i = 1n; i <= BigInt(k); i++) c = (c * (BigInt(n) - i + 1n)) / i;
    return c;
  };
  it('the Pascal row of degree 40 is exact (40! would not fit a double exactly)', () => {
    const row = binomialRow(40);
    for (let k = 0; k <= 40; k++) expect(BigInt(row[k])).toBe(exact(40, k));
  });
  it('degree 1000 is finite and within rounding of the exact value', () => {
    const row = binomialRow(1000);
    const e = Number(exact(1000, 500));
    expect(Number.isFinite(row[500])).toBe(true);
    expect(Math.abs(row[500] - e) / e).toBeLessThan(1e-12);
  });
});

describe('the recursion (3) for the weight functions f_{i,n}', () => {
  it('has the base cases f0,0 = 1, f_{k+1,k} = 0, f_{-1,k} = 1', () => {
    fc.assert(
      fc.property(unitT, fc.integer({ min: 0, max: 40 }), (t, k) => {
        expect(weightFunction(0, 0, t)).toBe(1);
        expect(weightFunction(k + 1, k, t)).toBe(0);
        expect(weightFunction(-1, k, t)).toBe(1);
      }),
    );
  });
  it('gives f_{0,n} = 1, f_{1,n} = 1 − (1−t)^n (formula 2 with Φ_n) and f_{n,n} = t^n', () => {
    fc.assert(
      fc.property(unitT, fc.integer({ min: 1, max: 40 }), (t, n) => {
        const f = weightFunctions(n, t, new Float64Array(n + 1));
        expectClose(f[0], 1, 1e-14);
        expectClose(f[1], 1 - (1 - t) ** n, 1e-13);
        expectClose(f[n], t ** n, 1e-13);
      }),
    );
  });
  it('f_{i,n} is the sum of b_{j,n} for j ≥ i (so formula 1 equals formula 4)', () => {
    fc.assert(
      fc.property(unitT, fc.integer({ min: 1, max: 40 }), (t, n) => {
        const f = weightFunctions(n, t, new Float64Array(n + 1));
        const b = bernsteinBasis(n, t, new Float64Array(n + 1));
        let tail = 0;
        for (let i = n; i >= 0; i--) {
          tail += b[i];
          expectClose(f[i], tail, 1e-12);
        }
      }),
    );
  });
  it('the vectors a_i of formula (1) run between the control points, a_0 = r_0', () => {
    expect(
      Array.from(
        controlVectors([
          [1, 2, 3],
          [4, 6, 3],
          [4, 6, 0],
        ]),
      ),
    ).toEqual([1, 2, 3, 3, 4, 0, 0, 0, -3]);
  });
});

describe('the three evaluation methods', () => {
  it('agree to 1e-9 on random curves up to degree 40', () => {
    fc.assert(
      fc.property(polygon, unitT, (pts, t) => {
        const curve = new BezierCurve(pts);
        const p = BEZIER_METHODS.map((m) => {
          const out = [0, 0, 0];
          curve.point(t, m, out);
          return out;
        });
        expectClose(p[1], p[0], 1e-9);
        expectClose(p[2], p[0], 1e-9);
      }),
      { numRuns: 300 },
    );
  });
  it('pass through the first and the last control point', () => {
    fc.assert(
      fc.property(polygon, (pts) => {
        for (const m of BEZIER_METHODS) {
          expectClose(bezierPoint(pts, 0, m), pts[0], 1e-12);
          expectClose(bezierPoint(pts, 1, m), pts[pts.length - 1], 1e-12);
        }
      }),
    );
  });
  it('a straight control polygon with equal spacing gives the point at t along it', () => {
    const pts = [0, 1, 2, 3, 4, 5].map((i) => [i, 2 * i, -i]);
    for (const m of BEZIER_METHODS) expectClose(bezierPoint(pts, 0.3, m), [1.5, 3, -1.5], 1e-12);
  });
  it('maxMethodDifference reports only rounding noise for a degree-40 curve', () => {
    const pts = Array.from({ length: 41 }, (_, i) => [Math.cos(i), Math.sin(3 * i) * 5, i % 7]);
    const d = maxMethodDifference(new BezierCurve(pts), tValues(0.01));
    expect(d).toBeLessThan(1e-9);
    expect(d).toBeGreaterThanOrEqual(0);
  });
  it('stay finite and a partition of unity at degree 1000 and 3000 (no factorial overflow)', () => {
    for (const n of [1000, 3000]) {
      for (const t of [0, 1e-3, 0.37, 0.5, 0.999, 1]) {
        const b = bernsteinBasis(n, t, new Float64Array(n + 1));
        const f = weightFunctions(n, t, new Float64Array(n + 1));
        let sum = 0;
        for (let i = 0; i <= n; i++) {
          expect(Number.isFinite(b[i])).toBe(true);
          sum += b[i];
        }
        expectClose(sum, 1, 1e-9);
        expectClose(f[0], 1, 1e-12);
      }
      const pts = Array.from({ length: n + 1 }, (_, i) => [Math.sin(i), Math.cos(i * 0.7), (i % 11) - 5]);
      const curve = new BezierCurve(pts);
      for (const t of [0.1, 0.5, 0.83]) {
        const p = BEZIER_METHODS.map((m) => {
          const o = [0, 0, 0];
          curve.point(t, m, o);
          return o;
        });
        expectClose(p[1], p[2], 1e-9);
        expectClose(p[0], p[2], 1e-9);
      }
    }
  });
});

describe('the values of t', () => {
  it("with the assignment's step 0.01 are 0, 0.01, …, 1: 101 values, 1 exactly once", () => {
    const t = tValues();
    expect(t.length).toBe(101);
    expect(t[0]).toBe(0);
    expect(t[100]).toBe(1);
    expect(Array.from(t).filter((x) => x === 1).length).toBe(1);
    expectClose(t[37], 0.37, 1e-15);
  });
  it('end with 1 also when 1 is no multiple of the step', () => {
    expectClose(Array.from(tValues(0.3)), [0, 0.3, 0.6, 0.9, 1], 1e-15);
    expect(Array.from(tValues(1))).toEqual([0, 1]);
  });
  it('are increasing, start at 0 and end at exactly 1 for any step in (0, 1]', () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-3, max: 1, noNaN: true }), (step) => {
        const t = tValues(step);
        expect(t[0]).toBe(0);
        expect(t[t.length - 1]).toBe(1);
        for (let k = 1; k < t.length; k++) expect(t[k]).toBeGreaterThan(t[k - 1]);
        for (let k = 1; k < t.length - 1; k++) expectClose(t[k] - t[k - 1], step, 1e-9);
        expect(t[t.length - 1] - t[t.length - 2]).toBeLessThanOrEqual(step * (1 + 1e-9));
      }),
    );
  });
  it('refuse a step outside (0, 1]', () => {
    for (const s of [0, -0.1, 1.5, NaN, Infinity, 1e-320, 1e-7]) expect(() => tValues(s)).toThrow(/step/);
  });
  it('bezierCurve samples every t and needs two control points', () => {
    const c = bezierCurve(
      [
        [0, 0],
        [1, 1],
      ],
      0.25,
    );
    expectClose(
      c,
      [
        [0, 0, 0],
        [0.25, 0.25, 0],
        [0.5, 0.5, 0],
        [0.75, 0.75, 0],
        [1, 1, 0],
      ],
      1e-15,
    );
    expect(() => bezierCurve([[0, 0, 0]])).toThrow(/two control points/);
  });
});
