// The check of lab 2: line(x1, y1, x2, y2, setPixel), Bresenham's procedure (2.6.1) in every octant.
//
// Compared as a set of pixels (a pixel set twice is allowed) with ours (src/raster/line.ts), with
// one allowance: at a tie, where the ideal line passes exactly half-way between two pixels, the
// assignment's 2.6.1 steps only when D > 0, so it keeps the pixel of the row (column) it is on,
// where ours takes the pixel left of the line. Which of the two that is depends on the end the
// line is drawn from, and the assignment fixes neither the direction (a student may swap the end
// points so that x grows) nor how floating-point D rounds at 0. So a set passes, with a note, when
// it has exactly one pixel per step of the major axis, from end to end, each at most half a pixel
// from the ideal line (exactly half only at a tie). `bresenham261` below is that convention
// written out (2.6.1 extended to every octant, drawn from (x1, y1)): the reference the failure
// message is measured against when it is nearer to the student's pixels than ours is.
import type { CheckSpec, Json } from '../types.ts';
import { bresenham } from '../../raster/line.ts';
import {
  fail,
  keyX,
  keyY,
  pass,
  pixelDifference,
  pixelList,
  pixelsApart,
  pixelSet,
  pixelsOf,
  pixelsOfOutcome,
  samePixels,
  type Pixels,
} from '../compare.ts';

type LineCase = [number, number, number, number];

export const TIE_NOTE =
  'Ties went the other way: where the line passes exactly half-way between two pixels, your line keeps its row or column, as the assignment’s 2.6.1 does (it steps only when D > 0); ours takes the pixel left of the line. Both are accepted.';

/** 2.6.1 with integers (2.7), every octant, drawn from (x1, y1): at a tie (e = 0) it does not step. */
export function bresenham261(x1: number, y1: number, x2: number, y2: number, plot: (x: number, y: number) => void): void {
  const dx = Math.abs(x2 - x1),
    dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1,
    sy = y2 >= y1 ? 1 : -1;
  const major = Math.max(dx, dy),
    minor = Math.min(dx, dy);
  let x = x1,
    y = y1,
    e = 2 * minor - major; // 2·major·D with D = minor/major − 0.5 (step 3)
  for (let i = 0; i <= major; i++) {
    plot(x, y);
    if (e > 0) {
      if (dx >= dy) y += sy;
      else x += sx;
      e -= 2 * major;
    }
    e += 2 * minor;
    if (dx >= dy) x += sx;
    else y += sy;
  }
}

const collect = (draw: typeof bresenham, [x1, y1, x2, y2]: LineCase): Pixels => {
  const out: [number, number][] = [];
  draw(x1, y1, x2, y2, (x, y) => out.push([x, y]));
  return pixelsOf(out);
};
const ours = (c: LineCase) => collect(bresenham, c);

/** Exactly one pixel per step of the major axis, each within half a pixel of the ideal line. */
export function onLineEitherTie(got: Pixels, [x1, y1, x2, y2]: LineCase): boolean {
  const xMajor = Math.abs(x2 - x1) >= Math.abs(y2 - y1);
  // in (u, v) the major axis is u
  const [u1, v1, u2, v2] = xMajor ? [x1, y1, x2, y2] : [y1, x1, y2, x2];
  const du = u2 - u1,
    dv = v2 - v1;
  const seen = new Set<number>();
  for (const k of got) {
    const x = keyX(k),
      y = keyY(k);
    const u = xMajor ? x : y,
      v = xMajor ? y : x;
    if (u < Math.min(u1, u2) || u > Math.max(u1, u2) || seen.has(u)) return false;
    seen.add(u);
    if (du === 0) {
      if (v !== v1) return false;
    } else if (Math.abs(2 * (v - v1) * du - 2 * (u - u1) * dv) > Math.abs(du)) return false;
  }
  return seen.size === Math.abs(du) + 1;
}

const STARTER = `// Lab 2: Bresenham's procedure (2.6.1), for lines at any angle, with integers only (2.7).
// x1, y1, x2, y2: integers. Call setPixel(x, y) for every pixel of the line from (x1, y1) to
// (x2, y2), both end points included; y grows upwards (it does not matter here).
// 2.6.1 for 0–45°: D = y0/x0 − 0.5; for each x: colour (x, y); if D > 0 then y = y + 1, D = D − 1;
// x = x + 1, D = D + y0/x0. Extend it to every octant, vertical and horizontal lines, one point.
// The assignment's example: line(10, 10, 200, 100, setPixel).
function line(x1, y1, x2, y2, setPixel) {
  setPixel(x1, y1);
}
`;

// Mostly a modest range; sometimes as far as the assignment's example, so that it can shrink too.
const coord = (fc: typeof import('fast-check')) =>
  fc.oneof({ arbitrary: fc.integer({ min: -40, max: 40 }), weight: 9 }, { arbitrary: fc.integer({ min: -250, max: 250 }), weight: 1 });

const line: CheckSpec<LineCase> = {
  name: 'line',
  lab: 2,
  route: 'line',
  signature: 'line(x1, y1, x2, y2, setPixel)',
  starter: STARTER,
  style: 'pixels',
  arbitrary: (fc) => fc.tuple(coord(fc), coord(fc), coord(fc), coord(fc)),
  examples: [
    [10, 10, 200, 100], // the assignment's example
    // the eight octants
    [0, 0, 7, 3],
    [0, 0, 3, 7],
    [0, 0, -3, 7],
    [0, 0, -7, 3],
    [0, 0, -7, -3],
    [0, 0, -3, -7],
    [0, 0, 3, -7],
    [0, 0, 7, -3],
    // vertical, horizontal, both ways; diagonals; one point
    [2, -3, 2, 6],
    [2, 6, 2, -3],
    [-4, 1, 5, 1],
    [5, 1, -4, 1],
    [0, 0, 5, 5],
    [0, 0, -5, 5],
    [3, 3, 3, 3],
    // short lines: the last pixel
    [0, 0, 1, 0],
    [0, 0, 1, 1],
    [0, 0, 0, 1],
    // ties, both directions
    [0, 0, 4, 1],
    [4, 1, 0, 0],
    [0, 0, 1, -2],
    [-6, 3, 4, -1],
  ],
  expected: (c) => pixelList(ours(c)),
  judge: (c, o) => {
    const raw = pixelsOfOutcome(o);
    const got: Json = raw.length > 200 ? [...raw.slice(0, 200), { tooLong: raw.length }] : raw;
    const set = pixelSet(raw);
    if (typeof set === 'string') return fail(set, got);
    const want = ours(c);
    const same = samePixels(set, want);
    if (same) return pass(got);
    if (onLineEitherTie(set, c)) return pass(got, TIE_NOTE);
    if (!raw.length) return fail(`never called setPixel: ${pixelDifference(set, want)}`, got);
    // measure the difference against the nearer reference: ours, or 2.6.1 from either end
    const refs = [want, collect(bresenham261, c), collect(bresenham261, [c[2], c[3], c[0], c[1]])];
    const nearest = refs.reduce((a, b) => (pixelsApart(set, b) < pixelsApart(set, a) ? b : a));
    return fail(pixelDifference(set, nearest, 'is missing', 'is not on the line'), got);
  },
};

export const specs: CheckSpec[] = [line];
