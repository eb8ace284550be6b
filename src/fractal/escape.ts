// The escape-time procedure of assignment 8.3, as written (the reference), and a fast kernel that
// returns exactly the same k for every pixel (tested against it pixel for pixel).
//
// The procedure: k = −1; do { k = k + 1; z = z² + c; r = |z| } while (r < eps and k < m).
// So k is the index j of the first z_{j+1} with |z_{j+1}| ≥ eps, and k = m when z_1 … z_m all
// stayed below eps (a point of the set gets m, whatever m is).
import { type FractalView, storageIndex } from './view.ts';
import { rowStartOf } from '../raster/framebuffer.ts';

/** The assignment's procedure for one point: c and z0 as the set prescribes. */
export function escapeCount(cRe: number, cIm: number, z0Re: number, z0Im: number, eps: number, m: number): number {
  let k = -1;
  let zr = z0Re,
    zi = z0Im,
    r: number;
  do {
    k = k + 1;
    const t = zr * zr - zi * zi + cRe; // z_{n+1} = z_n² + c, formula (2)
    zi = 2 * zr * zi + cIm;
    zr = t;
    r = Math.sqrt(zr * zr + zi * zi);
  } while (r < eps && k < m);
  return k;
}

/** k of pixel (x0, y0) by the procedure: formula (1), then escapeCount. */
export function pixelCount(v: FractalView, x0: number, y0: number): number {
  const u0 = ((v.uMax - v.uMin) / v.width) * x0 + v.uMin; // formula (1)
  const v0 = ((v.vMax - v.vMin) / v.height) * y0 + v.vMin;
  return v.kind === 'mandelbrot' ? escapeCount(u0, v0, 0, 0, v.eps, v.m) : escapeCount(v.cRe, v.cIm, u0, v0, v.eps, v.m);
}

/** The plain reference: every pixel through the procedure. `out` is row-major, top row first. */
export function renderPlain(v: FractalView, out = new Uint32Array(v.width * v.height)): Uint32Array {
  for (let y0 = 0; y0 < v.height; y0++) for (let x0 = 0; x0 < v.width; x0++) out[storageIndex(v, x0, y0)] = pixelCount(v, x0, y0);
  return out;
}

// --- the fast kernel ------------------------------------------------------------------------

/**
 * The smallest double s with Math.sqrt(s) ≥ eps. Because sqrt is correctly rounded and monotonic,
 * `sqrt(s) < eps` is exactly `s < escapeThreshold(eps)`: no square root per iteration, same k.
 */
export function escapeThreshold(eps: number): number {
  if (!(eps > 0)) return 0;
  if (eps === Infinity) return Infinity;
  let t = eps * eps;
  if (t === Infinity) t = Number.MAX_VALUE;
  while (t > 0 && Math.sqrt(prevDouble(t)) >= eps) t = prevDouble(t);
  while (Math.sqrt(t) < eps) t = nextDouble(t);
  return t;
}

const f64 = new Float64Array(1);
const u64 = new BigUint64Array(f64.buffer);
function nextDouble(x: number): number {
  if (x === Infinity) return x;
  f64[0] = x;
  u64[0] += 1n;
  return f64[0];
}
function prevDouble(x: number): number {
  if (x <= 0) return 0;
  f64[0] = x;
  u64[0] -= 1n;
  return f64[0];
}

/**
 * Skipping whole points is allowed only where it cannot change k: c well inside the main cardioid
 * (attracting fixed point, multiplier |1 − √(1−4c)| ≤ 0.98) or the period-2 bulb (multiplier
 * 4|c + 1| ≤ 0.98), and only when eps > 2.1 — such orbits stay in the filled Julia set, inside
 * |z| ≤ 2, so the procedure runs to k = m. Points close to the boundary (slow convergence) are iterated.
 */
export const SKIP_MULTIPLIER = 0.98;
export function insideCardioidOrBulb(cr: number, ci: number): boolean {
  const ci2 = ci * ci;
  if ((cr + 1) * (cr + 1) + ci2 <= (SKIP_MULTIPLIER / 4) ** 2) return true; // period-2 bulb: |c + 1| < 1/4
  // cheap test first: inside the cardioid iff q (q + (x − 1/4)) < y²/4, q = (x − 1/4)² + y²
  const xq = cr - 0.25,
    q = xq * xq + ci2;
  if (!(q * (q + xq) < 0.25 * ci2)) return false;
  // then the margin: |λ| = |1 − √(1 − 4c)| ≤ SKIP_MULTIPLIER, principal complex square root
  const wr = 1 - 4 * cr,
    wi = -4 * ci;
  const mod = Math.sqrt(wr * wr + wi * wi);
  const sr = Math.sqrt((mod + wr) / 2);
  const si = (wi < 0 ? -1 : 1) * Math.sqrt(Math.max(0, (mod - wr) / 2));
  const lr = 1 - sr;
  return lr * lr + si * si <= SKIP_MULTIPLIER * SKIP_MULTIPLIER;
}

/** A window rectangle of pixels: x0 ∈ [x, x+w), y0 ∈ [y, y+h), y from the bottom row. */
export interface Tile {
  x: number;
  y: number;
  w: number;
  h: number;
}

const MAX_COLS = 16384;
const uCol = new Float64Array(MAX_COLS); // u0 of each column of the tile, computed once per tile
const vRow = new Float64Array(MAX_COLS); // v0 of each row of the tile
const rowIterations = new Float64Array(MAX_COLS); // Σ (k + 1) of each row, for mirrored rows

