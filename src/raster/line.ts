// Lines by Bresenham's procedure with integer arithmetic only (assignment 2, question 2.7):
// every octant, both endpoints drawn, pixels in drawing order from (x1, y1).
//
// Tie rule (the ideal line passes exactly half-way between two pixels of the minor axis): take the
// pixel on the left of the line (smaller x at the same y). A steep line takes the left pixel, a
// flat rising line the upper one, a flat falling line the lower one. That is what WebGL does with
// a 1-pixel line here (measured on SwiftShader): the line is a thin parallelogram whose left edges
// own the pixel centres lying on them. The rule does not depend on the direction, so drawing
// V2 → V1 gives the same set of pixels as V1 → V2.
import type { Framebuffer } from './framebuffer.ts';

/** Calls plot(x, y) for each pixel of the line from (x1, y1) to (x2, y2), in order. Integer input. */
export function bresenham(x1: number, y1: number, x2: number, y2: number, plot: (x: number, y: number) => void): void {
  const dx = Math.abs(x2 - x1),
    dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1,
    sy = y2 >= y1 ? 1 : -1;
  let x = x1,
    y = y1;
  if (dx >= dy) {
    // e = 2·dx·(distance of the line above the midpoint between the two candidate rows), an integer.
    // Step when e > 0; at a tie (e = 0) step only when the stepped pixel is the left one, which
    // is the case exactly when the line goes right (sx = +1), whatever the sign of the slope.
    const tie = sx > 0 ? -1 : 0;
    let e = 2 * dy - dx;
    for (let i = 0; i <= dx; i++) {
      plot(x, y);
      if (e > tie) {
        y += sy;
        e -= 2 * dx;
      }
      e += 2 * dy;
      x += sx;
    }
  } else {
    const tie = sx < 0 ? -1 : 0; // y-major: ties go left
    let e = 2 * dx - dy;
    for (let i = 0; i <= dy; i++) {
      plot(x, y);
      if (e > tie) {
        x += sx;
        e -= 2 * dy;
      }
      e += 2 * dx;
      y += sy;
    }
  }
}

/**
 * The pixels of the line as a flat Int32Array x0, y0, x1, y1, … in drawing order
 * (max(|dx|, |dy|) + 1 pixels).
 */
export function linePixels(x1: number, y1: number, x2: number, y2: number): Int32Array {
  const n = Math.max(Math.abs(x2 - x1), Math.abs(y2 - y1)) + 1;
  const out = new Int32Array(2 * n);
  let k = 0;
  bresenham(x1, y1, x2, y2, (x, y) => {
    out[k++] = x;
    out[k++] = y;
  });
  return out;
}

/**
 * Draws a line into the framebuffer; pixels outside it are skipped. Same pixels as `bresenham`,
 * but the loop walks the index into `fb.color` directly (no call per pixel). Non-integer
 * endpoints are rounded.
 */
export function drawLine(fb: Framebuffer, x1: number, y1: number, x2: number, y2: number, color: number): void {
  x1 = Math.round(x1);
  y1 = Math.round(y1);
  x2 = Math.round(x2);
  y2 = Math.round(y2);
  const W = fb.width,
    H = fb.height,
    c = fb.color;
  const ink = color | 0; // int32 (same bits): stores faster than a heap double such as 0xffffffff
  const dx = Math.abs(x2 - x1),
    dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1,
    sy = y2 >= y1 ? 1 : -1;
  // Whole line inside: no bounds test per pixel. Otherwise test each pixel (still no call).
  const inside = x1 >= 0 && x2 >= 0 && x1 < W && x2 < W && y1 >= 0 && y2 >= 0 && y1 < H && y2 < H;
  const rowStep = -sy * W; // window y up = one row up in memory
  let x = x1,
    y = y1;
  let i = fb.rowStart(y1) + x1;
  if (dx >= dy) {
    const tie = sx > 0 ? -1 : 0;
    let e = 2 * dy - dx;
    const ex = 2 * dx,
      ey = 2 * dy;
    if (inside) {
      for (let k = 0; k <= dx; k++) {
        c[i] = ink;
        if (e > tie) {
          i += rowStep;
          e -= ex;
        }
        e += ey;
        i += sx;
      }
    } else {
      for (let k = 0; k <= dx; k++) {
        if (x >= 0 && y >= 0 && x < W && y < H) c[fb.rowStart(y) + x] = ink;
        if (e > tie) {
          y += sy;
          e -= ex;
        }
        e += ey;
        x += sx;
      }
    }
  } else {
    const tie = sx < 0 ? -1 : 0;
    let e = 2 * dx - dy;
    const ex = 2 * dx,
      ey = 2 * dy;
    if (inside) {
      for (let k = 0; k <= dy; k++) {
        c[i] = ink;
        if (e > tie) {
          i += sx;
          e -= ey;
        }
        e += ex;
        i += rowStep;
      }
    } else {
      for (let k = 0; k <= dy; k++) {
        if (x >= 0 && y >= 0 && x < W && y < H) c[fb.rowStart(y) + x] = ink;
        if (e > tie) {
          x += sx;
          e -= ey;
        }
        e += ex;
        y += sy;
      }
    }
  }
}
