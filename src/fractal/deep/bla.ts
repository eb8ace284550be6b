// Bivariate linear approximation (BLA, Zhuoran 2021; mathr, "Deep zoom theory and practice
// (again)"): while the delta is small enough, l steps of perturbation are one linear map
//   δ_{n+l} ≈ A δ_n + B δc,
// one step being A = 2 Z_n, B = 1 (Mandelbrot) or 0 (Julia): δ_{n+1} = 2 Z_n δ_n + δ_n² + δc with
// the δ_n² dropped. Steps x (first) then y merge into A = A_y A_x, B = A_y B_x + B_y, valid while
// δ is valid for x and the delta after x, at most |A_x||δ| + |B_x||δc|, is valid for y:
//   r = min(r_x, max(0, (r_y − |B_x| |δc|_max) / |A_x|)),
// with |δc|_max the half diagonal of the view (every pixel's |δc| is below it). Steps of 1, 2, 4, …
// iterations starting at multiples of their length form a binary tree over the orbit.
//
// The radius of one step at n is what keeps the counts the procedure's:
// - |δ_n| ≤ ε |2 Z_n| with ε = 2^-54: the dropped δ_n² is then at most ε |2 Z_n δ_n|, below the
//   rounding the plain loop makes in that very term, so a jump errs no more than the steps it skips;
// - |δ_n| ≤ |Z_n − Z_0| / 4: then |z_n − Z_0| ≥ 3|δ_n|, so no rebase can be due inside a jump
//   (for Mandelbrot Z_0 = 0 and this follows from the first);
// - r = 0 where |Z_n|² ≥ eps²(1 − 2^-20) (or is not finite): |z_n| = |Z_n|(1 ± 2ε) could reach eps,
//   so no jump passes over an iteration where the escape test could fire; the reference's own
//   escape and what follows it are left to the plain loop.
// The end of a jump is tested as after any step (escape, rebase, m), and a jump never goes past
// the reference's last point or past m.

/** The ε of the radii: the dropped δ² relative to the linear term 2Zδ. */
const BLA_EPSILON = 2 ** -54;

/** The table: level L holds steps of 2^L iterations from n = i·2^L, five doubles each: Ar, Ai, Br, Bi, r². */
export interface BlaTable {
  levels: Float64Array[];
  /** Number of level-0 steps (the reference's last index: steps n → n + 1 for n < last). */
  count: number;
  /** The largest r² of level 0: a delta at least this large jumps nowhere (the loop then steps until a rebase). */
  reach2: number;
}

/**
 * The table for an orbit: `orbit` Z_0 … Z_last (re, im interleaved), `diff` Z_n − Z_0 (the orbit for
 * Mandelbrot), T the squared escape threshold, `dcMax` the largest |δc| of the view (0 for Julia).
 */
export function buildBla(orbit: Float64Array, diff: Float64Array, last: number, T: number, mandel: boolean, dcMax: number): BlaTable {
  const b = mandel ? 1 : 0;
  const l0 = new Float64Array(5 * last);
  const near = T * (1 - 2 ** -20); // below it |z_n| ≤ |Z_n|(1 + 2ε) < eps
  let reach2 = 0;
  for (let n = 0; n < last; n++) {
    const zr = orbit[2 * n],
      zi = orbit[2 * n + 1];
    const z2 = zr * zr + zi * zi;
    const dr = diff[2 * n],
      di = diff[2 * n + 1];
    let r = Math.min(2 * BLA_EPSILON * Math.sqrt(z2), Math.sqrt(dr * dr + di * di) / 4);
    if (!(z2 < near) || !(r > 0)) r = 0;
    const e = 5 * n;
    l0[e] = 2 * zr;
    l0[e + 1] = 2 * zi;
    l0[e + 2] = b;
    l0[e + 3] = 0;
    l0[e + 4] = r * r;
    reach2 = Math.max(reach2, r * r);
  }
  const levels = [l0];
  for (let prev = l0, len = last >> 1; len >= 1; len >>= 1) {
    const cur = new Float64Array(5 * len);
    for (let i = 0; i < len; i++) {
      const x = 10 * i,
        y = x + 5,
        e = 5 * i;
      const axr = prev[x],
        axi = prev[x + 1],
        bxr = prev[x + 2],
        bxi = prev[x + 3];
      const ayr = prev[y],
        ayi = prev[y + 1];
      cur[e] = ayr * axr - ayi * axi; // A_y A_x
      cur[e + 1] = ayr * axi + ayi * axr;
      cur[e + 2] = ayr * bxr - ayi * bxi + prev[y + 2]; // A_y B_x + B_y
      cur[e + 3] = ayr * bxi + ayi * bxr + prev[y + 3];
      const rx = Math.sqrt(prev[x + 4]),
        ry = Math.sqrt(prev[y + 4]);
      const ax = Math.hypot(axr, axi),
        bx = Math.hypot(bxr, bxi);
      let r = Math.min(rx, (ry - bx * dcMax) / ax);
      if (!(r > 0) || !Number.isFinite(r)) r = 0;
      cur[e + 4] = r * r;
    }
    levels.push(cur);
    prev = cur;
  }
  return { levels, count: last, reach2 };
}

const cache = new WeakMap<Float64Array, { key: string; table: BlaTable }>();

/** buildBla, kept per orbit (a worker renders many tiles of one view from the same reference). */
export function blaFor(orbit: Float64Array, diff: Float64Array, last: number, T: number, mandel: boolean, dcMax: number): BlaTable {
  const key = `${last} ${T} ${mandel} ${dcMax}`;
  const hit = cache.get(orbit);
  if (hit && hit.key === key) return hit.table;
  const table = buildBla(orbit, diff, last, T, mandel, dcMax);
  cache.set(orbit, { key, table });
  return table;
}
