// Perturbation: every pixel of a deep view iterated in doubles as a delta from the reference orbit.
//
// With z_n = Z_n + δ_n and c = C + δc (Mandelbrot; Julia: δc = 0 and δ_0 = z0 − Z_0), formula (2)
// z_{n+1} = z_n² + c gives δ_{n+1} = 2 Z_n δ_n + δ_n² + δc = (2 Z_n + δ_n) δ_n + δc, which is small
// where Z_n is exact, so doubles suffice although z_n itself would need hundreds of bits.
//
// Rebasing (Zhuoran): when |z_n − Z_0| < |δ_n| (for Mandelbrot Z_0 = 0: |Z_n + δ_n| < |δ_n|), or the
// reference has ended, the pixel's orbit is closer to the reference's start than to Z_n: the delta
// becomes δ ← z_n − Z_0 and the reference index restarts at 0. Deltas then never grow past the
// reference, so no glitch detection and no second reference are needed.
//
// The count is the procedure's (8.3): k = −1; do { k++; z = z² + c; r = |z| } while (r < eps && k < m),
// with the squared test |z|² < escapeThreshold(eps) of the fast kernel (the same k as sqrt < eps).
//
// Below a width of about 1e-290 the deltas would underflow doubles; they are then kept as a double
// mantissa times 2^S (floatexp.ts), S shared by re and im and raised as the delta grows, until the
// delta is back in the double range (about 2^-800), where the plain double loop takes over.
import type { Tile } from '../escape.ts';
import { rowStartOf } from '../../raster/framebuffer.ts';
import { ldexp } from './floatexp.ts';
import type { DeepReference } from './reference.ts';

/** A deep view reduced to what the per-pixel loop needs (view.ts builds it). */
export interface PreparedDeep {
  mandel: boolean;
  /** Squared escape threshold: |z|² < T ⇔ |z| < eps. */
  T: number;
  m: number;
  xMax: number;
  yMax: number;
  /** The view's width W = wM · 2^wE (|wM| in [1, 2)). */
  wM: number;
  wE: number;
  /** Keep deltas as mantissa · 2^S (the pixel step is below the double range). */
  extended: boolean;
}

/** Below this exponent of the width the extended-exponent path is used (2^-960 ≈ 1e-289). */
export const EXTENDED_BELOW_EXP = -960;
const RESCALE = 2 ** 100;
const TO_DOUBLE_EXP = -800; // δ·2^S with S + 100 above this: plain doubles from there on

/**
 * The plain double loop from state (n, k, δ); returns the procedure's k. Exported for tests.
 * orbit holds Z_0 … Z_last; dc is δc (0 for Julia).
 */
export function iterateDouble(
  orbit: Float64Array,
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
  const z0r = orbit[0],
    z0i = orbit[1];
  for (;;) {
    const Zr = orbit[2 * n],
      Zi = orbit[2 * n + 1];
    const tr = 2 * Zr + dr,
      ti = 2 * Zi + di;
    const nr = tr * dr - ti * di + cr; // δ' = (2Z + δ)δ + δc
    di = tr * di + ti * dr + ci;
    dr = nr;
    n++;
    const zr = orbit[2 * n] + dr,
      zi = orbit[2 * n + 1] + di; // z_{k+1}
    const r2 = zr * zr + zi * zi;
    if (!(r2 < T)) return k; // |z_{k+1}| ≥ eps: the procedure stops with this k
    if (++k >= m) return m;
    const er = zr - z0r,
      ei = zi - z0i;
    if (n >= last || er * er + ei * ei < dr * dr + di * di) {
      dr = er; // rebase: δ = z − Z_0, index 0
      di = ei;
      n = 0;
    }
  }
}

/**
 * The extended-exponent loop: δ = (dr, di) · 2^S, δc = (cr, ci) · 2^Sc. Runs while the delta is
 * below the double range, then hands over to iterateDouble. Returns the procedure's k.
 */
