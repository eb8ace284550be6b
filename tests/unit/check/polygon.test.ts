import { describe, expect, it } from 'vitest';
import { BORDER_NOTE } from '../../../src/check/specs/polygon.ts';
import { checkCode as check } from '../../check-utils.ts';

const EDGES = `function edges(points) {
  return points.map(([x0, y0], i) => { const [x1, y1] = points[(i + 1) % points.length]; return [y0 - y1, -x0 + x1, x0 * y1 - x1 * y0]; });
}`;

// Clockwise first (3.2, by the sign of the area), then 3.6's step 7; an edge counts as inside.
const CLOCKWISE = `function clockwise(points) {
  let s = 0;
  points.forEach(([x0, y0], i) => { const [x1, y1] = points[(i + 1) % points.length]; s += x0 * y1 - x1 * y0; });
  return s > 0 ? [...points].reverse() : points;
}
${EDGES}`;
const INSIDE = `${CLOCKWISE}
function insidePolygon(points, x, y) {
  return edges(clockwise(points)).every(([a, b, c]) => a * x + b * y + c <= 0);
}`;

// 3.6 steps 8–15 with our border rule: L ≤ x < D, y_min ≤ y < y_max.
const FILL = `${CLOCKWISE}
function fillPolygon(points, setPixel) {
  const p = clockwise(points), e = edges(p), n = p.length;
  const xs = p.map((q) => q[0]), ys = p.map((q) => q[1]);
  const ymax = Math.max(...ys);
  for (let y = Math.min(...ys); y < ymax; y++) {
    let L = Math.min(...xs), D = Math.max(...xs);
    for (let i = 0; i < n; i++) {
      const [a, b, c] = e[i];
      if (a === 0) continue;
      const xi = (-b * y - c) / a;
      if (p[i][1] < p[(i + 1) % n][1]) L = Math.max(L, xi); else D = Math.min(D, xi);
    }
    for (let x = Math.ceil(L); x < D; x++) setPixel(x, y);
  }
}`;

describe('edges', () => {
  it('passes a right solution on every case', async () => {
    expect(await check('edges', EDGES)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
  });

  it('fails edges with the wrong sign, naming the edge, on a small polygon', async () => {
    const v = await check('edges', EDGES.replace('[y0 - y1, -x0 + x1, x0 * y1 - x1 * y0]', '[y1 - y0, x0 - x1, x1 * y0 - x0 * y1]'));
    expect(v.firstFailure?.why).toMatch(/^edge \d \(V\d → V\d\) has the opposite sign/);
    expect((v.firstFailure!.input[0] as number[][]).length).toBe(3);
  });

  it('fails a list without the closing edge, and NaN, saying what was wrong', async () => {
    const open = await check('edges', EDGES.replace('return points.map', 'return points.slice(1).map'), 20);
    expect(open.firstFailure?.why).toMatch(/^returned 2 rows, expected 3$/);
    const nan = await check('edges', 'function edges(p) { return p.map(() => [NaN, 0, 0]); }', 5);
    expect(nan.firstFailure?.why).toBe('returned NaN at [0][0]');
  });
});

describe('insidePolygon', () => {
  it('passes a right solution on every case, clockwise or not', async () => {
    expect(await check('insidePolygon', INSIDE)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
  });

  it('fails a solution that counts a point on an edge as outside', async () => {
    const v = await check('insidePolygon', INSIDE.replace('<= 0', '< 0'));
    expect(v.firstFailure?.why).toMatch(/on the border, which counts as inside/);
  });

  it('fails a solution that does not reverse a counter-clockwise polygon', async () => {
    const v = await check('insidePolygon', INSIDE.replace('edges(clockwise(points))', 'edges(points)'));
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure?.why).toMatch(/expected (true|false)/);
  });

  it('fails a value that is not a boolean', async () => {
    const v = await check('insidePolygon', 'function insidePolygon() { return 1; }', 3);
    expect(v.firstFailure?.why).toBe('returned 1, expected true or false');
  });
});

describe('fillPolygon', () => {
  it('passes a right solution on every case, with no note', async () => {
    expect(await check('fillPolygon', FILL)).toMatchObject({ cases: 300, passed: 300, note: null, firstFailure: null });
  });

  it('passes the assignment’s closed border (L to D, y_min to y_max) with a note', async () => {
    const closed = FILL.replace('y < ymax', 'y <= ymax').replace('x < D', 'x <= D');
    expect(await check('fillPolygon', closed, 150)).toMatchObject({ passed: 150, note: BORDER_NOTE });
  });

  it('fails a fill missing its top row, shrunk to a small polygon', async () => {
    const v = await check('fillPolygon', FILL.replace('y < ymax', 'y < ymax - 1'), 100);
    expect(v.firstFailure?.why).toMatch(/pixel \(-?\d+, -?\d+\) is missing/);
    const pts = v.firstFailure!.input[0] as number[][];
    expect(pts.length).toBeLessThanOrEqual(4);
    expect(pts.flat().every((c) => Math.abs(c) <= 10)).toBe(true);
  });

  it('fails a fill that paints beyond a right edge', async () => {
    const v = await check('fillPolygon', FILL.replace('x < D', 'x < D + 1'), 100);
    expect(v.firstFailure?.why).toMatch(/is outside the polygon|is on the polygon’s border/);
  });

  it('tells a border pixel from one outside: a fill closed on the right but open at the top mixes the two border rules', async () => {
    for (const mixed of [FILL.replace('x < D', 'x <= D'), FILL.replace('y < ymax', 'y <= ymax')]) {
      const v = await check('fillPolygon', mixed, 300);
      const why = v.firstFailure!.why;
      expect(why).toMatch(
        /^pixel \(-?\d+, -?\d+\) (should not be set|is missing)( \(and \d+ more\))?: it is on the polygon’s border \((a vertex|on edge V\d → V\d)\)/,
      );
      expect(why).toMatch(/one rule/);
      expect(why).not.toMatch(/outside/);
    }
  });

  it('says a pixel outside the polygon is outside', async () => {
    const v = await check('fillPolygon', FILL.replace('setPixel(x, y)', 'setPixel(x, y), setPixel(x + 100, y)'), 20);
    expect(v.firstFailure!.why).toMatch(/^pixel \(-?\d+, -?\d+\) is outside the polygon/);
  });
});
