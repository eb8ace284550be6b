// Lab 6's "Your code" hooks: paste mode compares the whole curve a program printed at the page's
// step, and Run calls bezier at a t inside (0, 1), so neither a curve without the binomial
// coefficient nor the starter's `return points[0]` passes.
import { describe, expect, it } from 'vitest';
import { bezierCode, parseCurvePoints, RUN_T } from '../../../src/labs/bezier/code.ts';
import { bezierCurveCheck } from '../../../src/check/specs/bezier.ts';
import { judgeOutcome } from '../../../src/check/runner.ts';
import { bezierPoint, tValues } from '../../../src/geometry/bezier.ts';
import type { Json, Outcome } from '../../../src/check/types.ts';
import type { BezierKit } from '../../../src/labs/bezier/params.ts';

const PTS = [
  [0, 0, 0],
  [1, 3, 0],
  [3, 3, 1],
  [4, 0, 2],
];
/** The curve printed with printf("%f"), by `point` (ours, or a broken one). */
const printed = (step: number, point = (t: number) => bezierPoint(PTS, t)) =>
  Array.from(tValues(step), (t) =>
    point(t)
      .map((x) => x.toFixed(6))
      .join(' '),
  ).join('\n');
/** Formula (4) without the binomial coefficient of (5). */
const noBinomial = (t: number) =>
  [0, 1, 2].map((c) => PTS.reduce((s, p, i) => s + p[c] * t ** i * (1 - t) ** (PTS.length - 1 - i), 0)) as [number, number, number];
const judgeCurve = (text: string, step: number) => judgeOutcome(bezierCurveCheck, [PTS, step] as never, parseCurvePoints(text) as Outcome);

describe('#/bezier paste mode: the whole curve at the page’s step', () => {
  it('accepts the right curve printed with six decimals', () => {
    const r = judgeCurve(printed(0.01), 0.01);
    expect(r.ok, r.why).toBe(true);
  });

  it('refuses a curve without the binomial coefficient, naming the first wrong point and its t', () => {
    const r = judgeCurve(printed(0.1, noBinomial), 0.1);
    expect(r.ok).toBe(false);
    expect(r.why).toMatch(/^the point for t = 0\.1 \(line 2\) is \[/);
  });

  it('refuses one point, or a curve at another step, saying how many points the page’s step gives', () => {
    expect(judgeCurve('0 0 0\n', 0.1).why).toMatch(/^1 point printed, expected the 11 of the curve for t = 0, 0\.1, …, 1/);
    expect(judgeCurve(printed(0.25), 0.1).why).toMatch(/^5 points printed, expected the 11/);
  });
});

describe('#/bezier Run', () => {
  const kit = (t: number) => ({ p: { pts: PTS, t, step: 0.01 } }) as unknown as BezierKit;

  it('calls bezier inside (0, 1): at the page’s t there, else at RUN_T, so the starter fails', () => {
    for (const [t, want] of [
      [0, RUN_T],
      [1, RUN_T],
      [0.7, 0.7],
    ]) {
      const [hook] = bezierCode(kit(t), []);
      const input = hook.current() as Json[];
      expect(input[1]).toBe(want);
      const starter = judgeOutcome(hook.spec, input, { kind: 'value', value: PTS[0] });
      expect(starter.ok).toBe(false);
    }
  });
});
