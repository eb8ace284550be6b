// The reference orbit of a deep view: z_{n+1} = z_n² + c (formula (2) of 8) in BigInt fixed point
// (value · 2^bits) from the view's centre, then stored as doubles for the per-pixel deltas.
//
// Why BigInt of our own rather than an arbitrary-precision library: no dependency to ship in the
// page and the CLI, exact integer arithmetic whose only rounding is the one shift per product
// (floor, below 2^-bits), and fast enough for what it does here: one orbit per view, up to m steps
// (2000 steps at 300 bits take a few milliseconds), while every pixel runs in doubles.
//
// The orbit values are O(1) (they stop soon after the escape radius), so a Float64Array holds them
// to double precision: perturbation only ever multiplies them by the small deltas, so their
// rounding is relative to the delta terms, never an absolute error at the scale of a pixel. Two
// things a pixel needs are lost in that rounding, so they are kept beside it, each computed exactly
// and rounded once: |Z_n|² − eps² (a pixel next to a reference on the eps circle is decided by its
// delta, not by the rounded |Z_n + δ_n|²), and for Julia Z_n − Z_0 (a rebased delta z_n − Z_0 of a
// pixel that comes back near its start is small; Z_n and Z_0 in doubles would cancel to noise).
import { ldexp } from './floatexp.ts';

/** A view's reference orbit, ready to transfer to a worker (structured clone or transfer the buffers). */
export interface DeepReference {
  /** re, im of Z_0, Z_1, …, Z_(length−1), interleaved. */
  orbit: Float64Array;
  /** |Z_n|² − eps² for each n, exact before its one rounding (the escape test where |Z_n + δ_n|² is within rounding of eps²). */
  excess: Float64Array;
  /** re, im of Z_n − Z_0, exact before the rounding; null when Z_0 = 0 (Mandelbrot), where it is the orbit. */
  diff: Float64Array | null;
  /** Z_0 = (re, im)·2^exp with |re|, |im| < 2: a start too small for a double (Julia around 0) keeps its digits. */
  start: { re: number; im: number; exp: number };
  /** Number of orbit points (Z_0 included). */
  length: number;
  /** Fractional bits of the fixed point the orbit was computed in. */
  bits: number;
  /**
   * Index of the first Z_n with |Z_n| ≥ max(eps, 2), or −1 when there is none. The orbit goes on past
   * it (pixels beside it may stay inside) until |Z_n| ≥ 2·max(eps, 2) or m steps are done.
   */
  escapedAt: number;
}

/** A BigInt fixed-point value (value / 2^bits) as the nearest double. */
export function fixedToNumber(x: bigint, bits: number): number {
  // keep at most ~1000 fractional bits before the conversion, so Number() cannot overflow
  const cut = bits > 1000 ? bits - 1000 : 0;
  const y = cut > 0 ? x >> BigInt(cut) : x;
  return ldexp(Number(y), -(bits - cut));
}

/** Reports progress every this many steps (a step at 33 000 bits takes milliseconds). */
const PROGRESS_EVERY = 256;

/**
 * Z_0 = (z0Re, z0Im), Z_{n+1} = Z_n² + (cRe, cIm), all fixed point with `bits` fractional bits,
 * until m steps are done or |Z_n| ≥ 2·max(eps, 2) (that Z_n is kept); always at least Z_0 and Z_1.
 * `progress(n, m)` is called every PROGRESS_EVERY steps.
 */
export function referenceOrbit(
  z0Re: bigint,
  z0Im: bigint,
  cRe: bigint,
  cIm: bigint,
  bits: number,
  m: number,
  eps: number,
  progress?: (n: number, m: number) => void,
): DeepReference {
  const B = BigInt(bits);
  // |Z|² against R² · 2^(2·bits); R is a double, so R² is exact through its binary expansion
  const R = Math.min(Math.max(eps, 2), 2 ** 500);
  const r2 = radiusSquaredFixed(R, 2 * bits);
  const stop2 = 4n * r2; // |Z| ≥ 2R: every pixel near it has escaped or moved off (rebased)
  const eps2 = radiusSquaredFixed(Math.min(eps, 2 ** 500), 2 * bits);
  const orbit = new Float64Array(2 * (m + 1));
  const excess = new Float64Array(m + 1);
  const diff = z0Re !== 0n || z0Im !== 0n ? new Float64Array(2 * (m + 1)) : null;
  let zr = z0Re,
    zi = z0Im;
  const put = (n: number, a2: bigint) => {
    orbit[2 * n] = fixedToNumber(zr, bits);
    orbit[2 * n + 1] = fixedToNumber(zi, bits);
    excess[n] = fixedToNumber(a2 - eps2, 2 * bits);
    if (diff) {
      diff[2 * n] = fixedToNumber(zr - z0Re, bits);
      diff[2 * n + 1] = fixedToNumber(zi - z0Im, bits);
    }
  };
  let a2 = zr * zr + zi * zi;
  put(0, a2);
  let n = 0,
    escapedAt = a2 >= r2 ? 0 : -1;
  // at least one step, so that a rebased pixel always has Z_0 and Z_1
  while ((a2 < stop2 || n === 0) && n < m) {
    const t = ((zr * zr - zi * zi) >> B) + cRe; // z_{n+1} = z_n² + c, formula (2)
    zi = ((zr * zi) >> (B - 1n)) + cIm;
    zr = t;
    n++;
    a2 = zr * zr + zi * zi;
    put(n, a2);
    if (escapedAt < 0 && a2 >= r2) escapedAt = n;
    if (progress && n % PROGRESS_EVERY === 0) progress(n, m);
  }
  const length = n + 1;
  const cut = <T extends Float64Array | null>(a: T, per: number): T => (a && a.length > per * length ? (a.slice(0, per * length) as T) : a);
  return { orbit: cut(orbit, 2), excess: cut(excess, 1), diff: cut(diff, 2), start: scaled(z0Re, z0Im, bits), length, bits, escapedAt };
}

/** (x, y) / 2^bits as (re, im)·2^exp, |re|, |im| < 2, without underflow however small. */
function scaled(x: bigint, y: bigint, bits: number): { re: number; im: number; exp: number } {
  const ax = x < 0n ? -x : x,
    ay = y < 0n ? -y : y;
  const big = ax > ay ? ax : ay;
  if (big === 0n) return { re: 0, im: 0, exp: 0 };
  const exp = big.toString(2).length - 1 - bits; // |Z_0| ≥ 2^exp
  return { re: fixedToNumber(x, bits + exp), im: fixedToNumber(y, bits + exp), exp };
}

/** R² · 2^shift as a BigInt (R a positive double; exact: a double is a dyadic rational). */
function radiusSquaredFixed(R: number, shift: number): bigint {
  // R = mant · 2^(e − 52) with mant a 53-bit integer
  let e = Math.floor(Math.log2(R));
  if (2 ** e > R) e--;
  const mant = BigInt(Math.round(ldexp(R, 52 - e)));
  const s = 2 * (e - 52) + shift;
  const sq = mant * mant;
  return s >= 0 ? sq << BigInt(s) : sq >> BigInt(-s);
}
