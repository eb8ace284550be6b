import { describe, expect, it } from 'vitest';
import { specsOf } from '../../../src/check/index.ts';
import { closeNumber, matrix, numberList, pixelSet } from '../../../src/check/compare.ts';
import { checkCode as check, expectStartersFail } from '../../check-utils.ts';

// Cramer's rule: a right solution written another way than ours.
const SOLVE = `function solve(A, b) {
  const det = (m) => m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const d = det(A);
  if (Math.abs(d) < 1e-12) return null;
  return [0, 1, 2].map((c) => det(A.map((row, i) => row.map((v, j) => (j === c ? b[i] : v)))) / d);
}`;

const BARY = `function barycentric(A, B, C, T) {
  // least squares on the two edges: the same answer for T in the plane
  const e1 = [0, 1, 2].map((i) => B[i] - A[i]), e2 = [0, 1, 2].map((i) => C[i] - A[i]), r = [0, 1, 2].map((i) => T[i] - A[i]);
  const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), p = dot(r, e1), q = dot(r, e2);
  const det = a * c - b * b;
  const t2 = (c * p - b * q) / det, t3 = (a * q - b * p) / det;
  return [1 - t2 - t3, t2, t3];
}`;

describe('compare helpers', () => {
  it('validate numbers, shapes and pixels with a message saying what was wrong', () => {
    expect(numberList([1, { nonFinite: 'NaN' }, 3], 3)).toBe('returned NaN at [1]');
    expect(numberList([1, 2], 3)).toBe('returned 2 numbers, expected 3');
    expect(numberList('x', 3)).toBe('returned a string, expected a list of 3 numbers');
    expect(matrix([[1, 2], [3]], 2, 2)).toBe('returned 1 number at [1], expected 2');
    expect(pixelSet([[1.5, 2]])).toMatch(/setPixel\(1\.5, 2\)/);
    expect(closeNumber(1, 1 + 1e-12)).toBe(true);
    expect(closeNumber(1, 1 + 1e-6)).toBe(false);
  });
});

describe('solve', () => {
  it('passes a right solution (Cramer) on every case', async () => {
    expect(await check('solve', SOLVE)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
  });

  it('fails a solution that never says null, on a singular system', async () => {
    const v = await check('solve', SOLVE.replace('return null', 'return [0, 0, 0]'));
    expect(v.firstFailure).toMatchObject({ expected: null, got: [0, 0, 0] });
    expect(v.firstFailure?.why).toMatch(/expected null/);
  });

  it('fails a solution that forgets to swap rows at a zero pivot', async () => {
    const naive = `function solve(A, b) {
      const m = A.map((r, i) => [...r, b[i]]);
      for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) if (r !== c) { const f = m[r][c] / m[c][c]; for (let j = 0; j < 4; j++) m[r][j] -= f * m[c][j]; }
      return [0, 1, 2].map((i) => m[i][3] / m[i][i]);
    }`;
    const v = await check('solve', naive, 50);
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure?.why).toMatch(/NaN|expected/);
  });

  it('says what was wrong with a NaN or a short answer', async () => {
    const nan = await check('solve', 'function solve(A, b) { return [1, NaN, 3]; }', 5);
    expect(nan.firstFailure?.why).toBe('returned NaN at [1]');
    const short = await check('solve', 'function solve(A, b) { return [1, 2]; }', 5);
    expect(short.firstFailure?.why).toBe('returned 2 numbers, expected 3');
  });
});

describe('barycentric', () => {
  it('passes a right solution on every case', async () => {
    expect(await check('barycentric', BARY)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
  });

  it('fails the inverse without the row replacement (a vertex at the origin, a triangle in xy)', async () => {
    const inverseOnly = `function barycentric(A, B, C, T) {
      const m = [[A[0], B[0], C[0]], [A[1], B[1], C[1]], [A[2], B[2], C[2]]];
      const det = (q) => q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) - q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) + q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
      const d = det(m);
      return [0, 1, 2].map((c) => det(m.map((row, i) => row.map((v, j) => (j === c ? T[i] : v)))) / d);
    }`;
    const v = await check('barycentric', inverseOnly, 100);
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure?.why).toMatch(/NaN|Infinity|expected/);
  });

  it('fails coordinates in the wrong order and says which one is off', async () => {
    const v = await check('barycentric', BARY.replace('return [1 - t2 - t3, t2, t3]', 'return [t2, 1 - t2 - t3, t3]'), 50);
    expect(v.firstFailure?.why).toMatch(/^t1 = .*, expected/);
  });
});

describe('the starters of labs 1–4', () => {
  const specs = ['vectors', 'line', 'polygon', 'body'].flatMap((route) => specsOf(route));

  it('are there for every function of the table, with its exact signature', () => {
    expect(specs.map((s) => s.name)).toEqual([
      'solve',
      'barycentric',
      'line',
      'edges',
      'insidePolygon',
      'fillPolygon',
      'planes',
      'insideBody',
    ]);
    for (const s of specs) expect(s.starter).toContain(`function ${s.signature} {`);
  });

  it('load in the sandbox and fail their check (a body that does nothing useful)', async () => {
    await expectStartersFail(specs);
  });
});
