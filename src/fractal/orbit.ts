// The orbit behind one k of the procedure of 8.3 (issue 15, lab 8's step-through and
// `icg fractal orbit`): z_0 and every z the procedure computes, with the same arithmetic as
// escapeCount (escape.ts), so k is the same.
//
// How many: the loop `k = −1; do { k = k + 1; z = z² + c; r = |z| } while (r < eps and k < m)`
// runs once for each k = 0 … k_end, computing z_1 … z_{k_end + 1}; with z_0 that is k + 2 points.
// When k < m the loop stopped because |z_{k+1}| ≥ eps, so the last point is the first outside the
// eps circle. When k = m it stopped because k reached m: z_{m+1} was still computed (the test of
// k < m comes after it), and it may lie inside or outside the circle.

export interface EscapeOrbit {
  /** The procedure's k (escapeCount's). */
  k: number;
  /** z_0, z_1, …, z_{k+1} as [re, im]: k + 2 points. */
  orbit: [number, number][];
}

/** The procedure of 8.3 for one point (c and z_0 as the set prescribes), every z kept. */
export function escapeOrbit(cRe: number, cIm: number, z0Re: number, z0Im: number, eps: number, m: number): EscapeOrbit {
  const orbit: [number, number][] = [[z0Re, z0Im]];
  let k = -1;
  let zr = z0Re,
    zi = z0Im,
    r: number;
  do {
    k = k + 1;
    const t = zr * zr - zi * zi + cRe; // z_{n+1} = z_n² + c, formula (2); as in escapeCount
    zi = 2 * zr * zi + cIm;
    zr = t;
    orbit.push([zr, zi]);
    r = Math.sqrt(zr * zr + zi * zi);
  } while (r < eps && k < m);
  return { k, orbit };
}
