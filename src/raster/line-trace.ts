// Traced versions of the two line procedures of lab 2: the same pixels as `bresenham`
// (line.ts) and `bresenhamFloat` (line-float.ts), plus, for every pixel, what the procedure knew
// when it drew it. Separate loops, so that the untraced functions stay as fast as they are; the
// tests check that the pixels are the same.
//
// One step per pixel, in drawing order:
// - d: the decision variable when the pixel is drawn (integer procedure: e = 2·dx·(t − ½) along
//   the major axis, see below; float procedure of 2.6.1: its D), dAfter: its value after the
//   step, which is the d of the next pixel;
// - stepped: the procedure's decision after drawing it (the minor coordinate changes); both
//   procedures take the decision once more after the last pixel, and it is reported as made;
// - straight / diagonal: the two candidates for the next pixel (one step along the major axis,
//   or along both axes), and d1 / d2 (2.4.1): the distances, along the minor axis, from the ideal
//   line at the next major coordinate to their centres. The integer procedure takes the nearer
//   one (d2 < d1 ⇔ stepped, ties by the tie rule of line.ts; the float one the same up to its
//   rounding, while it is within 0–45°); in terms of t, the signed offset of the
//   ideal line from `straight` towards `diagonal`: d1 = |t|, d2 = |1 − t|, and e = 2·d·(t − ½)
//   where d is the major extent (|dx| or |dy|).

/** A pixel, [x, y]. */
export type Pixel = [number, number];

export interface LineStep {
  /** The pixel drawn in this step. */
  x: number;
  y: number;
  /** The decision variable when the pixel is drawn; null where the procedure has none (float, x2 = x1). */
  d: number | null;
  /** The decision variable after the step (the next pixel's d); null as d. */
  dAfter: number | null;
  /** Whether the minor coordinate changes after this pixel (the procedure's decision). */
  stepped: boolean;
  /** Candidate next pixel one step along the major axis. */
  straight: Pixel;
  /** Candidate next pixel one step along both axes. */
  diagonal: Pixel;
  /** Distance (along the minor axis) from the ideal line to `straight`'s centre at the next major coordinate; null as d. */
  d1: number | null;
  /** The same for `diagonal`. */
  d2: number | null;
}

export interface LineTrace {
  /** The axis the procedure steps along every time ('x' for |dx| ≥ |dy|; the float procedure always 'x'). */
  major: 'x' | 'y';
  /** The pixels in drawing order (the same as the untraced procedure's). */
  pixels: Pixel[];
  /** One step per pixel. */
  steps: LineStep[];
}

/** Bresenham's integer procedure (line.ts), traced. Integer input. */
export function bresenhamTrace(x1: number, y1: number, x2: number, y2: number): LineTrace {
  const dx = Math.abs(x2 - x1),
    dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1,
    sy = y2 >= y1 ? 1 : -1;
  const xMajor = dx >= dy;
  const n = xMajor ? dx : dy; // major extent
  const minorExtent = xMajor ? dy : dx;
  const slope = n === 0 ? 0 : minorExtent / n; // minor per major step, 0 … 1
  const tie = xMajor ? (sx > 0 ? -1 : 0) : sx < 0 ? -1 : 0; // as in line.ts
  const pixels: Pixel[] = [],
    steps: LineStep[] = [];
  let x = x1,
    y = y1;
  let e = 2 * minorExtent - n;
  for (let i = 0; i <= n; i++) {
    pixels.push([x, y]);
    const minorDone = xMajor ? Math.abs(y - y1) : Math.abs(x - x1); // minor steps taken so far
    const t = slope * (i + 1) - minorDone; // ideal line at the next major coordinate, from `straight`
    const straight: Pixel = xMajor ? [x + sx, y] : [x, y + sy];
    const diagonal: Pixel = [x + sx, y + sy];
    const step: LineStep = { x, y, d: e, dAfter: e, stepped: e > tie, straight, diagonal, d1: Math.abs(t), d2: Math.abs(1 - t) };
    if (step.stepped) {
      if (xMajor) y += sy;
      else x += sx;
      e -= 2 * n;
    }
    e += 2 * minorExtent;
    if (xMajor) x += sx;
    else y += sy;
    step.dAfter = e;
    steps.push(step);
  }
  return { major: xMajor ? 'x' : 'y', pixels, steps };
}

/** The floating-point procedure of 2.6.1 (line-float.ts), traced: d is its D. */
export function bresenhamFloatTrace(x1: number, y1: number, x2: number, y2: number): LineTrace {
  const x0 = x2 - x1,
    y0 = y2 - y1; // step 2
  const pixels: Pixel[] = [],
    steps: LineStep[] = [];
  if (x0 === 0) {
    // y0 / x0 is ±∞ or NaN: the procedure has no D; line-float.ts draws the one pixel
    pixels.push([x1, y1]);
    steps.push({
      x: x1,
      y: y1,
      d: null,
      dAfter: null,
      stepped: false,
      straight: [x1 + 1, y1],
      diagonal: [x1 + 1, y1 + 1],
      d1: null,
      d2: null,
    });
    return { major: 'x', pixels, steps };
  }
  const m = y0 / x0;
  let D = m - 0.5; // step 3
  let x = x1,
    y = y1; // step 4
  for (let i = 0; i <= x0; i++) {
    pixels.push([x, y]); // step 6
    const t = y1 + m * (x + 1 - x1) - y; // the ideal line at x + 1, from (x + 1, y)
    const step: LineStep = {
      x,
      y,
      d: D,
      dAfter: D,
      stepped: D > 0,
      straight: [x + 1, y],
      diagonal: [x + 1, y + 1],
      d1: Math.abs(t),
      d2: Math.abs(1 - t),
    };
    if (step.stepped) {
      y = y + 1;
      D = D - 1;
    } // step 7
    x = x + 1;
    D = D + m; // step 8
    step.dAfter = D;
    steps.push(step);
  }
  return { major: 'x', pixels, steps };
}
