import { describe, it, expect } from 'vitest';
import { stepScene, lerpPoints, observerFor, STEP_COUNT } from '../../../src/view/step-scene.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { applyAffine } from '../../../src/view/stages.ts';

const eye = [1, 1, 3],
  gaze = [0, 0, 0];
const verts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, -0.25, 0.75];

describe('stepScene', () => {
  const s = stepScene(verts, eye, gaze)!;
  const v = viewTransform(eye, gaze);
  if (!v.ok) throw new Error('no T');
  it('has the seven steps, each with every point', () => {
    expect(s.points).toHaveLength(STEP_COUNT);
    for (const step of s.points) expect(step).toHaveLength(verts.length / 3 + 5);
    expect(s.eyeStart).toBe(verts.length / 3);
    expect(s.H).toBeCloseTo(Math.hypot(1, 1, 3), 12);
  });
  it('step 0 is the world and step 5 the eye system (T)', () => {
    expect(s.points[0][4]).toEqual([0.5, -0.25, 0.75]);
    const e = applyAffine(v.T, [0.5, -0.25, 0.75]);
    s.points[5][4].forEach((x, a) => expect(x).toBeCloseTo(e[a], 12));
  });
  it('step 1 is T1 alone: the eye goes to the origin', () => {
    s.points[1][s.eyeStart].forEach((x) => expect(x).toBeCloseTo(0, 12));
  });
  it('at step 5 the eye axes lie on the coordinate axes and G is at (0, 0, H)', () => {
    const p = s.points[5],
      L = s.axisLength,
      o = s.eyeStart;
    const want = [
      [0, 0, 0],
      [L, 0, 0],
      [0, L, 0],
      [0, 0, L],
      [0, 0, s.H],
    ];
    want.forEach((w, i) => w.forEach((x, a) => expect(p[o + i][a]).toBeCloseTo(x, 9)));
  });
  it('step 6 projects onto z = H by 5.9', () => {
    const e = s.points[5][4],
      q = s.points[6][4];
    expect(q[0]).toBeCloseTo((e[0] * s.H) / e[2], 12);
    expect(q[1]).toBeCloseTo((e[1] * s.H) / e[2], 12);
    expect(q[2]).toBe(s.H);
  });
  it('a point behind the eye is not projected', () => {
    const b = stepScene([2, 2, 6], eye, gaze)!; // beyond O, away from G
    expect(b.points[5][0][2]).toBeLessThan(0);
    expect(b.points[6][0]).toEqual(b.points[5][0]);
  });
  it('is null when the eye is the gaze', () => {
    expect(stepScene(verts, [1, 1, 1], [1, 1, 1])).toBeNull();
  });
  it('lerpPoints goes from one step to the next', () => {
    expect(lerpPoints([[0, 0, 0]], [[2, 4, -6]], 0.5)).toEqual([[1, 2, -3]]);
    expect(lerpPoints([[1, 1, 1]], [[2, 4, -6]], 0)).toEqual([[1, 1, 1]]);
  });
  it('the observer frames every step from outside it', () => {
    const o = observerFor(s);
    for (const step of s.points)
      for (const p of step) expect(Math.hypot(p[0] - o.gaze[0], p[1] - o.gaze[1], p[2] - o.gaze[2])).toBeLessThan(o.extent * 1.3);
    expect(Math.hypot(o.eye[0] - o.gaze[0], o.eye[1] - o.gaze[1], o.eye[2] - o.gaze[2])).toBeGreaterThan(2 * o.extent);
  });
});
