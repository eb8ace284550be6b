// The check of lab 6 held against right and deliberately broken solutions (written here, not in the app).
import { describe, expect, it } from 'vitest';
import { checkCode } from '../../check-utils.ts';

/** Formulas (4) and (5) with factorials; BINOMIAL is replaced by the broken versions. */
const BERNSTEIN = `
function fact(k) { var f = 1; for (var i = 2; i <= k; i++) f *= i; return f; }
function bezier(points, t) {
  var n = points.length - 1, p = [0, 0, 0];
  for (var i = 0; i <= n; i++) {
    var b = BINOMIAL * Math.pow(t, i) * Math.pow(1 - t, n - i);
    for (var c = 0; c < 3; c++) p[c] += points[i][c] * b;
  }
  return p;
}
`;
const bernstein = (binomial = 'fact(n) / (fact(i) * fact(n - i))') => BERNSTEIN.replace('BINOMIAL', binomial);

const CASTELJAU = `
export function bezier(points, t) {
  var q = points.map(function (p) { return p.slice(); });
  for (var k = q.length - 1; k > 0; k--)
    for (var i = 0; i < k; i++) for (var c = 0; c < 3; c++) q[i][c] = (1 - t) * q[i][c] + t * q[i + 1][c];
  return q[0];
}
`;

describe('bezier check', () => {
  it('passes a right solution on every case, by Bernstein polynomials and by de Casteljau', async () => {
    for (const code of [bernstein(), CASTELJAU]) {
      const v = await checkCode('bezier', code, 300);
      expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, note: null, firstFailure: null });
    }
  });

  it('fails binomials that are n for every inner i, shrunk to degree 4 (the first n where C(n, i) ≠ n)', async () => {
    const v = await checkCode('bezier', bernstein('(i === 0 || i === n ? 1 : n)'), 300);
    expect(v.failed).toBeGreaterThan(0);
    const [points, t] = v.firstFailure!.input as [number[][], number];
    expect(points).toHaveLength(5);
    expect(t).toBeGreaterThan(0);
    expect(t).toBeLessThan(1);
    expect(v.firstFailure!.why).toMatch(/degree n = 4/);
  });

  it('shrinks t to a short decimal (0.5 where it fails there), not to 2.2e-5', async () => {
    const v = await checkCode('bezier', bernstein('(i === 0 || i === n ? 1 : n)'), 300);
    const [points, t] = v.firstFailure!.input as [number[][], number];
    expect(t).toBe(0.5);
    expect(points.flat().every((c) => Number.isInteger(c))).toBe(true);
    const short = await checkCode('bezier', bernstein().replace('Math.pow(t, i)', '(t < 0.25 ? 1.01 : 1) * Math.pow(t, i)'), 300);
    expect(String(short.firstFailure!.input[1])).toMatch(/^0\.\d{1,4}$/);
  });

  it('fails a degree taken as the number of points, shrunk to a segment (two control points)', async () => {
    const wrong = bernstein().replace('var n = points.length - 1', 'var n = points.length').replace('i <= n', 'i < n');
    const v = await checkCode('bezier', wrong, 100);
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure!.input[0]).toHaveLength(2);
  });

  it('fails NaN and a point of two numbers, saying what was wrong', async () => {
    const nan = await checkCode('bezier', 'function bezier(points, t) { return [NaN, 0, 0]; }', 5);
    expect(nan.firstFailure!.why).toBe('returned NaN at [0]');
    const flat = await checkCode('bezier', CASTELJAU.replace('return q[0];', 'return q[0].slice(0, 2);'), 5);
    expect(flat.firstFailure!.why).toBe('returned 2 numbers, expected 3');
  });
});
