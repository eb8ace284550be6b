import { describe, it, expect } from 'vitest';
import { assignment1 } from '../../../src/math/assignment1.ts';
import { solveThreeEquations } from '../../../src/math/solve.ts';
import { barycentric } from '../../../src/math/barycentric.ts';
import { expectClose } from '../../test-utils.ts';

describe('assignment 1.4.1 with the assignment operands', () => {
  const r = assignment1();
  it('v1 = (2i+3j-4k) + (-i+4j-k) = (1, 7, -5)', () => expectClose(r.v1, [1, 7, -5]));
  it('s = v1 · (-i+4j-k) = 32', () => expect(r.s).toBe(32));
  it('v2 = v1 × (2i+2j+4k) = (38, -14, -12)', () => expectClose(r.v2, [38, -14, -12]));
  it('v3 is the unit vector of v2', () =>
    expectClose(r.v3, [38 / Math.hypot(38, 14, 12), -14 / Math.hypot(38, 14, 12), -12 / Math.hypot(38, 14, 12)]));
  it('v4 = -v2', () => expectClose(r.v4, [-38, 14, 12]));
  it('M1 = A + B', () =>
    expectClose(r.M1, [
      [0, 4, 0],
      [7, -1, 10],
      [0, 4, 4],
    ]));
  it('M2 = A · Bᵀ', () =>
    expectClose(r.M2, [
      [-6, 22, 3],
      [-9, 29, 0],
      [3, 17, -18],
    ]));
  it('M3 = A · B⁻¹, and M3 · B = A', () => {
    expectClose(r.M3!, [
      [31 / 12, 5 / 4, 2 / 3],
      [5 / 3, 1, 1 / 3],
      [14 / 3, 2, 1 / 3],
    ]);
  });
  it('M3 is null when B is singular', () => {
    const s = assignment1({
      a: [1, 0, 0],
      b: [0, 1, 0],
      c: [0, 0, 1],
      A: [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ],
      B: [
        [1, 2, 3],
        [2, 4, 6],
        [0, 0, 1],
      ],
    });
    expect(s.M3).toBeNull();
  });
});

describe('assignment 1.4.2: three linear equations', () => {
  it('1 1 1 6 -1 -2 1 -2 2 1 3 13 gives [x y z] = [1 2 3]', () => {
    const r = solveThreeEquations([1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13]);
    expect(r.kind).toBe('unique');
    if (r.kind === 'unique') expectClose(r.solution, [1, 2, 3]);
  });
  it('an inconsistent singular system has no solution', () => {
    expect(solveThreeEquations([1, 1, 1, 6, 1, 1, 1, 7, 2, 1, 3, 13]).kind).toBe('none');
  });
  it('a consistent singular system has infinitely many', () => {
    const r = solveThreeEquations([1, 1, 1, 6, 2, 2, 2, 12, 2, 1, 3, 13]);
    expect(r).toEqual({ kind: 'infinite', rank: 2 });
  });
  it('the zero system has infinitely many solutions, rank 0', () => {
    expect(solveThreeEquations(new Array(12).fill(0))).toEqual({ kind: 'infinite', rank: 0 });
  });
  it('a pivot that needs a row swap', () => {
    const r = solveThreeEquations([0, 1, 0, 2, 1, 0, 0, 1, 0, 0, 1, 3]);
    expect(r.kind === 'unique' && r.solution).toEqual([1, 2, 3]);
  });
});

describe('assignment 1.4.3: barycentric coordinates', () => {
  it('a general triangle: the plain inverse, T inside', () => {
    const r = barycentric([1, 0, 0], [0, 1, 0], [0, 0, 1], [0.2, 0.3, 0.5]);
    expect(r.ok && r.replacedRow).toBeNull();
    if (r.ok) {
      expectClose(r.t, [0.2, 0.3, 0.5]);
      expect(r.inPlane).toBe(true);
      expect(r.inside).toBe(true);
    }
  });
  it('a vertex at the origin: a row is replaced by t1 + t2 + t3 = 1', () => {
    const r = barycentric([0, 0, 0], [1, 0, 0], [0, 1, 0], [0.25, 0.25, 0]);
    expect(r.ok).toBe(true);
    if (r.ok) {
      expect(r.replacedRow).not.toBeNull();
      expectClose(r.t, [0.5, 0.25, 0.25]);
      expect(r.inside).toBe(true);
    }
  });
  it('triangles in the xz and yz planes', () => {
    const a = barycentric([1, 0, 1], [3, 0, 1], [1, 0, 3], [2, 0, 2]);
    expect(a.ok && a.t.map((x) => Math.round(x * 1e9) / 1e9)).toEqual([0, 0.5, 0.5]);
    const b = barycentric([0, 1, 1], [0, 3, 1], [0, 1, 3], [0, 1.5, 1.5]);
    expect(b.ok && b.inside).toBe(true);
  });
  it('T outside the triangle and T off its plane', () => {
    const out = barycentric([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]);
    expect(out.ok && out.inPlane && !out.inside).toBe(true);
    const off = barycentric([0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.2, 1]);
    expect(off.ok && off.inPlane).toBe(false);
  });
  it('a degenerate triangle is an error, not garbage', () => {
    const r = barycentric([0, 0, 0], [1, 1, 1], [2, 2, 2], [1, 1, 1]);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.error).toMatch(/degenerate/);
  });
});
