import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { convexHullClockwise } from './polygon-helpers.ts';
import {
  analysePolygon,
  edgeCoefficients,
  isClockwise,
  testPoint,
  pointMessage,
  orientationCriterion,
  type Point,
} from '../../../src/raster/polygon.ts';

const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];

describe('the assignment example polygon (3.6)', () => {
  it('has edge coefficients a = y_i − y_{i+1}, b = −x_i + x_{i+1}, c = x_i·y_{i+1} − x_{i+1}·y_i', () => {
    expect(edgeCoefficients(EXAMPLE)).toEqual([
      [200 - 350, -50 + 150, 50 * 350 - 150 * 200],
      [350 - 150, -150 + 300, 150 * 150 - 300 * 350],
      [150 - 50, -300 + 100, 300 * 50 - 100 * 150],
      [50 - 200, -100 + 50, 100 * 200 - 50 * 50],
    ]);
  });

  it('is clockwise by criterion 3.2 and (150,200) is inside', () => {
    expect(orientationCriterion(EXAMPLE).every((v) => v < 0)).toBe(true);
    expect(isClockwise(EXAMPLE)).toBe(true);
    const a = analysePolygon(EXAMPLE);
    expect(a).toMatchObject({ clockwise: true, reversed: false, convex: true, shape: 'convex' });
    expect(a.vertices).toEqual(EXAMPLE);
    expect(testPoint(a.edges, 150, 200)).toBe('inside');
    expect(pointMessage(testPoint(a.edges, 150, 200))).toBe('POINT V IS INSIDE OF POLYGON !');
    expect(pointMessage(testPoint(a.edges, 10, 10))).toBe('POINT V IS OUTSIDE OF POLYGON !');
  });

  it('given counter-clockwise, is reversed and its edges recomputed', () => {
    const ccw = [...EXAMPLE].reverse();
    expect(isClockwise(ccw)).toBe(false);
    const a = analysePolygon(ccw);
    expect(a).toMatchObject({ clockwise: false, reversed: true, convex: true });
    expect(isClockwise(a.vertices)).toBe(true);
    expect(a.edges).toEqual(edgeCoefficients(a.vertices));
    expect(testPoint(a.edges, 150, 200)).toBe('inside');
    // the reversed order is a rotation of the original clockwise one
    const i = a.vertices.findIndex((p) => p[0] === EXAMPLE[0][0] && p[1] === EXAMPLE[0][1]);
    expect([...a.vertices.slice(i), ...a.vertices.slice(0, i)]).toEqual(EXAMPLE);
  });

  it('puts vertices and points on the sides ON THE EDGE', () => {
    const { edges } = analysePolygon(EXAMPLE);
    for (const [x, y] of EXAMPLE) expect(testPoint(edges, x, y)).toBe('edge');
    expect(testPoint(edges, 100, 275)).toBe('edge'); // midpoint of V0 V1
    expect(testPoint(edges, 200, 100)).toBe('edge'); // midpoint of V2 V3
    expect(testPoint(edges, 101, 275)).toBe('inside');
    expect(testPoint(edges, 99, 275)).toBe('outside');
    // on the line of V0 V1 beyond V1: outside, not "edge"
    expect(testPoint(edges, 250, 500)).toBe('outside');
    expect(pointMessage('edge')).toMatch(/ON THE EDGE/);
  });
});

describe('degenerate and non-convex input', () => {
  it('names fewer than three distinct vertices and all-collinear vertices', () => {
    expect(
      analysePolygon([
        [1, 1],
        [5, 5],
      ]).shape,
    ).toBe('too-few');
    expect(
      analysePolygon([
        [1, 1],
        [5, 5],
        [5, 5],
        [1, 1],
      ]),
    ).toMatchObject({ shape: 'too-few', dropped: 2, convex: false });
    expect(
      analysePolygon([
        [0, 0],
        [2, 2],
        [5, 5],
        [9, 9],
      ]),
    ).toMatchObject({ shape: 'collinear', convex: false });
  });

  it('calls a dart, a bow tie and a pentagram not convex, and reverses a counter-clockwise dart', () => {
    const dart: Point[] = [
      [0, 0],
      [10, 10],
      [20, 0],
      [10, 4],
    ]; // clockwise, reflex vertex at (10,4)
    expect(analysePolygon(dart)).toMatchObject({ shape: 'not-convex', clockwise: true, reversed: false });
    expect(analysePolygon([...dart].reverse())).toMatchObject({ shape: 'not-convex', clockwise: false, reversed: true });
    expect(
      analysePolygon([
        [0, 0],
        [10, 10],
        [10, 0],
        [0, 10],
      ]).shape,
    ).toBe('not-convex');
    const star: Point[] = [0, 2, 4, 1, 3].map((k) => [
      Math.round(100 * Math.cos((2 * Math.PI * k) / 5)),
      Math.round(100 * Math.sin((2 * Math.PI * k) / 5)),
    ]);
    expect(analysePolygon(star).shape).toBe('not-convex');
    // a triangle listed twice is not a simple polygon
    expect(
      analysePolygon([
        [0, 0],
        [0, 10],
        [10, 0],
        [0, 0],
        [0, 10],
        [10, 0],
      ]).shape,
    ).toBe('not-convex');
  });

  it('accepts a vertex in the middle of a side and drops a repeated click', () => {
    const sq: Point[] = [
      [0, 0],
      [0, 5],
      [0, 10],
      [10, 10],
      [10, 10],
      [10, 0],
    ];
    const a = analysePolygon(sq);
    expect(a).toMatchObject({ shape: 'convex', clockwise: true, reversed: false, dropped: 1 });
    expect(a.vertices.length).toBe(5);
  });

  it('agrees with the sign of the area on random convex polygons in either order', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })), { minLength: 3, maxLength: 12 }),
        (raw) => {
          const hull = convexHullClockwise(raw);
          if (hull.length < 3) return;
          expect(analysePolygon(hull)).toMatchObject({ convex: true, clockwise: true, reversed: false });
          expect(analysePolygon([...hull].reverse())).toMatchObject({ convex: true, clockwise: false, reversed: true });
        },
      ),
      { numRuns: 500 },
    );
  });
});
