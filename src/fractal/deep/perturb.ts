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
import { smoothValue, type Tile } from '../escape.ts';
import { rowStartOf } from '../../raster/framebuffer.ts';
import { ldexp, exponentOf } from './floatexp.ts';
import type { DeepReference } from './reference.ts';
import { blaFor, type BlaTable } from './bla.ts';
import { bla, escaped, BAND, escapesExactly, iterateDouble } from './double-loop.ts';

export { bla };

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
  /** Jump ahead by bivariate linear approximation (bla.ts) where it is valid. */
  bla: boolean;
  /** The largest |δc| of the view (half its diagonal; 0 for Julia), for the BLA radii. */
  dcMax: number;
  /** The escape radius (smooth colouring). */
  eps: number;
}

/** Below this exponent of the deltas the extended-exponent path is used (2^-960 ≈ 1e-289). */
export const EXTENDED_BELOW_EXP = -960;
const RESCALE = 2 ** 100;
const TO_DOUBLE_EXP = -800; // δ·2^S with S + 100 above this: plain doubles from there on
/** A step whose result is this small in units of 2^S lost its terms (they cancelled, or δ² did not fit 2^S): it is redone with exponents. */
const SHRUNK = 2 ** -60;
/** The result of stepExact: δ' = (r, i)·2^S. */
const X = { r: 0, i: 0, S: 0 };

/**
 * δ' = 2Zδ + δ² + δc with each term at its own exponent (Z = z·2^SZ, δ = d·2^S, δc = c·2^Sc), the
 * result normalised into X: for a step whose terms cancelled, or Z ≈ 0 where δ² alone is left and
 * d²·2^S underflows (Julia around z0 = 0), or a start Z_0 below the doubles (SZ ≪ 0).
 */
function stepExact(Zr: number, Zi: number, SZ: number, dr: number, di: number, S: number, cr: number, ci: number, Sc: number): void {
  const lr = 2 * (Zr * dr - Zi * di),
    li = 2 * (Zr * di + Zi * dr); // units 2^(SZ + S)
  const sr = dr * dr - di * di,
    si = 2 * dr * di; // units 2^(2S)
  const SL = SZ + S;
  let E = -Infinity;
  if (lr !== 0 || li !== 0) E = Math.max(E, SL + exponentOf(Math.max(Math.abs(lr), Math.abs(li))));
  if (sr !== 0 || si !== 0) E = Math.max(E, 2 * S + exponentOf(Math.max(Math.abs(sr), Math.abs(si))));
  if (cr !== 0 || ci !== 0) E = Math.max(E, Sc + exponentOf(Math.max(Math.abs(cr), Math.abs(ci))));
  if (E === -Infinity) {
    X.r = X.i = 0;
    X.S = S;
    return;
  }
  X.r = ldexp(lr, SL - E) + ldexp(sr, 2 * S - E) + ldexp(cr, Sc - E);
  X.i = ldexp(li, SL - E) + ldexp(si, 2 * S - E) + ldexp(ci, Sc - E);
  X.S = E;
}

/** Below this exponent a start Z_0 is taken from the reference's `start` (its double would be subnormal or 0). */
const TINY_START_EXP = -900;

/**
 * The extended-exponent loop: δ = (dr, di) · 2^S, δc = (cr, ci) · 2^Sc. Runs while the delta is
 * below the double range, then hands over to iterateDouble. Returns the procedure's k. `start` is
 * Z_0 as mantissas and an exponent (the reference's), for a Z_0 too small for a double.
 */
