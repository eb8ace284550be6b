// Lab 8's step-through on the page (src/labs/fractals/orbit-text.ts, orbit-table.ts, params.ts,
// orbit-draw.ts): the sentences of the traced orbit (src/fractal/orbit-trace.ts), the table's
// window, the link parameter and the geometry of the overlay.
import { describe, it, expect } from 'vitest';
import { example, type FractalView } from '../../../src/fractal/index.ts';
import { traceFloat, outside } from '../../../src/fractal/orbit-trace.ts';
import { stepSentence, verdictText, describeTrace } from '../../../src/labs/fractals/orbit-text.ts';
import { rowWindow } from '../../../src/labs/fractals/orbit-table.ts';
import { parseOrbitParam, formatOrbitParam } from '../../../src/labs/fractals/params.ts';
import { windowPoint } from '../../../src/fractal/view.ts';
import { pullIn, borderPoint, onView } from '../../../src/labs/fractals/orbit-draw.ts';

const M: FractalView = { ...example('mandelbrot'), width: 480, height: 480 };
const J: FractalView = { ...example('julia'), width: 400, height: 480 };

describe('the words of the orbit', () => {
  it('says each step as the procedure does it, and the verdict', () => {
    const t = traceFloat({ ...M, eps: 2 }, 0, 0); // c = −1.5 − i: |z_1| = 1.80, |z_2| = 2.02: k = 1
    expect(t.k).toBe(1);
    expect(stepSentence(t, 0)).toBe('z_0 = 0 + 0i, |z_0| = 0: the start (z_0 = 0, c = the pixel’s point).');
    expect(stepSentence(t, 1)).toBe('k = 0: z_1 = −1.5 − 1i, |z_1| = 1.80278 < eps: go on.');
    expect(stepSentence(t, 2)).toBe('k = 1: z_2 = −0.25 + 2i, |z_2| = 2.01556 ≥ eps: escaped, k = 1.');
    expect(verdictText(t)).toBe('escaped at k = 1: |z_2| = 2.01556 ≥ eps = 2');
    expect(outside(t, 1)).toBe(false);
    expect(outside(t, 2)).toBe(true);
    const inside = traceFloat(M, 60, 240); // c = −1.25
    expect(stepSentence(inside, inside.n - 1)).toMatch(/^k = 16: z_17 = .* < eps; k = m = 16: did not escape in 16 iterations\.$/);
    expect(verdictText(inside)).toBe('did not escape in m = 16 iterations: k = m');
  });
});

describe('the table window, the link parameter and the overlay geometry', () => {
  it('keeps the last rows up to the current step', () => {
    expect(rowWindow(12, 5, 100)).toEqual([0, 5]);
    expect(rowWindow(1_000_002, 1_000_001, 100)).toEqual([999_902, 1_000_001]);
    expect(rowWindow(12, 40, 100)).toEqual([0, 11]);
  });

  it('reads orbit=m:x0,y0 / j:x0,y0 and refuses anything else', () => {
    expect(parseOrbitParam(formatOrbitParam('mandelbrot', 134, 322))).toEqual({ kind: 'mandelbrot', x0: 134, y0: 322 });
    expect(parseOrbitParam('j:0,479')).toEqual({ kind: 'julia', x0: 0, y0: 479 });
    for (const bad of ['', 'x:1,2', 'm:1', 'm:-1,2', 'm:1.5,2', 'm:1,2,3', 'm:99999,1', 'NaN']) expect(parseOrbitParam(bad)).toBeNull();
  });

  it('pulls far points in along their direction', () => {
    expect(onView(...windowPoint(M, 0.4, 0.9), 480, 480)).toBe(true);
    expect(onView(...windowPoint(M, 161, 0), 480, 480)).toBe(false);
    const [x, y] = pullIn(1e300, 240, 480, 480, 50);
    expect([x, y]).toEqual([240 + 50 * 480, 240]);
    const [bx, by] = borderPoint(240, -1e9, 480, 480, 10);
    expect(bx).toBeCloseTo(240, 3);
    expect(by).toBeCloseTo(10, 6);
    expect(pullIn(Infinity, -Infinity, 480, 480, 2)).toEqual([240 + 960, 240 - 960]);
  });

  it('says which point is traced, the verdict beside the image’s k, and where the eps circle and the points lie', () => {
    const t = traceFloat(M, 134, 322);
    const d = describeTrace(t, M, 10);
    expect(d.point).toBe(
      'Traced: Mandelbrot pixel (134, 322): c = u0 + i·v0 ≈ −0.94 + 0.34i by formula (1) (the shortest decimals in the pixel, as a pick gives), z_0 = 0; eps = 100, m = 16.',
    );
    // not the doubles' digits (−0.26249999999999996 + 0.3374999999999999i), nor "+ −"
    expect(describeTrace(traceFloat(M, 297, 321), M, null).point).toContain('c = u0 + i·v0 ≈ −0.262 + 0.337i by formula (1)');
    expect(describeTrace(traceFloat(M, 100, 100), M, null).point).toContain('c = u0 + i·v0 ≈ −1.083 − 0.583i by formula (1)');
    const j = describeTrace(traceFloat(J, 100, 240), J, null).point; // z_0 = −0.5 exactly
    expect(j).toContain('z_0 = u0 + i·v0 = −0.5 + 0i by formula (1), c = 0.32 + 0.043i;');
    expect(d.verdict).toMatch(/^Verdict: escaped at k = 10: \|z_11\| = [\d.]+ ≥ eps = 100; the image has the same k = 10 at this pixel\.$/);
    expect(d.note).toContain('The eps circle |z| = 100 lies outside the view (it encloses the whole view).');
    expect(d.note).toMatch(/ (\d+) of the 12 points lie outside the view/);
    expect(describeTrace(t, M, 9).verdict).toContain('the image has k = 9 here');
    expect(describeTrace(t, M, null).verdict).toContain('(the image is still rendering)');
    const wide = { ...M, uMin: -2.5, uMax: 1.5, vMin: -2, vMax: 2, eps: 2 };
    expect(describeTrace(traceFloat(wide, 245, 317), wide, 10).note).toMatch(
      /^The dashed circle is \|z\| = eps = 2\. 1 of the 12 points lies outside the view/,
    );
  });
});
