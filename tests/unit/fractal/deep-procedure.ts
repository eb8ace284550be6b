// Test helpers for the deep-zoom tests: the assignment's procedure (8.3) in BigInt fixed point,
// pixel by pixel with the full orbit at `bits` fractional bits, written independently of
// src/fractal/deep (only the decimal parser is shared, and it has tests of its own).
import { parseDecimal, toFixed } from '../../../src/fractal/deep/decimal.ts';

export interface ExactView {
  kind: 'mandelbrot' | 'julia';
  centerRe: string;
  centerIm: string;
  width: string;
  pixelsX: number;
  pixelsY: number;
  eps: number;
  m: number;
  cRe?: string;
  cIm?: string;
}

/** k = −1; do { k++; z = z² + c; r = |z| } while (r < eps && k < m), everything in fixed point. */
export function exactCount(zr: bigint, zi: bigint, cr: bigint, ci: bigint, eps2: bigint, bits: number, m: number): number {
  const B = BigInt(bits);
  let k = -1;
  let r2: bigint;
  do {
    k = k + 1;
    const t = ((zr * zr - zi * zi) >> B) + cr;
    zi = ((2n * zr * zi) >> B) + ci;
    zr = t;
    r2 = zr * zr + zi * zi; // |z|² · 2^(2 bits)
  } while (r2 < eps2 && k < m);
  return k;
}

/** Counts of the whole view, row-major, top row first, by exactCount at `bits` bits. */
export function exactRender(v: ExactView, bits: number): Uint32Array {
  const out = new Uint32Array(v.pixelsX * v.pixelsY);
  for (let y0 = 0; y0 < v.pixelsY; y0++)
    for (let x0 = 0; x0 < v.pixelsX; x0++) out[(v.pixelsY - 1 - y0) * v.pixelsX + x0] = exactPixel(v, x0, y0, bits);
  return out;
}

/** k of pixel (x0, y0) (y0 from the bottom row) by exactCount at `bits` bits. */
export function exactPixel(v: ExactView, x0: number, y0: number, bits: number): number {
  const re = toFixed(parseDecimal(v.centerRe), bits),
    im = toFixed(parseDecimal(v.centerIm), bits),
    w = parseDecimal(v.width);
  // offset W·(2x0 − x_max)/(2 x_max) in fixed point, rounded to nearest
  const wFix = toFixed(w, bits + 40); // 40 more bits, divided away below
  const off = (i: number) => {
    const n = wFix * BigInt(i);
    const d = BigInt(2 * v.pixelsX) << 40n;
    return n >= 0n ? (2n * n + d) / (2n * d) : -((-2n * n + d) / (2n * d));
  };
  const epsFix = toFixed(parseDecimal(String(v.eps)), bits);
  const eps2 = epsFix * epsFix;
  const julia = v.kind === 'julia';
  const cr = julia ? toFixed(parseDecimal(v.cRe!), bits) : 0n,
    ci = julia ? toFixed(parseDecimal(v.cIm!), bits) : 0n;
  const pv = im + off(2 * y0 - v.pixelsY),
    pu = re + off(2 * x0 - v.pixelsX);
  return julia ? exactCount(pu, pv, cr, ci, eps2, bits, v.m) : exactCount(0n, 0n, pu, pv, eps2, bits, v.m);
}

/**
 * A Misiurewicz point c (z_(k+p) = z_k for the orbit of 0) refined by Newton's method from a guess,
 * in fixed point at `bits` bits: g(c) = z_(k+p) − z_k, g' from d_(n+1) = 2 z_n d_n + 1.
 */
export function misiurewicz(guessRe: string, guessIm: string, k: number, p: number, bits: number, steps = 60): [bigint, bigint] {
  const B = BigInt(bits);
  const mul = (ar: bigint, ai: bigint, br: bigint, bi: bigint): [bigint, bigint] => [(ar * br - ai * bi) >> B, (ar * bi + ai * br) >> B];
  let cr = toFixed(parseDecimal(guessRe), bits),
    ci = toFixed(parseDecimal(guessIm), bits);
  const one = 1n << B;
  for (let s = 0; s < steps; s++) {
    let zr = 0n,
      zi = 0n,
      dr = 0n,
      di = 0n,
      gkr = 0n,
      gki = 0n,
      dkr = 0n,
      dki = 0n;
    for (let n = 0; n < k + p; n++) {
      const [pr, pi] = mul(zr, zi, dr, di);
      dr = 2n * pr + one;
      di = 2n * pi;
      const [sr, si] = mul(zr, zi, zr, zi);
      zr = sr + cr;
      zi = si + ci;
      if (n + 1 === k) [gkr, gki, dkr, dki] = [zr, zi, dr, di];
    }
    const gr = zr - gkr,
      gi = zi - gki,
      hr = dr - dkr,
      hi = di - dki;
    const den = (hr * hr + hi * hi) >> B;
    if (den === 0n) break;
    const [nr, ni] = mul(gr, gi, hr, -hi);
    const qr = (nr << B) / den,
      qi = (ni << B) / den;
    cr -= qr;
    ci -= qi;
    if (qr === 0n && qi === 0n) break;
  }
  return [cr, ci];
}
