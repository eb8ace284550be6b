// #/polygon's point test walked edge by edge (3.3, step 7 of 3.6): each edge's a, b, c (src/raster/polygon-trace.ts)
// and a·x + b·y + c at V with its sign, and the last step's verdict, which is the page's.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { analysePolygon, pointMessage, testPoint, type Point } from '../../../src/raster/polygon.ts';
import { edgeTerms, walkVerdict } from '../../../src/raster/polygon-trace.ts';
import { legend, sideWords, stepSentence, verdictSentence, whyNoWalk } from '../../../src/labs/polygon/point-test.ts';

const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];

describe('the point test edge by edge on the assignment’s polygon', () => {
  const a = analysePolygon(EXAMPLE);
  it('(150,200) is on the inner side of every edge: every value < 0, INSIDE', () => {
    const ts = edgeTerms(a, 150, 200);
    expect(ts.map((t) => [t.a, t.b, t.c])).toEqual([
      [-150, 100, -12500],
      [200, 150, -82500],
      [100, -200, 0],
      [-150, -50, 17500],
    ]);
    expect(ts.map((t) => t.value)).toEqual([
      -150 * 150 + 100 * 200 - 12500,
      200 * 150 + 150 * 200 - 82500,
      100 * 150 - 200 * 200,
      -150 * 150 - 50 * 200 + 17500,
    ]);
    expect(ts.every((t) => t.sign === -1)).toBe(true);
    expect(walkVerdict(a, 150, 200)).toBe('inside');
    expect(stepSentence(a, 150, 200, 0)).toBe(
      'Edge b0 (1 of 4), V0 (50, 200) → V1 (150, 350): a = -150, b = 100, c = -12500; at V = (150, 200): (-150)·150 + 100·200 + (-12500) = -15000 < 0: V is on the inner side of b0.',
    );
    expect(stepSentence(a, 150, 200, 3)).toMatch(
      /< 0: V is on the inner side of b3\. Verdict: every value < 0 \(3\.4\): POINT V IS INSIDE OF POLYGON !$/,
    );
    expect(stepSentence(a, 150, 200, 2)).not.toContain('Verdict');
  });
  it('(280,300) is outside b1 only: its value is > 0 and the verdict names it', () => {
    const ts = edgeTerms(a, 280, 300);
    expect(ts.map((t) => t.sign)).toEqual([-1, 1, -1, -1]);
    expect(stepSentence(a, 280, 300, 1)).toContain('= 18500 > 0: V is on the outer side of b1, so V is outside (3.3).');
    expect(verdictSentence(a, 280, 300)).toBe('Verdict: a value > 0 at b1: POINT V IS OUTSIDE OF POLYGON !');
  });
  it('a second positive edge says it was settled before; a point on b0 is ON THE EDGE', () => {
    expect(edgeTerms(a, 0, 200).map((t) => t.sign)).toEqual([1, -1, -1, 1]);
    expect(stepSentence(a, 0, 200, 0)).toContain('so V is outside (3.3).');
    expect(stepSentence(a, 0, 200, 3)).toContain('so V is outside (3.3), as at an earlier edge.');
    expect(edgeTerms(a, 100, 275)[0].value).toBe(0);
    expect(stepSentence(a, 100, 275, 0)).toContain('= 0: V is on the line of b0.');
    expect(verdictSentence(a, 100, 275)).toBe('Verdict: no value > 0, = 0 at b0: POINT V IS ON THE EDGE OF POLYGON !');
  });
  it('the table’s last column and the legend say which sign is outside', () => {
    expect([-1, 0, 1].map((s) => sideWords(s as -1 | 0 | 1, true))).toEqual(['inner side', 'on the line', 'outer side: V outside']);
    expect(sideWords(1, false)).toBe('outer side');
    expect(legend(a)).toContain('> 0 (red) its outer side: then V is outside (3.3)');
  });
});

describe('the walk against the page’s point test', () => {
  const pt = fc.tuple(fc.integer({ min: 0, max: 359 }), fc.integer({ min: 0, max: 379 }));
  it('for a convex polygon in either order: each value is a·x + b·y + c of its edge, and the verdict is testPoint’s', () => {
    fc.assert(
      fc.property(fc.boolean(), pt, (reverse, [x, y]) => {
        const input = reverse ? [...EXAMPLE].reverse() : EXAMPLE;
        const a = analysePolygon(input);
        const order = a.vertices; // clockwise: the input, or the input reversed (3.2)
        expect(order).toEqual(EXAMPLE);
        edgeTerms(a, x, y).forEach((t, i) => {
          const [x0, y0] = order[i],
            [x1, y1] = order[(i + 1) % order.length];
          const v = (y0 - y1) * x + (x1 - x0) * y + (x0 * y1 - x1 * y0);
          expect(t.value).toBe(v);
          expect(t.sign).toBe(Math.sign(v) || 0);
        });
        const r = testPoint(a.edges, x, y);
        expect(walkVerdict(a, x, y)).toBe(r);
        expect(stepSentence(a, x, y, 3).endsWith(pointMessage(r))).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});

describe('polygons the page does not test', () => {
  it('not convex: walked, but no verdict, and what 3.3 would wrongly say', () => {
    const dent = analysePolygon([
      [50, 50],
      [50, 300],
      [120, 120],
      [300, 300],
      [300, 50],
    ]);
    expect(dent.convex).toBe(false);
    expect(whyNoWalk(dent)).toBe('');
    expect(walkVerdict(dent, 100, 200)).toBe('none');
    expect(verdictSentence(dent, 100, 200)).toMatch(
      /^No verdict: the polygon is not convex and criterion 3\.3 holds only for a convex polygon \(applied anyway it would say outside \(> 0 at b\d/,
    );
    expect(stepSentence(dent, 100, 200, 0)).not.toContain('so V is outside');
    expect(legend(dent)).toContain('which here does not make V outside');
  });
  it('open or degenerate: nothing to walk, and why', () => {
    expect(whyNoWalk(null)).toBe('Close the polygon to test V edge by edge.');
    expect(
      whyNoWalk(
        analysePolygon([
          [0, 0],
          [5, 5],
          [9, 9],
        ]),
      ),
    ).toBe('No point test: the polygon is degenerate (all vertices lie on one line).');
  });
});
