// Lines by Bresenham's procedure with integer arithmetic only (assignment 2, question 2.7):
// every octant, both endpoints drawn, pixels in drawing order from (x1, y1).
import type { Framebuffer } from './framebuffer.ts';

/** Calls plot(x, y) for each pixel of the line from (x1, y1) to (x2, y2), in order. Integer input. */
export function bresenham(x1: number, y1: number, x2: number, y2: number, plot: (x: number, y: number) => void): void {
  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  let x = x1, y = y1;
  if (dx >= dy) {
    let e = 2 * dy - dx; // decision variable, scaled by 2·dx so it stays an integer
    for (let i = 0; i <= dx; i++) {
      plot(x, y);
      if (e > 0) { y += sy; e -= 2 * dx; }
      e += 2 * dy;
      x += sx;
    }
  } else {
    let e = 2 * dx - dy;
    for (let i = 0; i <= dy; i++) {
      plot(x, y);
      if (e > 0) { x += sx; e -= 2 * dy; }
      e += 2 * dx;
      y += sy;
    }
  }
}

/** Draws a line into the framebuffer; pixels outside it are skipped. */
export function drawLine(fb: Framebuffer, x1: number, y1: number, x2: number, y2: number, color: number): void {
  x1 = Math.round(x1); y1 = Math.round(y1); x2 = Math.round(x2); y2 = Math.round(y2);
  const W = fb.width, Hh = fb.height, c = fb.color;
  bresenham(x1, y1, x2, y2, (x, y) => {
    if (x >= 0 && y >= 0 && x < W && y < Hh) c[(Hh - 1 - y) * W + x] = color;
  });
}
