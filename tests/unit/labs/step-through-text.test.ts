// The words of the step-throughs: #/line's sentence for a step of either procedure, and
// #/polygon's intersections of the edges with the walk's scanline (3.4, steps 11–14).
import { describe, it, expect } from 'vitest';
import { bresenhamTrace, bresenhamFloatTrace } from '../../../src/raster/line-trace.ts';
import { stepSentence, decision } from '../../../src/labs/line/steps.ts';
import { crossings, crossingText, walkRange } from '../../../src/labs/polygon/walk.ts';
import type { Params } from '../../../src/labs/polygon/params.ts';

describe("#/line's step sentences", () => {
  const tr = bresenhamTrace(10, 10, 16, 13); // d = 0, −6, 0, −6, 0, −6, 0
  it('names the pixel, d before and after, the decision and the candidates', () => {
    expect(stepSentence(tr, 0, 'd')).toBe(
      'Pixel 1 of 7: (10, 10). d = 0, a tie: y steps (the pixel on the left of the line); d after = -6. Candidates (11, 10) at d1 = 0.5 and (11, 11) at d2 = 0.5; next (11, 11).',
    );
    expect(stepSentence(tr, 1, 'd')).toContain(
      'd = -6 < 0, y stays; d after = 0. Candidates (12, 11) at d1 = 0 and (12, 12) at d2 = 1; next (12, 11).',
    );
    expect(stepSentence(tr, 6, 'd')).toMatch(/^Pixel 7 of 7: \(16, 13\), the last one\. d = 0/);
    expect(stepSentence(tr, 6, 'd')).not.toContain('Candidates');
  });
  it('a steep line steps x; the float procedure speaks of D and has no tie rule', () => {
    const steep = bresenhamTrace(0, 0, 1, 5);
    expect(decision(steep.steps[0], 'd', 'x')).toMatch(/x (steps|stays)$/);
    const f = bresenhamFloatTrace(10, 10, 16, 13);
    expect(stepSentence(f, 0, 'D')).toContain('D = 0, not > 0: y stays; D after = 0.5.');
    expect(decision(bresenhamFloatTrace(3, 3, 3, 9).steps[0], 'D', 'y')).toBe('the procedure has no D (x2 = x1)');
  });
});

describe("#/polygon's crossings of the scanline", () => {
  const p = {
    pts: [
      [50, 200],
      [150, 350],
      [300, 150],
      [100, 50],
    ],
    closed: true,
  } as unknown as Params;
  it('each edge as left (L) or right (D), the largest left and the smallest right marked', () => {
    expect(walkRange(p)).toEqual([50, 349]);
    const c = crossings(p, 109);
    expect(c.map((k) => k.kind)).toEqual(['L', 'D', 'D', 'L']);
    expect(c.filter((k) => k.wins).map((k) => [k.edge, k.kind])).toEqual([
      [2, 'D'],
      [3, 'L'],
    ]);
    expect(c[2].x).toBe(218);
    expect(crossingText(c[3])).toBe('b3: x = 80.33, left edge → L (step 13), the largest: L');
    expect(crossingText(c[0])).toBe('b0: x = -10.67, left edge → L (step 13)');
  });
  it('a horizontal edge is skipped (step 11); an open polygon has no walk', () => {
    const t = {
      pts: [
        [10, 10],
        [10, 20],
        [20, 10],
      ],
      closed: true,
    } as unknown as Params;
    expect(crossings(t, 12).some((k) => k.kind === 'horizontal' && k.x === null)).toBe(true);
    expect(walkRange({ ...t, pts: t.pts.slice(), closed: false } as Params)).toBeNull();
  });
});
