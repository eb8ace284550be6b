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

/** u0 + i·v0 of pixel (x0, y0) by formula (1), with the kernel's arithmetic (renderTile's du · x0 + u_min). */
export function pixelPoint(v: FractalView, x0: number, y0: number): [number, number] {
  return [((v.uMax - v.uMin) / v.width) * x0 + v.uMin, ((v.vMax - v.vMin) / v.height) * y0 + v.vMin];
}

/** k of pixel (x0, y0) by the procedure: formula (1), then escapeCount. */
export function pixelCount(v: FractalView, x0: number, y0: number): number {
  const u0 = ((v.uMax - v.uMin) / v.width) * x0 + v.uMin; // formula (1), as pixelPoint (no array per pixel: renderPlain is a bench's baseline)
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
 * (attracting fixed point, multiplier |1 − √(1−4c)| ≤ 0.995) or the period-2 bulb (multiplier
 * 4|c + 1| ≤ 0.995), and only when eps ≥ 2 (SKIP_MIN_EPS). Points close to the boundary (slow
 * convergence) are iterated. Why the procedure gives k = m to every skipped point:
 *
 * 1. The skip region is inside M: the closed cardioid and the closed period-2 bulb are in M, and the
 *    region is a smaller closed set strictly inside them (multiplier ≤ 0.995 < 1), so it is in M's
 *    interior, where the orbit of 0 is attracted to a cycle.
 * 2. For c in M, |z_n| ≤ 2 for every n: if |z_n| > 2 ≥ |c| (|c| ≤ 2 on M), then
 *    |z_{n+1}| ≥ |z_n|² − |c| > |z_n| and the orbit runs off to ∞, so c ∉ M. Equality |z_n| = 2
 *    forces |z_{n+1}| ≥ 4 − |c| > 2 unless |c| = 2, and the only such point of M is c = −2, which
 *    is not in the region (the bulb part is |c + 1| ≤ 0.249, so Re c ≥ −1.249; the cardioid part is
 *    in |c| ≤ 3/4). So r = |z_n| < 2 ≤ eps at every step and the loop runs until k = m.
 * 3. The region even has a margin: the orbit stays in the filled Julia set K_c, and K_c lies in
 *    |z| ≤ R_c = (1 + √(1 + 4|c|)) / 2 (beyond R_c, |z|² − |c| > |z| and the orbit grows), with
 *    |c| ≤ 1.249 on the region, so every z_n has |z_n| ≤ 1.725 < 2 — for exact arithmetic. (The
 *    largest |z_n| actually met on the region is |z_1| = |c| ≈ 1.249, at the bulb's left end.)
 * 4. Floating point: the kernel tests the rounded orbit. Each step rounds with a relative error of
 *    a few 2⁻⁵³ (about 1e-15 absolute here), against a margin of 0.27 below 2. Near the attracting
 *    fixed point z* of a cardioid point the map contracts: f(z) − z* = (z − z*)(z + z*) and
 *    |z + z*| ≤ |2z*| + |z − z*| = |λ| + |z − z*|, so the disc of radius 0.002 about z* maps into
 *    radius 0.002 · (0.995 + 0.002), a slack of 6e-6, ten orders of magnitude above the rounding
 *    (the same holds for f∘f about the 2-cycle of a bulb point); once there the float orbit stays
 *    there, and the transient before it follows the exact orbit to within rounding.
 *    tests/unit/fractal/escape.test.ts checks it: the float orbits of a fine grid over the region
 *    and along its edge (where convergence is slowest) are iterated until they cycle, and the largest
 *    |z|² they reach stays below 3 (|z| < 1.74); and the fast kernel equals the procedure pixel for
 *    pixel at eps = 2 on views across the region's edge.
 * The region's own test is computed in floats: a point a rounding error outside multiplier 0.995 is
 * still deep inside M, so the closed inequality (≤) is kept; no further margin is needed.
 * Below eps = 2 the skip is off: points of the cardioid such as c = −0.7 reach |z| ≥ eps.
 */
const SKIP_MIN_EPS = 2;
export const SKIP_MULTIPLIER = 0.995; // as near 1 as the argument above allows: a quarter off an eps = 2 frame against 0.98
/** Whether the kernel may skip points of the cardioid and bulb (Mandelbrot only) at this eps. */
export function skipAllowed(eps: number): boolean {
  return eps >= SKIP_MIN_EPS;
}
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
  const skipOk = mandel && skipAllowed(eps); // eps ≥ 2: see insideCardioidOrBulb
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
export function smoothValue(k: number, m: number, r2: number, logEps: number, stayed: boolean): number {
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
