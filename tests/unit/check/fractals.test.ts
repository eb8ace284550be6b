// The check of lab 8 held against right and deliberately broken solutions (written here, not in the app).
import { describe, expect, it } from 'vitest';
import { specsOf } from '../../../src/check/index.ts';
import { checkCode, ESCAPE_FROM_1, expectStartersFail } from '../../check-utils.ts';

/** The procedure of 8.3 as written; the parts in capitals are replaced by the broken versions. */
const PROCEDURE = `
function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  var k = START, x = z0Re, y = z0Im, r;
  do {
    k = k + 1;
    var t = x * x - y * y + cRe;
    y = 2 * x * y + cIm;
    x = t;
    r = R;
  } while (r < eps && k < m);
  return RESULT;
}
`;
const procedure = (o: { start?: string; r?: string; result?: string } = {}) =>
  PROCEDURE.replace('START', o.start ?? '-1')
    .replace('R;', (o.r ?? 'Math.sqrt(x * x + y * y)') + ';')
    .replace('RESULT', o.result ?? 'k');

describe('escape check', () => {
  it('passes a right solution on every case, also one written with Math.hypot and (x + y)(x − y)', async () => {
    const v = await checkCode('escape', procedure(), 300);
    expect(v).toMatchObject({ cases: 300, passed: 300, failed: 0, note: null, firstFailure: null });
    const other = procedure({ r: 'Math.hypot(x, y)' }).replace('x * x - y * y', '(x + y) * (x - y)');
    const w = await checkCode('escape', other, 300);
    expect(w).toMatchObject({ cases: 300, passed: 300, failed: 0, firstFailure: null });
  });

  it('fails a count from 1 (a while loop that tests before it iterates), shrunk to a Mandelbrot point that escapes', async () => {
    const v = await checkCode('escape', ESCAPE_FROM_1, 300);
    expect(v.failed).toBeGreaterThan(0);
    const f = v.firstFailure!;
    expect(f.got).toBe((f.expected as number) + 1);
    expect(f.why).toMatch(/one more than ours/);
    const [, , z0Re, z0Im, , m] = f.input as number[];
    expect([z0Re, z0Im]).toEqual([0, 0]); // shrunk to a Mandelbrot point
    expect(f.expected).toBeLessThan(m); // one that escapes: the count is the index of the first z outside
  });

  it('names the in-place update (x overwritten before y = 2xy + cIm is computed, or y before x)', async () => {
    const realFirst = procedure().replace('var t = x * x - y * y + cRe;', 'x = x * x - y * y + cRe;').replace('x = t;', '');
    const v = await checkCode('escape', realFirst, 300);
    expect(v.firstFailure!.why).toMatch(/(the real|one) part of z is overwritten before (the imaginary part|the other) is computed/);
    const imagFirst = procedure().replace('var t = x * x - y * y + cRe;', '').replace('x = t;', 'x = x * x - y * y + cRe;');
    const w = await checkCode('escape', imagFirst, 300);
    expect(w.firstFailure!.why).toMatch(/(the imaginary|one) part of z is overwritten before (the real part|the other) is computed/);
  });

  it('fails an off-by-one at the end (k + 1 returned), shrunk to c = 0 and m = 1', async () => {
    const v = await checkCode('escape', procedure({ result: 'k + 1' }), 50);
    expect(v.failed).toBe(50);
    expect(v.firstFailure).toMatchObject({ input: [0, 0, 0, 0, 2, 1], expected: 1, got: 2 });
    expect(v.firstFailure!.why).toMatch(/at most m = 1/);
  });

  it('fails a Julia set computed with z0 = 0, shrunk to a point with z0 ≠ 0', async () => {
    const v = await checkCode('escape', procedure().replace('x = z0Re, y = z0Im', 'x = 0, y = 0'), 300);
    expect(v.failed).toBeGreaterThan(0);
    const [, , z0Re, z0Im] = v.firstFailure!.input as number[];
    expect(z0Re !== 0 || z0Im !== 0).toBe(true);
  });

  it('fails NaN, a fraction and a string, saying what was wrong', async () => {
    const nan = await checkCode('escape', procedure({ result: 'NaN' }), 5);
    expect(nan.firstFailure!.why).toBe('returned NaN');
    const half = await checkCode('escape', procedure({ result: 'k + 0.5' }), 5);
    expect(half.firstFailure!.why).toMatch(/expected a whole number/);
    const str = await checkCode('escape', procedure({ result: 'String(k)' }), 5);
    expect(str.firstFailure!.why).toBe('returned a string, expected a number');
  });
});

describe('the starters of labs 5–8', () => {
  const specs = ['projection', 'bezier', 'shading', 'fractals'].flatMap((route) => specsOf(route));

  it('are there for every function of the table, with its exact signature', () => {
    expect(specs.map((s) => s.name)).toEqual(['viewMatrix', 'project', 'bezier', 'backFacing', 'intensity', 'escape']);
    for (const s of specs) expect(s.starter).toContain(`function ${s.signature} {`);
  });

  it('load in the sandbox and fail their check (a body that does nothing useful)', async () => {
    await expectStartersFail(specs);
  });
});
