// The checks of lab 5 held against right and deliberately broken solutions (written here, not in the app).
import { describe, expect, it } from 'vitest';
import { checkCode } from '../../check-utils.ts';

/** T of 5.6 built as the assignment says; ALPHA_VERTICAL and the T5 line are replaced by the broken versions. */
const VIEW = `
function mul(a, b) {
  var o = [[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]];
  for (var i = 0; i < 4; i++) for (var j = 0; j < 4; j++) for (var k = 0; k < 4; k++) o[i][j] += a[i][k] * b[k][j];
  return o;
}
function viewMatrix(eye, gaze) {
  var T1 = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[-eye[0],-eye[1],-eye[2],1]];
  var x1 = gaze[0] - eye[0], y1 = gaze[1] - eye[1], z1 = gaze[2] - eye[2];
  var r1 = Math.sqrt(x1 * x1 + y1 * y1);
  var sa = r1 === 0 ? ALPHA_SIN : y1 / r1, ca = r1 === 0 ? ALPHA_COS : x1 / r1;
  var T2 = [[ca,-sa,0,0],[sa,ca,0,0],[0,0,1,0],[0,0,0,1]];
  var x2 = r1, r2 = Math.sqrt(x2 * x2 + z1 * z1);
  var sb = x2 / r2, cb = z1 / r2;
  var T3 = [[cb,0,sb,0],[0,1,0,0],[-sb,0,cb,0],[0,0,0,1]];
  var T4 = [[0,-1,0,0],[1,0,0,0],[0,0,1,0],[0,0,0,1]];
  var T5 = [[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]];
  return mul(mul(mul(mul(T1, T2), T3), T4), T5);
}
`;
const view = (sin = '0', cos = '1') => VIEW.replace('ALPHA_SIN', sin).replace('ALPHA_COS', cos);
/** The right T, handed back changed by `body` (T in scope). */
const wrap = (body: string) =>
  view().replace('function viewMatrix(', 'function right(') + `function viewMatrix(e, g) { var T = right(e, g); ${body} }`;

const PROJECT = (body: string) =>
  view() +
  `
function project(eye, gaze, point) {
  var T = viewMatrix(eye, gaze);
  var H = Math.sqrt(Math.pow(eye[0] - gaze[0], 2) + Math.pow(eye[1] - gaze[1], 2) + Math.pow(eye[2] - gaze[2], 2));
  var p = [point[0], point[1], point[2], 1], e = [0, 0, 0];
  for (var j = 0; j < 3; j++) for (var k = 0; k < 4; k++) e[j] += p[k] * T[k][j];
  ${body}
}
`;
const RIGHT_PROJECT = PROJECT('if (!(e[2] > 0)) return null;\n  return [e[0] * H / e[2], e[1] * H / e[2]];');

describe('viewMatrix check', () => {
  it('passes a right solution on every case', async () => {
    const v = await checkCode('viewMatrix', view(), 300);
    expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, note: null, firstFailure: null });
  });

  it('accepts another α for an eye straight above or below the gaze, with a note', async () => {
    const v = await checkCode('viewMatrix', view('1', '0'), 300);
    expect(v).toMatchObject({ passed: 300, failed: 0 });
    expect(v.note).toMatch(/α undefined/);
  });

  it('fails a T without T5’s mirror, shrunk to an eye one step from the gaze', async () => {
    const v = await checkCode('viewMatrix', view().replace('[[-1,0,0,0]', '[[1,0,0,0]'), 100);
    expect(v.failed).toBe(100);
    const [eye, gaze] = v.firstFailure!.input as number[][];
    expect([...eye, ...gaze].reduce((a, x) => a + Math.abs(x), 0)).toBe(1);
    expect(v.firstFailure!.why).toMatch(/T5/);
  });

  it('fails an eye above the gaze whose α is NaN (0/0), and a transposed T, saying what was wrong', async () => {
    const nan = await checkCode('viewMatrix', view('NaN', 'NaN'), 20);
    expect(nan.firstFailure).toMatchObject({
      input: [
        [0, 0, 1],
        [0, 0, 0],
      ],
    });
    expect(nan.firstFailure!.why).toMatch(/NaN at \[0\]\[0\].*take any α/);
    const tr = wrap('return T[0].map(function (_, j) { return T.map(function (r) { return r[j]; }); });');
    const v = await checkCode('viewMatrix', tr, 20);
    expect(v.firstFailure!.why).toMatch(/transposed/);
  });

  it('says when T is given as 16 numbers', async () => {
    const v = await checkCode('viewMatrix', wrap('return T.flat();'), 5);
    expect(v.firstFailure!.why).toMatch(/4 rows/);
  });
});

describe('project check', () => {
  it('passes a right solution on every case', async () => {
    const v = await checkCode('project', RIGHT_PROJECT, 300);
    expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, firstFailure: null });
  });

  it('fails a projection without H, shrunk to a small case with H ≠ 1', async () => {
    const v = await checkCode('project', PROJECT('if (!(e[2] > 0)) return null;\n  return [e[0] / e[2], e[1] / e[2]];'), 200);
    expect(v.failed).toBeGreaterThan(0);
    const [eye, gaze, p] = v.firstFailure!.input as number[][];
    const H = Math.hypot(eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]);
    expect(H).not.toBe(1);
    expect([...eye, ...gaze, ...p].every(Number.isInteger)).toBe(true);
    expect(v.firstFailure!.why).toMatch(/multiplies by H/);
  });

  it('fails a projection that divides points behind the eye, and one that returns NaN', async () => {
    const behind = await checkCode('project', PROJECT('return [e[0] * H / e[2], e[1] * H / e[2]];'), 100);
    const [eye, , p] = behind.firstFailure!.input as number[][];
    expect(p).toEqual(eye); // at the eye: 0 / 0
    expect(behind.firstFailure!.why).toMatch(/NaN at \[0\].*expected null/);
    const origin = await checkCode('project', PROJECT('return e[2] > 0 ? [e[0] * H / e[2], e[1] * H / e[2]] : [0, 0];'), 10);
    expect(origin.firstFailure).toMatchObject({
      expected: null,
      got: [0, 0],
      why: 'the point is at or behind the eye (z_o ≤ 0): expected null',
    });
    const nan = await checkCode('project', PROJECT('return [NaN, 0];'), 10);
    expect(nan.firstFailure!.why).toMatch(/returned NaN at \[0\]/);
  });
});
