// The sampled curve a page keeps (src/geometry/curve-model.ts): its samples are the curve's at
// t = 0, step, …, 1 by the chosen method, and it recomputes only when the points, the step or the
// method changed.
import { describe, it, expect } from 'vitest';
import { CurveModel } from '../../../src/geometry/curve-model.ts';
import { BezierCurve, tValues, maxMethodDifference } from '../../../src/geometry/bezier.ts';

describe('CurveModel', () => {
  const input = {
    pts: [
      [0, 0, 0],
      [1, 2, 0],
      [3, 2, 1],
      [4, 0, 0],
    ],
    step: 0.25,
    method: 'bernstein',
  };

  it('samples the curve at t = 0, step, …, 1 by the method, with the methods’ largest difference', () => {
    const m = new CurveModel(input);
    expect(m.update()).toBe(true);
    const t = tValues(0.25);
    expect(Array.from(m.params)).toEqual(Array.from(t));
    const curve = new BezierCurve(input.pts);
    expect(Array.from(m.samples)).toEqual(Array.from(curve.sample(t, 'bernstein')));
    expect(Array.from(m.points)).toEqual(input.pts.flat());
    expect(m.difference).toBe(maxMethodDifference(curve, t));
  });

  it('recomputes only after a change of the step, the method or (told by invalidate) the points', () => {
    const p = { ...input, pts: input.pts.map((q) => [...q]) };
    const m = new CurveModel(p);
    m.update();
    expect(m.update()).toBe(false);
    p.method = 'casteljau';
    expect(m.update()).toBe(true);
    p.step = 0.5;
    expect(m.update()).toBe(true);
    expect(m.samples.length).toBe(3 * 3);
    p.pts[3][1] = 5; // edited in place: unseen until invalidate
    expect(m.update()).toBe(false);
    m.invalidate();
    expect(m.update()).toBe(true);
    expect(m.samples[3 * 2 + 1]).toBeCloseTo(5, 12); // the end point of the curve at t = 1
  });
});
