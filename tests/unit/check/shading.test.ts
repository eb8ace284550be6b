// The checks of lab 7 held against right and deliberately broken solutions (written here, not in the app).
import { describe, expect, it } from 'vitest';
import { checkCode } from '../../check-utils.ts';

/** The angle test of 7.1: n = (b − a) × (c − a) against the vector from the centre to the eye; TEST is replaced by broken ones. */
const BACK = `
function backFacing(a, b, c, eye) {
  var u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  var n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  var m = [(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3];
  var w = [eye[0] - m[0], eye[1] - m[1], eye[2] - m[2]];
  var cos = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) / Math.sqrt((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  return TEST;
}
`;
const back = (test = '!(cos > 0)') => BACK.replace('TEST', test);

const INTENSITY = `
function intensity(N, L, { Ia, ka, Ii, kd }) {
  var ln = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
  var I = Ia * ka + Ii * kd * (ln > 0 ? ln : 0);
  return CLAMP;
}
`;
const intensity = (clamp = 'Math.min(255, I)') => INTENSITY.replace('CLAMP', clamp);

describe('backFacing check', () => {
  it('passes a right solution on every case, with a note for the eye in the triangle’s plane when it says false there', async () => {
    const v = await checkCode('backFacing', back(), 300);
    expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, note: null, firstFailure: null });
    const strict = await checkCode('backFacing', back('cos < 0'), 300);
    expect(strict).toMatchObject({ passed: 300, failed: 0 });
    expect(strict.note).toMatch(/edge-on/);
  });

  it('fails an inverted test on the assignment’s first example', async () => {
    const v = await checkCode('backFacing', back('cos > 0'), 100);
    expect(v.failed).toBeGreaterThan(90);
    const { input, expected, got, why } = v.firstFailure!;
    expect(got).toBe(!expected);
    expect(why).toMatch(/the triangle's plane .* expected (true|false)/);
    expect((input as number[][]).flat().every((x) => Math.abs(x) <= 1)).toBe(true);
  });

  it('fails a test of the eye against the origin instead of the triangle (n·O), shrunk to a small case', async () => {
    const wrong = back().replace('var w = [eye[0] - m[0], eye[1] - m[1], eye[2] - m[2]]', 'var w = eye');
    const v = await checkCode('backFacing', wrong, 300);
    expect(v.failed).toBeGreaterThan(0);
    // a small case where n·O and n·(O − a) differ in sign: the plane does not pass through the origin
    const [a, b, c, eye] = v.firstFailure!.input as number[][];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
      w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const d = (p: number[]) => n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
    expect(Math.sign(d(eye))).not.toBe(Math.sign(d(eye) - d(a)));
    expect([a, b, c, eye].flat().every((x) => Math.abs(x) <= 2)).toBe(true);
  });

  it('fails a number for a boolean, saying what was wrong', async () => {
    const v = await checkCode('backFacing', back('cos > 0 ? 0 : 1'), 5);
    expect(v.firstFailure!.why).toMatch(/^returned [01], expected true or false$/);
  });
});

describe('intensity check', () => {
  it('passes a right solution on every case', async () => {
    const v = await checkCode('intensity', intensity(), 300);
    expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, note: null, firstFailure: null });
  });

  it('fails an intensity that is not clamped, shrunk to a case above 255', async () => {
    const v = await checkCode('intensity', intensity('I'), 300);
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure!.expected).toBe(255);
    expect(v.firstFailure!.got as number).toBeGreaterThan(255);
    expect(v.firstFailure!.why).toMatch(/above 255/);
  });

  it('fails a diffuse part that goes negative when L·N < 0', async () => {
    const v = await checkCode('intensity', intensity().replace('(ln > 0 ? ln : 0)', 'ln'), 300);
    expect(v.firstFailure!.input).toEqual([[0, 0, 1], [0, 0, -1], { Ia: 0, ka: 0, Ii: 1, kd: 0.01 }]);
    expect(v.firstFailure!.why).toMatch(/L·N = .* < 0/);
  });

  it('fails NaN and a string, saying what was wrong', async () => {
    const nan = await checkCode('intensity', intensity('NaN'), 5);
    expect(nan.firstFailure!.why).toBe('returned NaN');
    const str = await checkCode('intensity', intensity('String(I)'), 5);
    expect(str.firstFailure!.why).toBe('returned a string, expected a number');
  });
});
