import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { viewStages, applyAffine, STAGE_NAMES } from '../../../src/view/stages.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { expectClose } from '../../test-utils.ts';

const coord = fc.double({ min: -50, max: 50, noNaN: true });
const p3 = fc.tuple(coord, coord, coord);

describe('viewStages', () => {
  it('T1 … T5 in order; each stage the previous times its matrix; the last the points times T', () => {
    fc.assert(
      fc.property(p3, p3, fc.array(p3, { minLength: 1, maxLength: 6 }), (eye, gaze, pts) => {
        const v = viewTransform(eye, gaze);
        if (!v.ok) return;
        const st = viewStages(pts, v);
        expect(st.map((s) => s.name)).toEqual([...STAGE_NAMES]);
        st.forEach((s, j) => {
          expect(s.matrix).toBe(v[s.name]);
          const before = j === 0 ? pts : st[j - 1].points;
          s.points.forEach((q, i) => expect(q).toEqual(applyAffine(s.matrix, before[i])));
        });
        const scale = Math.max(1, ...eye.map(Math.abs), ...gaze.map(Math.abs), ...pts.flat().map(Math.abs));
        st[4].points.forEach((q, i) => expectClose(q, applyAffine(v.T, pts[i]), 1e-12 * scale));
      }),
      { numRuns: 200 },
    );
  });

  it('by hand: eye (3,4,1) looking at the origin; T1 moves the eye to the origin', () => {
    const v = viewTransform([3, 4, 1], [0, 0, 0]);
    if (!v.ok) throw new Error(v.error);
    const st = viewStages([[1, 0, 0]], v);
    expect(st[0].points[0]).toEqual([-2, -4, -1]);
    // the gaze ends on the eye system's +z axis at distance H
    const g = viewStages([[0, 0, 0]], v)[4].points[0];
    expectClose(g, [0, 0, Math.hypot(3, 4, 1)], 1e-12);
  });
});
