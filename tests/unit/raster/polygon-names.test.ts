// The analysis names vertices and edges the way its own table does (the
// order used, after a reversal), and says which edges break criterion (3.2).
import { describe, it, expect } from 'vitest';
import * as polygon from '../../../src/raster/polygon.ts';
import { analysePolygon, type Point } from '../../../src/raster/polygon.ts';

const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];
const DART: Point[] = [
  [0, 0],
  [10, 10],
  [20, 0],
  [10, 4],
]; // clockwise, reflex vertex V3 = (10,4)
const orientationMessage = (a: polygon.PolygonAnalysis): string => {
  const f = (polygon as Record<string, unknown>).orientationMessage;
  expect(typeof f, 'orientationMessage is exported').toBe('function');
  return (f as (a: polygon.PolygonAnalysis) => string)(a);
};

describe('vertex names after a reversal', () => {
  it('source maps each vertex of the order used back to its place in the input', () => {
    const a = analysePolygon([...EXAMPLE].reverse());
    expect(a.vertices).toEqual(EXAMPLE);
    expect(a.source).toEqual([3, 2, 1, 0]);
    expect(analysePolygon(EXAMPLE).source).toEqual([0, 1, 2, 3]);
    // a repeated click is dropped: the input index of every kept vertex is still right
    const b = analysePolygon([
      [0, 0],
      [0, 10],
      [0, 10],
      [10, 10],
      [10, 0],
      [0, 0],
    ]);
    expect(b.vertices).toEqual([
      [0, 0],
      [0, 10],
      [10, 10],
      [10, 0],
    ]);
    expect(b.source).toEqual([0, 1, 3, 4]);
    const c = analysePolygon([
      [10, 0],
      [10, 10],
      [10, 10],
      [0, 10],
      [0, 0],
    ]); // counter-clockwise, one repeat
    expect(c.source.map((i) => [10, 10, 10, 0, 0][i])).toEqual(c.vertices.map((p) => p[0]));
    expect(c.source).toEqual([4, 3, 1, 0]);
  });

  it('the reason a polygon is not convex names vertices as the table does, in either input order', () => {
    const cw = analysePolygon(DART),
      ccw = analysePolygon([...DART].reverse());
    expect(ccw.vertices).toEqual(cw.vertices);
    expect(cw.reason).toBe('not convex: V0 lies outside the line of edge V2→V3');
    expect(ccw.reason).toBe(cw.reason);
    // the named vertex really is on the outer side of the named edge in the order used
    const [x, y] = ccw.vertices[0];
    expect(polygon.edgeValue(ccw.edges[2], x, y)).toBeGreaterThan(0);
  });
});

describe('what the page says about criterion 3.2', () => {
  it('a clockwise convex polygon: 3.2 holds for every edge', () => {
    expect(orientationMessage(analysePolygon(EXAMPLE))).toBe(
      'The vertices are in clockwise order: criterion 3.2 holds (V_i+2 · b_i < 0 for every edge).',
    );
  });
  it('a counter-clockwise convex polygon: 3.2 failed, the list was reversed', () => {
    expect(orientationMessage(analysePolygon([...EXAMPLE].reverse()))).toMatch(
      /^The vertices were not in clockwise order \(criterion 3\.2 fails\), so the list was reversed/,
    );
  });
  it('a vertex in the middle of a side: 3.2 holds with a zero, and the message says where', () => {
    const m = orientationMessage(
      analysePolygon([
        [0, 0],
        [0, 5],
        [0, 10],
        [10, 10],
        [10, 0],
      ]),
    );
    expect(m).toMatch(/criterion 3\.2 holds/);
    expect(m).toMatch(/≤ 0/);
    expect(m).toMatch(/= 0 at b0/);
    expect(m).not.toMatch(/< 0 for every edge/);
  });
  it('a concave polygon: names the edges that break 3.2, never "holds"', () => {
    const a = analysePolygon(DART);
    expect(a.criterion.map((v) => Math.sign(v))).toEqual([-1, -1, 1, -1]);
    const m = orientationMessage(a);
    expect(m).not.toMatch(/holds/);
    expect(m).toMatch(/criterion 3\.2 fails at edge b2 \(V_i\+2 · b_i > 0\)/);
    expect(m).toMatch(/^The outline turns the other way at V3: /); // b2 = V2 V3 and V0 on its outer side: the turn at V3
    const r = orientationMessage(analysePolygon([...DART].reverse()));
    expect(r).toMatch(/criterion 3\.2 fails at edge b2 /);
    expect(r).toMatch(/reversed/);
    // two reflex vertices: two edges named
    const two = analysePolygon([
      [0, 0],
      [0, 20],
      [5, 10],
      [10, 20],
      [15, 10],
      [20, 20],
      [20, 0],
    ]);
    expect(orientationMessage(two)).toMatch(/other way at V2, V4: criterion 3\.2 fails at edges b1, b3 /);
  });
  it('a pentagram satisfies 3.2 at every edge and is still not convex: the message does not call it convex', () => {
    const star: Point[] = [0, 4, 3, 2, 1].map((k) => [
      Math.round(100 * Math.cos((4 * Math.PI * k) / 5)),
      Math.round(100 * Math.sin((4 * Math.PI * k) / 5)),
    ]);
    const a = analysePolygon(star);
    expect(a.convex).toBe(false);
    const m = orientationMessage(a);
    expect(m).toMatch(/does not make it convex/);
  });
});