/**
 * The fast kernel over one tile; `out` (w·h, top row first) gets the same k as the procedure.
 * `step` > 1 is the coarse preview: one point per step × step block, copied over the block.
 * With `smooth`, `smoothOut` gets a continuous escape value ν (k + 1 − log2(ln|z| / ln eps);
 * m for points that stayed), for smooth colouring. Returns the procedure's iterations (Σ (k + 1)).
 */
export function renderTile(v: FractalView, tile: Tile, out: Uint32Array, step = 1, smoothOut: Float32Array | null = null): number {
  const { eps, m } = v;
  const T = escapeThreshold(eps);
  const du = (v.uMax - v.uMin) / v.width,
    dv = (v.vMax - v.vMin) / v.height;
  const mandel = v.kind === 'mandelbrot';
  const skipOk = mandel && T > 4.41; // eps > 2.1
  const logEps = Math.log(eps);
  const { x: tx, y: ty, w, h } = tile;
  for (let i = 0; i < w; i += step) uCol[i] = du * (tx + i) + v.uMin; // formula (1)
  let total = 0;
  for (let j = 0; j < h; j += step) {
    const y0 = ty + j;
    const v0 = dv * y0 + v.vMin; // formula (1)
    vRow[j] = v0;
    const row = rowStartOf(w, h, j); // top row first
    // Mirror: the orbit of conj(c) is the conjugate of the orbit of c, bit for bit (negation is
    // exact and rounding is symmetric), so a row whose v0 is exactly −v0 of a row done before has
    // the same k in every column. Only exact negatives count; rows ascend in v0.
    if (mandel && step === 1 && v0 > 0) {
      // The candidates are clamped to the rows done (0 … j − 1) before the loop, so g stays a small
      // integer: for a deep view the guess can lie beyond 2^53 (or be NaN), where g++ would not move g.
      const guess = Math.round((-v0 - v.vMin) / dv) - ty;
      const lo = Math.max(0, guess - 1),
        hi = Math.min(j - 1, guess + 1);
      let mirror = -1;
      if (lo <= hi) for (let g = lo; g <= hi; g++) if (vRow[g] === -v0) mirror = g;
      if (mirror >= 0) {
        const src = rowStartOf(w, h, mirror);
        out.copyWithin(row, src, src + w);
        if (smoothOut) smoothOut.copyWithin(row, src, src + w);
        rowIterations[j] = rowIterations[mirror];
        total += rowIterations[j];
        continue;
      }
    }
    const totalBefore = total;
    for (let i = 0; i < w; i += step) {
      const u0 = uCol[i];
      let cr: number, ci: number, zr: number, zi: number;
      if (mandel) {
        cr = u0;
        ci = v0;
        zr = 0;
        zi = 0;
      } else {
        cr = v.cRe;
        ci = v.cIm;
        zr = u0;
        zi = v0;
      }
      let k = 0;
      let zr2 = zr * zr,
        zi2 = zi * zi;
      if (skipOk && insideCardioidOrBulb(cr, ci)) {
        k = m;
        if (smoothOut) zr2 = -1;
      } else {
        // Periodicity: the iteration is deterministic in z, so an exact repeat of an earlier z means
        // the orbit cycles through values that all passed the test: it never escapes, k = m.
        let pr = zr,
          pi = zi,
          nextSave = 1;
        for (;;) {
          zi = 2 * zr * zi + ci; // same expressions as escapeCount: bit-identical z
          zr = zr2 - zi2 + cr;
          zr2 = zr * zr;
          zi2 = zi * zi;
          if (!(zr2 + zi2 < T) || k >= m) break;
          k++;
          if (zr === pr && zi === pi) {
            k = m;
            zr2 = -1;
            break;
          }
          if (k === nextSave) {
            pr = zr;
            pi = zi;
            nextSave *= 2;
          }
        }
      }
      total += k + 1;
      if (step === 1) {
        out[row + i] = k;
        if (smoothOut) smoothOut[row + i] = smoothValue(k, m, zr2 + zi2, logEps, zr2 < 0);
      } else {
        const s = smoothOut ? smoothValue(k, m, zr2 + zi2, logEps, zr2 < 0) : 0;
        const jEnd = Math.min(h, j + step),
          iEnd = Math.min(w, i + step);
        for (let jj = j; jj < jEnd; jj++) {
          const r2 = rowStartOf(w, h, jj);
          for (let ii = i; ii < iEnd; ii++) {
            out[r2 + ii] = k;
            if (smoothOut) smoothOut[r2 + ii] = s;
          }
        }
      }
    }
    rowIterations[j] = total - totalBefore;
  }
  return total;
}

/** ν = k + 1 − log2(ln|z| / ln eps): continuous across the bands of k, in (k, k + 1] for large eps. */
function smoothValue(k: number, m: number, r2: number, logEps: number, stayed: boolean): number {
  if (stayed || k >= m || !(r2 > 1) || !(logEps > 0)) return k;
  const nu = k + 1 - Math.log2((0.5 * Math.log(r2)) / logEps);
  return nu < 0 ? 0 : nu > m ? m : nu;
}

/** The fast kernel over the whole view (one tile). */
export function renderFast(v: FractalView, out = new Uint32Array(v.width * v.height), smoothOut: Float32Array | null = null): Uint32Array {
  if (v.width > MAX_COLS) throw new RangeError(`at most ${MAX_COLS} columns`);
  renderTile(v, { x: 0, y: 0, w: v.width, h: v.height }, out, 1, smoothOut);
  return out;
}

/** Iterations the procedure performs for these counts: Σ (k + 1). */
export function procedureIterations(counts: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < counts.length; i++) s += counts[i] + 1;
  return s;
}
