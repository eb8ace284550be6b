// The double loop of the deep renderer (perturbation with rebasing, formula (1) of 8.3 on δ): one
// loop that steps iteration by iteration, one that also jumps ahead by bivariate linear
// approximation. Two loops rather than one with a switch: the jumping loop's extra tests cost the
// stepping loop nearly double when they sit in it (measured on the 1e-60 bench view), so a view
// without a BLA table runs the plain loop as it was.
import { ldexp } from './floatexp.ts';
import type { BlaTable } from './bla.ts';

/** The BLA table the double loop jumps with (null: step by step), and the iterations it jumped (bla.ts). */
export const bla: { table: BlaTable | null; skipped: number } = { table: null, skipped: 0 };

/** |z|² at the escape of the pixel a loop last returned for (smooth colouring; not set when k = m). */
export const escaped = { r2: 0 };

/** |z|² within this relative distance of eps² is decided from the reference's exact |Z_n|² − eps² and the delta. */
export const BAND = 2 ** -40;

/**
 * Whether |Z + δ| ≥ eps, δ = (dr, di)·2^S, from e = |Z|² − eps² (exact but for one rounding):
 * |Z + δ|² − eps² = e + 2 Re(conj(Z) δ) + |δ|², whose terms are all small where the doubles of
 * |Z + δ|² cannot tell (Z on the eps circle, δ tiny), so its sign is right where theirs is noise.
 */
export function escapesExactly(e: number, Zr: number, Zi: number, dr: number, di: number, S: number): boolean {
  return ldexp(e, -S) + 2 * (Zr * dr + Zi * di) + (dr * dr + di * di) * ldexp(1, S) >= 0;
}

/**
 * The double loop from state (n, k, δ); returns the procedure's k. orbit holds Z_0 … Z_last, diff
 * Z_n − Z_0 (the orbit itself when Z_0 = 0), excess |Z_n|² − eps²; (cr, ci) is δc (0 for Julia).
 */
export function iterateDouble(
  orbit: Float64Array,
  diff: Float64Array,
  excess: Float64Array,
  last: number,
  n: number,
  k: number,
  dr: number,
  di: number,
  cr: number,
  ci: number,
  T: number,
  m: number,
): number {
  return bla.table
    ? iterateBla(orbit, diff, excess, last, n, k, dr, di, cr, ci, T, m, bla.table.reach2)
    : iterateSteps(orbit, diff, excess, last, n, k, dr, di, cr, ci, T, m, -1);
}

/**
 * With a BLA table: the jumping loop while the delta is within the table's reach, then the step
 * loop until the end or a rebase back within reach. The jumping loop steps about half as fast as
 * the step loop (measured), and the last stretch of a pixel before its escape, beyond every
 * radius, is most of what is left to do.
 */
function iterateBla(
  orbit: Float64Array,
  diff: Float64Array,
  excess: Float64Array,
  last: number,
  n: number,
  k: number,
  dr: number,
  di: number,
  cr: number,
  ci: number,
  T: number,
  m: number,
  reach2: number,
): number {
  for (;;) {
    k = iterateJumping(orbit, diff, excess, last, n, k, dr, di, cr, ci, T, m);
    if (k >= 0) return k;
    k = iterateSteps(orbit, diff, excess, last, back.n, back.k, back.dr, back.di, cr, ci, T, m, reach2);
    if (k >= 0) return k;
    ({ n, k, dr, di } = back);
  }
}

/** Where a loop left a pixel that the other loop goes on with (its return value then is −1). */
const back = { n: 0, k: 0, dr: 0, di: 0 };

/**
 * The double loop step by step. A rebase to |δ|² < reach2 ends it with −1, the state in `back`
 * (n = 0): the jumping loop goes on from there (reach2 < 0, no BLA: never).
 */
