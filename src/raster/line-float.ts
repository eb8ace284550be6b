// The assignment's floating-point procedure (section 2.6.1), as written: valid for lines at 0–45°
// only. Kept so that a student can see where it breaks (steep lines stop short, lines going left
// draw nothing, lines going down come out flat) and where rounding of D differs from the integer
// version (`bresenham` in line.ts).
//
// One deliberate change: step 5 says "for i = 0 … < x0", which leaves out the end point V2; we
// run i = 0 … x0 so that both end points are drawn ("correctness of the end of line", 2.4).

/** Calls plot(x, y) for the pixels the procedure of 2.6.1 colours, in order. */
export function bresenhamFloat(x1: number, y1: number, x2: number, y2: number, plot: (x: number, y: number) => void): void {
  const x0 = x2 - x1,
    y0 = y2 - y1; // step 2
  if (x0 === 0) {
    plot(x1, y1);
    return;
  } // y0 / x0 would be ±∞ or NaN: the procedure has no answer
  const m = y0 / x0;
  let D = m - 0.5; // step 3
  let x = x1,
    y = y1; // step 4
  for (let i = 0; i <= x0; i++) {
    // step 5 (see above)
    plot(x, y); // step 6
    if (D > 0) {
      y = y + 1;
      D = D - 1;
    } // step 7
    x = x + 1;
    D = D + m; // step 8
  }
}

/** Why the float procedure is not right for this line, or null when it is within its range. */
export function floatProcedureLimit(x1: number, y1: number, x2: number, y2: number): string | null {
  const dx = x2 - x1,
    dy = y2 - y1;
  if (dx === 0 && dy === 0) return null;
  if (dx <= 0) return 'the line does not go right (x2 ≤ x1): the procedure only steps x up';
  if (dy < 0) return 'the line goes down (y2 < y1): the procedure only steps y up, so it comes out flat';
  if (dy > dx) return 'the line is steeper than 45°: one pixel per x step cannot reach y2';
  return null;
}
