// The reference orbit of a deep view: z_{n+1} = z_n² + c (formula (2) of 8) in BigInt fixed point
// (value · 2^bits) from the view's centre, then stored as doubles for the per-pixel deltas.
//
// Why BigInt of our own rather than an arbitrary-precision library: no dependency to ship in the
// page and the CLI, exact integer arithmetic whose only rounding is the one shift per product
// (floor, below 2^-bits), and fast enough for what it does here: one orbit per view, up to m steps
// (2000 steps at 300 bits take a few milliseconds), while every pixel runs in doubles.
//
// The orbit values are O(1) (they stop at the first escape), so a Float64Array holds them to
// double precision: perturbation only ever multiplies them by the small deltas, so their rounding
// is relative to the delta terms, never an absolute error at the scale of a pixel.
import { ldexp } from './floatexp.ts';

/** A view's reference orbit, ready to transfer to a worker (structured clone or transfer the buffer). */
export interface DeepReference {
  /** re, im of Z_0, Z_1, …, Z_(length−1), interleaved. */
  orbit: Float64Array;
  /** Number of orbit points (Z_0 included). */
  length: number;
  /** Fractional bits of the fixed point the orbit was computed in. */
  bits: number;
  /**
   * Index of the first Z_n with |Z_n| ≥ the stop radius (max(eps, 2)), or −1 when the orbit
   * stayed for all m steps (then length = m + 1).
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

/**
 * Z_0 = (z0Re, z0Im), Z_{n+1} = Z_n² + (cRe, cIm), all fixed point with `bits` fractional bits,
 * until m steps are done or |Z_n| ≥ stopRadius (that Z_n is kept: pixels near it may not have escaped);
 * always at least Z_0 and Z_1.
 */
export function referenceOrbit(
  z0Re: bigint,
  z0Im: bigint,
  cRe: bigint,
  cIm: bigint,
  bits: number,
  m: number,
  stopRadius: number,
): DeepReference {
  const B = BigInt(bits);
  // |Z|² ≥ R² in fixed point: zr² + zi² (2·bits fractional bits) against R² · 2^(2·bits); R is a
  // double, so R² is taken exactly as a rational through its binary expansion.
  const R = Math.min(Math.max(stopRadius, 2), 2 ** 500);
  const r2 = radiusSquaredFixed(R, 2 * bits);
  const orbit = new Float64Array(2 * (m + 1));
  let zr = z0Re,
    zi = z0Im;
  orbit[0] = fixedToNumber(zr, bits);
  orbit[1] = fixedToNumber(zi, bits);
  let n = 0,
    escapedAt = -1;
  if (zr * zr + zi * zi >= r2) escapedAt = 0;
  // at least one step, so that a rebased pixel always has Z_0 and Z_1
  while ((escapedAt < 0 || n === 0) && n < m) {
    const zr2 = zr * zr,
      zi2 = zi * zi;
    const t = ((zr2 - zi2) >> B) + cRe; // z_{n+1} = z_n² + c, formula (2)
    zi = ((zr * zi) >> (B - 1n)) + cIm;
    zr = t;
    n++;
    orbit[2 * n] = fixedToNumber(zr, bits);
    orbit[2 * n + 1] = fixedToNumber(zi, bits);
    if (escapedAt < 0 && zr * zr + zi * zi >= r2) escapedAt = n;
  }
  const length = n + 1;
  return { orbit: length * 2 === orbit.length ? orbit : orbit.slice(0, 2 * length), length, bits, escapedAt };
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