function iterateSteps(
  orbit: Float64Array,
  diff: Float64Array,
  excess: Float64Array,
  last: number,
  n: number,
  k: number,
  dr: number,
  di: number,
  cr: number,
  ci: number,
  T: number,
  m: number,
  reach2: number,
): number {
  const lo = T * (1 - BAND),
    hi = T * (1 + BAND);
  for (;;) {
    const Zr = orbit[2 * n],
      Zi = orbit[2 * n + 1];
    const tr = 2 * Zr + dr,
      ti = 2 * Zi + di;
    const nr = tr * dr - ti * di + cr; // δ' = (2Z + δ)δ + δc
    di = tr * di + ti * dr + ci;
    dr = nr;
    n++;
    const Yr = orbit[2 * n],
      Yi = orbit[2 * n + 1];
    const zr = Yr + dr,
      zi = Yi + di; // z_{k+1}
    const r2 = zr * zr + zi * zi;
    // |z_{k+1}| ≥ eps: the procedure stops with this k (near eps², decided exactly)
    if (!(r2 < lo) && (!(r2 < hi) || escapesExactly(excess[n], Yr, Yi, dr, di, 0))) {
      escaped.r2 = r2;
      return k;
    }
    if (++k >= m) return m;
    const er = diff[2 * n] + dr,
      ei = diff[2 * n + 1] + di; // z − Z_0, from the exact Z_n − Z_0
    if (n >= last || er * er + ei * ei < dr * dr + di * di) {
      dr = er; // rebase: δ = z − Z_0, index 0
      di = ei;
      n = 0;
      if (er * er + ei * ei < reach2) {
        back.n = 0;
        back.k = k;
        back.dr = dr;
        back.di = di;
        return -1;
      }
    }
  }
}

/**
 * The double loop that jumps ahead by the BLA table where a step is valid (bla.ts); otherwise as iterateSteps.
 * orbit holds Z_0 … Z_last, diff Z_n − Z_0 (the orbit itself when Z_0 = 0), excess |Z_n|² − eps²;
 * dc is δc (0 for Julia).
 */
function iterateJumping(
  orbit: Float64Array,
  diff: Float64Array,
  excess: Float64Array,
  last: number,
  n: number,
  k: number,
  dr: number,
  di: number,
  cr: number,
  ci: number,
  T: number,
  m: number,
): number {
  const lo = T * (1 - BAND),
    hi = T * (1 + BAND);
  const L: Float64Array[] = bla.table?.levels ?? [],
    L0: Float64Array | undefined = L[0],
    reach2 = bla.table?.reach2 ?? 0;
  let d2 = dr * dr + di * di; // |δ|², kept from the rebase test
  for (;;) {
    if (!(d2 < reach2)) {
      // no step of the table takes this delta: the quick step loop goes on (iterateDouble)
      back.n = n;
      back.k = k;
      back.dr = dr;
      back.di = di;
      return -1;
    }
    let lev = 0;
    if (L0 !== undefined && n < last && d2 < L0[5 * n + 4]) {
      // the longest valid step from n (bla.ts): 2^lev iterations, n a multiple of 2^lev, within m
      for (let i = n; lev + 1 < L.length && (i & 1) === 0 && k + (2 << lev) <= m; lev++, i >>= 1) {
        const up = L[lev + 1],
          j = 5 * (i >> 1);
        if (!(j < up.length && d2 < up[j + 4])) break;
      }
    }
    if (lev > 0) {
      const t = L[lev],
        e = 5 * (n >> lev);
      const nr = t[e] * dr - t[e + 1] * di + t[e + 2] * cr - t[e + 3] * ci; // δ' = Aδ + Bδc
      di = t[e] * di + t[e + 1] * dr + t[e + 2] * ci + t[e + 3] * cr;
      dr = nr;
      n += 1 << lev;
      k += (1 << lev) - 1;
      bla.skipped += (1 << lev) - 1;
    } else {
      const Zr = orbit[2 * n],
        Zi = orbit[2 * n + 1];
      const tr = 2 * Zr + dr,
        ti = 2 * Zi + di;
      const nr = tr * dr - ti * di + cr; // δ' = (2Z + δ)δ + δc
      di = tr * di + ti * dr + ci;
      dr = nr;
      n++;
    }
    const Yr = orbit[2 * n],
      Yi = orbit[2 * n + 1];
    const zr = Yr + dr,
      zi = Yi + di; // z_{k+1}
    const r2 = zr * zr + zi * zi;
    // |z_{k+1}| ≥ eps: the procedure stops with this k (near eps², decided exactly)
    if (!(r2 < lo) && (!(r2 < hi) || escapesExactly(excess[n], Yr, Yi, dr, di, 0))) {
      escaped.r2 = r2;
      return k;
    }
    if (++k >= m) return m;
    const er = diff[2 * n] + dr,
      ei = diff[2 * n + 1] + di; // z − Z_0, from the exact Z_n − Z_0
    const e2 = er * er + ei * ei;
    d2 = dr * dr + di * di;
    if (n >= last || e2 < d2) {
      dr = er; // rebase: δ = z − Z_0, index 0
      di = ei;
      d2 = e2;
      n = 0;
    }
  }
}
