import { describe, it, expect } from 'vitest';
import { parityRay, pointInBody } from '../../../src/geometry/inside.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';

describe('parityRay (the ray of the parity test, 4.8)', () => {
  it('torus: inside the tube the ray crosses an odd number of faces, in the hole an even number; the parity is the verdict', async () => {
    const b = await loadBundledBody('torus');
    for (const x of [0.65, 0.8, 1, 1.2, 1.35, 0.5, 1.5, -0.5, 0]) {
      const r = parityRay(b, [x, 0, 0]);
      expect(r.direction).not.toBeNull();
      const odd = r.crossings.length % 2 === 1;
      expect([x, odd ? 'inside' : 'outside']).toEqual([x, pointInBody(b, [x, 0, 0]).verdict]);
      expect(r.verdict).toBe(pointInBody(b, [x, 0, 0]).verdict);
    }
    // the hole: the ray goes through the whole ring, so it crosses faces and the count is even and > 0 for this direction
    const hole = parityRay(b, [0, 0, 0]);
    expect(hole.crossings.length % 2).toBe(0);
  });
  it("the crossings are in order along the ray, each point V + t d on its face's plane", async () => {
    const b = await loadBundledBody('torus');
    const v = [1, 0, 0];
    const r = parityRay(b, v);
    const d = r.direction!;
    expect(Math.hypot(...d)).toBeCloseTo(1, 3); // the fixed directions are near unit
    for (let k = 0; k < r.crossings.length; k++) {
      const c = r.crossings[k];
      expect(c.t).toBeGreaterThan(0);
      if (k > 0) expect(c.t).toBeGreaterThanOrEqual(r.crossings[k - 1].t);
      for (let i = 0; i < 3; i++) expect(c.point[i]).toBeCloseTo(v[i] + c.t * d[i], 12);
      const [A, B, C, D] = b.planes.slice(c.face * 4, c.face * 4 + 4);
      expect(A * c.point[0] + B * c.point[1] + C * c.point[2] + D).toBeCloseTo(0, 9);
    }
  });
  it('a convex body too: one crossing from inside, none or two from outside; no ray from the surface', async () => {
    const b = await loadBundledBody('cube');
    expect(parityRay(b, [0.5, 0.5, 0.5]).crossings.length).toBe(1);
    expect(parityRay(b, [0.5, 0.5, 0.5]).verdict).toBe('inside');
    expect(parityRay(b, [-1, -1, -1]).crossings.length % 2).toBe(0);
    const s = parityRay(b, [0.5, 0.5, 0]);
    expect([s.direction, s.crossings.length, s.verdict]).toEqual([null, 0, 'surface']);
  });
});
