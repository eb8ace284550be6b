// #/vectors' barycentric walk: the trace follows barycentric() and mat.invert bit for bit,
// and the walk's steps say what the computation did (the row replaced, the pivots, t term by term);
// the same for solveLinearSystem (1.4.2) column by column.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import * as mat from '../../../src/math/mat.ts';
import { barycentric } from '../../../src/math/barycentric.ts';
import { invertTrace, barycentricTrace } from '../../../src/math/barycentric-trace.ts';
import { solveLinearSystem } from '../../../src/math/solve.ts';
import { solveTrace } from '../../../src/math/solve-trace.ts';
import { baryWalk, baryVerdict, solveWalk } from '../../../src/labs/vectors/steps-text.ts';

const entry = fc.oneof(fc.integer({ min: -5, max: 5 }), fc.double({ min: -100, max: 100, noNaN: true }));
const point = fc.tuple(entry, entry, entry);

describe('invertTrace', () => {
  it('property: its inverse is mat.invert’s, bit for bit, and null exactly when mat.invert gives null', () => {
    fc.assert(
      fc.property(fc.array(entry, { minLength: 9, maxLength: 9 }), (a) => {
        const ours = invertTrace(a);
        const inv = mat.invert(mat.create(3), a);
        if (inv === null) expect(ours.inverse).toBeNull();
        else expect(ours.inverse!.flat()).toEqual(Array.from(inv));
        if (ours.inverse) expect(ours.pivots).toHaveLength(3);
      }),
    );
  });
  it('records each pivot: the swap, the pivot, the factors and [M | I] after it', () => {
    const tr = invertTrace([0, 1, 0, 2, 0, 0, 0, 0, 4]);
    expect(tr.pivots.map((p) => [p.col, p.from, p.pivot])).toEqual([
      [0, 1, 2],
      [1, 1, 1],
      [2, 2, 4],
    ]);
    expect(tr.pivots[0].left).toEqual([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 4],
    ]);
    expect(tr.pivots[0].right).toEqual([
      [0, 0.5, 0],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(tr.pivots[0].factors).toEqual([null, 0, 0]);
    expect(tr.inverse).toEqual([
      [0, 0.5, 0],
      [1, 0, 0],
      [0, 0, 0.25],
    ]);
  });
  it('stops at the column without a usable pivot', () => {
    const tr = invertTrace([1, 2, 3, 2, 4, 6, 0, 0, 1]);
    expect(tr.inverse).toBeNull();
    expect(tr.singularAt).toBe(1);
    expect(tr.pivots).toHaveLength(1);
  });
});

describe('barycentricTrace', () => {
  it('property: its t and replaced row are barycentric()’s, bit for bit', () => {
    fc.assert(
      fc.property(point, point, point, point, (A, B, C, T) => {
        const r = barycentric(A, B, C, T);
        const tr = barycentricTrace(A, B, C, T);
        if (!r.ok) {
          expect(tr).toBeNull();
          return;
        }
        expect(tr!.t).toEqual(r.t);
        expect(tr!.replacement?.row ?? null).toBe(r.replacedRow);
        for (let i = 0; i < 3; i++) expect(tr!.terms[i].reduce((s, x) => s + x, 0)).toBe(r.t[i]);
      }),
    );
  });
  it('a singular [A B C] (A at the origin, all in z = 0): the z row becomes t1 + t2 + t3 = 1', () => {
    const tr = barycentricTrace([0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.3, 0])!;
    expect(tr.det).toBe(0);
    expect(tr.first.inverse).toBeNull();
    expect(tr.replacement).toMatchObject({ k: 1, row: 2, dets: [0, 0, 1], rhs: [0.2, 0.3, 1] });
    expect(tr.replacement!.matrix[2]).toEqual([1, 1, 1]);
    expect(tr.t[0]).toBeCloseTo(0.5, 15);
    expect(tr.t[1]).toBeCloseTo(0.2, 15);
    expect(tr.t[2]).toBeCloseTo(0.3, 15);
  });
});

describe('baryWalk', () => {
  const P = [
    [1, 2, 0.5],
    [-1, 3, 2],
    [2, -1, 4],
    [0.9, 0.8, 2.7],
  ];
  it('an invertible [A B C]: the system, det, three pivots, t = [A B C]⁻¹ T and the check', () => {
    const tr = barycentricTrace(P[0], P[1], P[2], P[3])!;
    const w = baryWalk(tr, P);
    expect(w.map((s) => s.name)).toEqual(['system', 'det', 'pivot1', 'pivot2', 'pivot3', 'solve', 'check']);
    expect(w[0].lines[0]).toBe('1·t1 + -1·t2 + 2·t3 = 0.9');
    expect(w[1].sentence).toMatch(/^det \[A B C\] = 27\.5 ≠ 0: invertible/); // 1(12 + 2) + 1(8 + 0.5) + 2(4 − 1.5)
    expect(w[2].sentence).toContain('rows 2 and 1 swapped'); // column 1's largest |entry| is A_y = 2
    expect(w[4].sentence).toContain('The left half is I');
    expect(w[5].lines[0]).toMatch(/^t1 = .* = 0\.2$/);
    expect(w[5].lines[2]).toMatch(/^t3 = .* = 0\.5$/);
    expect(w[6].lines[0]).toBe('t1 + t2 + t3 = 1');
    expect(w[6].lines[2]).toBe(`all t_i ≥ 0: ${baryVerdict(tr.result)}`);
    expect(baryVerdict(tr.result)).toBe('T lies in the plane of the triangle, inside the triangle.');
  });
  it('a singular one has the replacement step; outside and off the plane are said with the reason', () => {
    const sing = baryWalk(barycentricTrace([0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.3, 0])!, [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
      [0.2, 0.3, 0],
    ]);
    expect(sing.map((s) => s.name)).toEqual(['system', 'det', 'replace', 'pivot1', 'pivot2', 'pivot3', 'solve', 'check']);
    expect(sing[1].sentence).toContain('singular (Gauss–Jordan finds no usable pivot in column 1)');
    expect(sing[2].sentence).toContain(
      'the x row: |det| = 0, the y row: |det| = 0, the z row: |det| = 1; the z row gives the largest |det|',
    );
    expect(sing[2].mats[0].hiRow).toBe(2);
    const outsideP = [P[0], P[1], P[2], [2 * 1 - 0.5 * -1 - 0.5 * 2, 2 * 2 - 0.5 * 3 + 0.5, 2 * 0.5 - 0.5 * 2 - 0.5 * 4]];
    const out = baryWalk(barycentricTrace(outsideP[0], outsideP[1], outsideP[2], outsideP[3])!, outsideP);
    expect(out.at(-1)!.lines[2]).toBe('t2 = -0.5 < 0, t3 = -0.5 < 0: T lies in the plane of the triangle, outside the triangle.');
    const offP = [P[0], P[1], P[2], [5, 5, 5]];
    const off = baryWalk(barycentricTrace(offP[0], offP[1], offP[2], offP[3])!, offP);
    expect(off.at(-1)!.lines[2]).toBe('the sum is not 1: T does not lie in the plane of the triangle.');
  });
});

describe('solveTrace and solveWalk (1.4.2)', () => {
  const split = (k: number[]) =>
    [[0, 1, 2].map((i) => [k[4 * i], k[4 * i + 1], k[4 * i + 2]]), [0, 1, 2].map((i) => k[4 * i + 3])] as const;
  it('property: the eliminated rows give solveLinearSystem’s solution bit for bit, its kind and rank', () => {
    const small = fc.integer({ min: -3, max: 3 });
    fc.assert(
      fc.property(fc.array(fc.oneof(small, entry), { minLength: 12, maxLength: 12 }), (k) => {
        const [a, b] = split(k);
        const tr = solveTrace(a, b);
        const r = solveLinearSystem(a, b);
        expect(tr.result).toEqual(r);
        expect(tr.columns).toHaveLength(3);
        const rows = tr.columns[2].rows;
        if (r.kind === 'unique') tr.pivotCol.forEach((c, i) => expect(rows[i][3] / rows[i][c]).toBe(r.solution[c]));
        else expect(tr.pivotCol.length).toBe(r.rank);
      }),
    );
  });
  it("the assignment's example: the system, three columns (row 3 swapped up first), x = 1, y = 2, z = 3", () => {
    const w = solveWalk(solveTrace(...split([1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13])));
    expect(w.map((s) => s.name)).toEqual(['system', 'col1', 'col2', 'col3', 'solution']);
    expect(w[0].lines[1]).toBe('-1·x + -2·y + 1·z = -2');
    expect(w[1].sentence).toMatch(/^column 1 \(x\): rows 3 and 1 swapped .*; pivot 2; row 2 \+ 0\.5 × row 1; row 3 − 0\.5 × row 1\.$/);
    expect(w[4].lines.at(-1)).toBe('[x y z] = [1 2 3]');
    expect(w[4].lines[0]).toMatch(/^x = .* = 1$/);
  });
  it('a singular system: the column without a pivot is skipped; no solution or infinitely many', () => {
    const none = solveWalk(solveTrace(...split([1, 1, 1, 6, 2, 2, 2, 1, 1, 2, 3, 4])));
    expect(none.find((s) => s.sentence.includes('no usable pivot'))).toBeDefined();
    expect(none.at(-1)!.lines.at(-1)).toBe('The system is singular and inconsistent: it has no solution.');
    expect(none.at(-1)!.lines[0]).toMatch(/^row 3: 0·x \+ 0·y \+ 0·z = \S+$/);
    const many = solveWalk(solveTrace(...split([1, 1, 1, 6, 2, 2, 2, 12, 1, 2, 3, 4])));
    expect(many.at(-1)!.lines).toEqual([
      'rank 2 < 3: the rows below the pivots read 0 = 0',
      'The system is singular: it has infinitely many solutions (rank 2).',
    ]);
  });
});