function iterateExtended(
  orbit: Float64Array,
  diff: Float64Array,
  excess: Float64Array,
  start: { re: number; im: number; exp: number },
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
  const lo = T * (1 - BAND),
    hi = T * (1 + BAND);
  const noC = cr === 0 && ci === 0;
  const tinyStart = start.exp < TINY_START_EXP && (start.re !== 0 || start.im !== 0);
  let n = 0,
    k = 0;
  let s = ldexp(1, S), // 2^S (0 when below the doubles: δ² is then negligible beside 2Zδ and δc, else stepExact)
    q = noC ? 0 : ldexp(1, Sc - S); // 2^(Sc − S)
  for (;;) {
    const Zr = orbit[2 * n],
      Zi = orbit[2 * n + 1];
    const tr = 2 * Zr + dr * s,
      ti = 2 * Zi + di * s;
    const nr = tr * dr - ti * di + cr * q,
      ni = tr * di + ti * dr + ci * q;
    if (Math.abs(nr) + Math.abs(ni) < SHRUNK || (n === 0 && tinyStart)) {
      if (n === 0 && tinyStart) stepExact(start.re, start.im, start.exp, dr, di, S, cr, ci, Sc);
      else stepExact(Zr, Zi, 0, dr, di, S, cr, ci, Sc);
      dr = X.r;
      di = X.i;
      S = X.S;
      s = ldexp(1, S);
      q = noC ? 0 : ldexp(1, Sc - S);
    } else {
      dr = nr;
      di = ni;
    }
    n++;
    const Yr = orbit[2 * n],
      Yi = orbit[2 * n + 1];
    const zr = Yr + dr * s,
      zi = Yi + di * s;
    const r2 = zr * zr + zi * zi;
    if (!(r2 < lo) && (!(r2 < hi) || escapesExactly(excess[n], Yr, Yi, dr, di, S))) {
      escaped.r2 = r2;
      return k;
    }
    if (++k >= m) return m;
    // rebasing: |z − Z_0| < |δ| can hold only when Z_n − Z_0 is itself tiny; compare in units of 2^S
    const er = diff[2 * n],
      ei = diff[2 * n + 1];
    if (n >= last) {
      if (Math.abs(er) > 2 ** -500 || Math.abs(ei) > 2 ** -500)
        return iterateDouble(orbit, diff, excess, last, 0, k, er + dr * s, ei + di * s, ldexp(cr, Sc), ldexp(ci, Sc), T, m);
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
      if (S > TO_DOUBLE_EXP)
        return iterateDouble(orbit, diff, excess, last, n, k, ldexp(dr, S), ldexp(di, S), ldexp(cr, Sc), ldexp(ci, Sc), T, m);
      s = ldexp(1, S);
      q = noC ? 0 : ldexp(1, Sc - S);
    }
  }
}

/** The view's BLA table, or null: BLA off, or no step of the table valid anywhere (it would not pay). */
export function tableFor(p: PreparedDeep, ref: DeepReference): BlaTable | null {
  const last = ref.length - 1;
  if (!p.bla || last <= 1) return null;
  const t = blaFor(ref.orbit, ref.diff ?? ref.orbit, last, p.T, p.mandel, p.dcMax);
  return t.reach2 > 0 ? t : null;
}

/**
 * Counts of one tile of pixels, x0 ∈ [x, x + w), y0 ∈ [y, y + h) (y0 from the bottom row), into
 * `out` row-major with the tile's top row first, as renderTile lays them out.
 * Pixel (x0, y0) is u = RE − W/2 + x0·W/x_max, v = IM − H/2 + y0·H/y_max with H = W·y_max/x_max,
 * so its offset from the centre is W·(2x0 − x_max)/(2x_max), W·(2y0 − y_max)/(2x_max).
 * `step` > 1 is the coarse preview: one pixel per step × step block, copied over the block (as
 * renderTile does). `smooth`: the continuous escape value of each pixel (from |z| at its escape).
 */
export function perturbTile(
  p: PreparedDeep,
  ref: DeepReference,
  tile: Tile,
  out: Uint32Array,
  step = 1,
  smooth: Float32Array | null = null,
): Uint32Array {
  const { orbit, excess, start } = ref;
  const diff = ref.diff ?? orbit;
  const last = ref.length - 1;
  const { T, m, xMax, yMax, wM, wE, mandel } = p;
  const { x: tx, y: ty, w, h } = tile;
  const inv = 1 / (2 * xMax);
  const logEps = Math.log(p.eps);
  bla.table = tableFor(p, ref);
  bla.skipped = 0;
  for (let j = 0; j < h; j += step) {
    const y0 = ty + j;
    const fv = wM * ((2 * y0 - yMax) * inv); // offset in units of 2^wE
    for (let i = 0; i < w; i += step) {
      const fu = wM * ((2 * (tx + i) - xMax) * inv);
      let k: number;
      if (p.extended) {
        k = mandel
          ? iterateExtended(orbit, diff, excess, start, last, 0, 0, wE, fu, fv, wE, T, m)
          : iterateExtended(orbit, diff, excess, start, last, fu, fv, wE, 0, 0, wE, T, m);
      } else {
        const du = ldexp(fu, wE),
          dv = ldexp(fv, wE);
        k = mandel
          ? iterateDouble(orbit, diff, excess, last, 0, 0, 0, 0, du, dv, T, m)
          : iterateDouble(orbit, diff, excess, last, 0, 0, du, dv, 0, 0, T, m);
      }
      const nu = smooth ? smoothValue(k, m, escaped.r2, logEps, false) : 0;
      for (let jj = j; jj < Math.min(h, j + step); jj++) {
        const row = rowStartOf(w, h, jj);
        for (let ii = i; ii < Math.min(w, i + step); ii++) {
          out[row + ii] = k;
          if (smooth) smooth[row + ii] = nu;
        }
      }
    }
  }
  bla.table = null;
  return out;
}