export function iterateExtended(
  orbit: Float64Array,
  last: number,
  dr: number,
  di: number,
  S: number,
  cr: number,
  ci: number,
  Sc: number,
  T: number,
  m: number,
): number {
  const z0r = orbit[0],
    z0i = orbit[1];
  let n = 0,
    k = 0;
  let s = ldexp(1, S), // 2^S (0 when below the doubles: δ² is then negligible beside 2Zδ and δc)
    q = ldexp(1, Sc - S); // 2^(Sc − S) ≤ 1
  for (;;) {
    const Zr = orbit[2 * n],
      Zi = orbit[2 * n + 1];
    const tr = 2 * Zr + dr * s,
      ti = 2 * Zi + di * s;
    const nr = tr * dr - ti * di + cr * q;
    di = tr * di + ti * dr + ci * q;
    dr = nr;
    n++;
    const Zr1 = orbit[2 * n],
      Zi1 = orbit[2 * n + 1];
    const zr = Zr1 + dr * s,
      zi = Zi1 + di * s;
    const r2 = zr * zr + zi * zi;
    if (!(r2 < T)) return k;
    if (++k >= m) return m;
    // rebasing: |z − Z_0| < |δ| can hold only when z − Z_0 is itself tiny; compare in units of 2^S
    const er = Zr1 - z0r,
      ei = Zi1 - z0i;
    if (n >= last) {
      if (Math.abs(er) > 2 ** -500 || Math.abs(ei) > 2 ** -500)
        return iterateDouble(orbit, last, 0, k, er + dr * s, ei + di * s, ldexp(cr, Sc), ldexp(ci, Sc), T, m);
      dr += ldexp(er, -S);
      di += ldexp(ei, -S);
      n = 0;
    } else if (Math.abs(er) < 2 ** -500 && Math.abs(ei) < 2 ** -500) {
      const xr = ldexp(er, -S) + dr,
        xi = ldexp(ei, -S) + di;
      if (xr * xr + xi * xi < dr * dr + di * di) {
        dr = xr;
        di = xi;
        n = 0;
      }
    }
    if (Math.abs(dr) > RESCALE || Math.abs(di) > RESCALE) {
      dr /= RESCALE;
      di /= RESCALE;
      S += 100;
      if (S > TO_DOUBLE_EXP) return iterateDouble(orbit, last, n, k, ldexp(dr, S), ldexp(di, S), ldexp(cr, Sc), ldexp(ci, Sc), T, m);
      s = ldexp(1, S);
      q = ldexp(1, Sc - S);
    }
  }
}

/**
 * Counts of one tile of pixels, x0 ∈ [x, x + w), y0 ∈ [y, y + h) (y0 from the bottom row), into
 * `out` row-major with the tile's top row first, as renderTile lays them out.
 * Pixel (x0, y0) is u = RE − W/2 + x0·W/x_max, v = IM − H/2 + y0·H/y_max with H = W·y_max/x_max,
 * so its offset from the centre is W·(2x0 − x_max)/(2x_max), W·(2y0 − y_max)/(2x_max).
 */
export function perturbTile(p: PreparedDeep, ref: DeepReference, tile: Tile, out: Uint32Array): Uint32Array {
  const { orbit } = ref;
  const last = ref.length - 1;
  const { T, m, xMax, yMax, wM, wE, mandel } = p;
  const { x: tx, y: ty, w, h } = tile;
  const inv = 1 / (2 * xMax);
  for (let j = 0; j < h; j++) {
    const y0 = ty + j;
    const fv = wM * ((2 * y0 - yMax) * inv); // offset in units of 2^wE
    const row = rowStartOf(w, h, j);
    for (let i = 0; i < w; i++) {
      const fu = wM * ((2 * (tx + i) - xMax) * inv);
      let k: number;
      if (p.extended) {
        k = mandel ? iterateExtended(orbit, last, 0, 0, wE, fu, fv, wE, T, m) : iterateExtended(orbit, last, fu, fv, wE, 0, 0, wE, T, m);
      } else {
        const du = ldexp(fu, wE),
          dv = ldexp(fv, wE);
        k = mandel ? iterateDouble(orbit, last, 0, 0, 0, 0, du, dv, T, m) : iterateDouble(orbit, last, 0, 0, du, dv, 0, 0, T, m);
      }
      out[row + i] = k;
    }
  }
  return out;
}
