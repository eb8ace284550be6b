// barycentric says why it cannot answer: a degenerate triangle, or coordinates
// too large (overflow) or too small (underflow) for the determinants of section 1.3.
import { describe, it, expect } from 'vitest';
import { barycentric } from '../../../src/math/barycentric.ts';

const tri = (s: number) => barycentric([s, 0, 0], [0, s, 0], [0, 0, s], [s / 3, s / 3, s / 3]);

describe('barycentric: reasons for failing', () => {
  it('a triangle on one line is degenerate', () => {
    const r = barycentric([0, 0, 0], [1, 1, 1], [2, 2, 2], [0, 0, 0]);
    expect(r).toMatchObject({ ok: false, reason: 'degenerate', error: expect.stringMatching(/one line/) });
  });
  it.each([1e308, 1e200, 1e160, -1e250])('coordinates of %d overflow: "too large", not "on one line"', (s) => {
    expect(tri(s)).toMatchObject({
      ok: false,
      reason: 'overflow',
      error: expect.stringMatching(/^the coordinates are too large to compute/),
    });
  });
  it.each([1e-300, 1e-160, 1e-155])('coordinates of %d underflow: "too small", not "on one line"', (s) => {
    expect(tri(s)).toMatchObject({
      ok: false,
      reason: 'underflow',
      error: expect.stringMatching(/^the coordinates are too small to compute/),
    });
  });
  it.each([1, 1e-90, 1e90, 1e-50, 1e50, 1e-140, 1e140])(
    'a well-scaled triangle at %d still works: T = the centroid, t = (1/3, 1/3, 1/3)',
    (s) => {
      const r = tri(s);
      if (!r.ok) throw new Error(r.error);
      for (const t of r.t) expect(t).toBeCloseTo(1 / 3, 9);
      expect(r.inside).toBe(true);
    },
  );
});

describe("barycentric: in the plane, judged at the triangle's own scale", () => {
  it('a tiny triangle and a T off its plane by its own size is not "in the plane"', () => {
    const s = 1e-50;
    // the plane z = 0 contains the origin, so the matrix is singular and a row is replaced (1.3)
    const r = barycentric([s, 0, 0], [0, s, 0], [-s, -s, 0], [0, 0, s]);
    expect(r.ok && r.replacedRow).toBe(2);
    if (!r.ok) throw new Error(r.error);
    expect(r.inPlane).toBe(false);
  });
});
