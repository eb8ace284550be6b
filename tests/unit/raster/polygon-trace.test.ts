// Lab 3's procedures item by item (src/raster/polygon-trace.ts) against the loops that fill and test:
// the crossings of a scanline give the L and D of the fill (3.4), the edge terms give the values
// and the verdict of the point test (3.3).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { analysePolygon, edgeValue, testPoint, type Point } from '../../../src/raster/polygon.ts';
import { walkScanlines } from '../../../src/raster/polygon-fill.ts';
import { scanlineCrossings, edgeTerms, walkVerdict } from '../../../src/raster/polygon-trace.ts';
import { convexHullClockwise } from './polygon-helpers.ts';

const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];
const convex = fc
  .array(fc.tuple(fc.integer({ min: -50, max: 400 }), fc.integer({ min: -50, max: 400 })), { minLength: 3, maxLength: 12 })
  .map(convexHullClockwise)
  .filter((p) => p.length >= 3);

describe('the crossings of a scanline', () => {
  it('on the assignment’s polygon at y = 109: b3 gives L, b2 gives D = 218, and every edge is left or right', () => {
    const c = scanlineCrossings(analysePolygon(EXAMPLE).edges, 109);
    expect(c.map((k) => k.kind)).toEqual(['L', 'D', 'D', 'L']);
    expect(c.filter((k) => k.wins).map((k) => [k.edge, k.kind, k.x])).toEqual([
      [2, 'D', 218],
      [3, 'L', (-(-50) * 109 - 17500) / -150],
    ]);
  });

  it('a horizontal edge is skipped and never wins', () => {
    const c = scanlineCrossings(
      analysePolygon([
        [10, 10],
        [10, 20],
        [20, 10],
      ]).edges,
      12,
    );
    expect(c.filter((k) => k.kind === 'horizontal')).toEqual([{ edge: 2, x: null, kind: 'horizontal', wins: false }]);
  });

  it('property: on every scanline of a convex polygon the winners are the fill’s L and D (clamped to the extent as step 9 starts them)', () => {
    fc.assert(
      fc.property(convex, (pts) => {
        const a = analysePolygon(pts);
        if (!a.convex) return;
        const xs = a.vertices.map((v) => v[0]);
        const xmin = Math.min(...xs),
          xmax = Math.max(...xs);
        const fill: number[] = [],
          walk: number[] = [];
        walkScanlines(a.vertices, (y, _from, _to, L, D) => {
          const c = scanlineCrossings(a.edges, y);
          const l = c.find((k) => k.wins && k.kind === 'L'),
            d = c.find((k) => k.wins && k.kind === 'D');
          fill.push(y, L, D);
          walk.push(y, Math.max(xmin, l?.x ?? -Infinity), Math.min(xmax, d?.x ?? Infinity));
        });
        expect(walk).toEqual(fill);
      }),
      { numRuns: 200 },
    );
  });
});

describe('the point test edge by edge', () => {
  it('property: each term is a·x + b·y + c of its edge with its sign, and the verdict is testPoint’s (none when not convex)', () => {
    fc.assert(
      fc.property(convex, fc.integer({ min: -60, max: 410 }), fc.integer({ min: -60, max: 410 }), (pts, x, y) => {
        const a = analysePolygon(pts);
        const ts = edgeTerms(a, x, y);
        expect(ts.length).toBe(a.edges.length);
        ts.forEach((t, i) => {
          expect([t.a, t.b, t.c]).toEqual(a.edges[i]);
          expect(t.value).toBe(edgeValue(a.edges[i], x, y));
          expect(t.sign).toBe(Math.sign(t.value) || 0);
          expect(t.from).toEqual(a.vertices[i]);
        });
        expect(walkVerdict(a, x, y)).toBe(a.convex ? testPoint(a.edges, x, y) : 'none');
      }),
      { numRuns: 300 },
    );
  });
});
