// The assignment's view of the complex plane (8.1, 8.3): which set, eps, m, the area
// (u_min, u_max) × (v_min, v_max), the resolution x_max × y_max and, for Julia, c.
// Pixel (x0, y0) maps by formula (1), with y0 counted from the bottom row (imaginary axis up).
import { rowStartOf } from '../raster/framebuffer.ts';

export type FractalKind = 'mandelbrot' | 'julia';

export interface FractalView {
  kind: FractalKind;
  /** Threshold: the sequence has escaped once r = |z| ≥ eps. */
  eps: number;
  /** Maximum number of iterations m; k ranges over 0..m. */
  m: number;
  uMin: number;
  uMax: number;
  vMin: number;
  vMax: number;
  /** x_max, y_max: pixels x0 = 0 … width−1, y0 = 0 … height−1. */
  width: number;
  height: number;
  /** Julia's c (ignored for Mandelbrot). */
  cRe: number;
  cIm: number;
}

/** The assignment's first example (Mandelbrot) at 600 × 600. */
const MANDELBROT_EXAMPLE: Readonly<FractalView> = Object.freeze({
  kind: 'mandelbrot',
  eps: 100,
  m: 16,
  uMin: -1.5,
  uMax: 0.5,
  vMin: -1,
  vMax: 1,
  width: 600,
  height: 600,
  cRe: 0,
  cIm: 0,
});
/** The assignment's second example (Julia, c = 0.32 + 0.043i) at 600 × 600. */
const JULIA_EXAMPLE: Readonly<FractalView> = Object.freeze({
  kind: 'julia',
  eps: 100,
  m: 16,
  uMin: -1,
  uMax: 1,
  vMin: -1.2,
  vMax: 1.2,
  width: 600,
  height: 600,
  cRe: 0.32,
  cIm: 0.043,
});

export function example(kind: FractalKind): FractalView {
  return { ...(kind === 'mandelbrot' ? MANDELBROT_EXAMPLE : JULIA_EXAMPLE) };
}

/** Limits shared by the page and the CLI. */
export const LIMITS = { maxIterations: 1_000_000, maxSide: 8192, maxPixels: 8192 * 8192 } as const;

/** What is wrong with the view's eps, m or area, in words, or null. */
function procedureProblem(v: FractalView): string | null {
  const fin = (x: number) => Number.isFinite(x);
  if (!fin(v.eps) || v.eps <= 0) return `eps must be a number > 0, not ${v.eps}`;
  if (!Number.isInteger(v.m) || v.m < 1 || v.m > LIMITS.maxIterations)
    return `m must be a whole number from 1 to ${LIMITS.maxIterations}, not ${v.m}`;
  if (!fin(v.uMin) || !fin(v.uMax) || !(v.uMin < v.uMax)) return `u_min must be less than u_max (got ${v.uMin}, ${v.uMax})`;
  if (!fin(v.vMin) || !fin(v.vMax) || !(v.vMin < v.vMax)) return `v_min must be less than v_max (got ${v.vMin}, ${v.vMax})`;
  return null;
}

/** What is wrong with a view, in words, or null when it can be rendered. */
export function viewProblem(v: FractalView, limits: { maxSide: number; maxPixels: number } = LIMITS): string | null {
  const fin = (x: number) => Number.isFinite(x);
  const procedure = procedureProblem(v);
  if (procedure) return procedure;
  for (const [name, s] of [
    ['x_max', v.width],
    ['y_max', v.height],
  ] as const)
    if (!Number.isInteger(s) || s < 1 || s > limits.maxSide) return `${name} must be a whole number from 1 to ${limits.maxSide}, not ${s}`;
  if (v.width * v.height > limits.maxPixels) return `${v.width}×${v.height} has more than ${limits.maxPixels} pixels`;
  if (v.kind === 'julia' && (!fin(v.cRe) || !fin(v.cIm))) return 'c must be two finite numbers';
  if (!((v.uMax - v.uMin) / v.width > 0) || !((v.vMax - v.vMin) / v.height > 0))
    return 'the area is too small to give each pixel its own point';
  return null;
}

/** Formula (1): u0 of pixel column x0. */
export function pixelU(v: FractalView, x0: number): number {
  return ((v.uMax - v.uMin) / v.width) * x0 + v.uMin;
}
/** Formula (1): v0 of pixel row y0 (y0 = 0 is the bottom row). */
export function pixelV(v: FractalView, y0: number): number {
  return ((v.vMax - v.vMin) / v.height) * y0 + v.vMin;
}

/** Index in a row-major, top-row-first buffer (what canvases and `--json` use) of pixel (x0, y0). */
export function storageIndex(v: { width: number; height: number }, x0: number, y0: number): number {
  return rowStartOf(v.width, v.height, y0) + x0;
}

// --- exploring: new areas from zoom / pan gestures (continuous window coordinates, y up) -------

/** The point of the complex plane under continuous window position (fx, fy); formula (1) extended. */
export function planePoint(v: FractalView, fx: number, fy: number): [number, number] {
  return [((v.uMax - v.uMin) / v.width) * fx + v.uMin, ((v.vMax - v.vMin) / v.height) * fy + v.vMin];
}

/** Formula (1) backwards: the continuous window position (fx, fy), y up, of re + i·im, where u0 of pixel x0 lies at its centre x0 + 0.5. */
export function windowPoint(v: FractalView, re: number, im: number): [number, number] {
  return [(re - v.uMin) / ((v.uMax - v.uMin) / v.width) + 0.5, (im - v.vMin) / ((v.vMax - v.vMin) / v.height) + 0.5];
}

/** Where the eps circle |z| = eps lies against the view's area: 'crosses' it, 'encloses' it, or 'apart' (the area outside it). */
export function epsCircleWhere(v: FractalView, eps: number): 'crosses' | 'encloses' | 'apart' {
  const clamp = (x: number, lo: number, hi: number) => Math.max(lo, Math.min(hi, x));
  const near = Math.hypot(clamp(0, v.uMin, v.uMax), clamp(0, v.vMin, v.vMax));
  const far = Math.hypot(Math.max(-v.uMin, v.uMax), Math.max(-v.vMin, v.vMax));
  return far < eps ? 'encloses' : near > eps ? 'apart' : 'crosses';
}

/** The area scaled by `factor` (< 1 zooms in) about the window point (fx, fy), which stays put. */
export function zoomAbout(v: FractalView, fx: number, fy: number, factor: number): FractalView {
  const [u, w] = planePoint(v, fx, fy);
  return {
    ...v,
    uMin: u + (v.uMin - u) * factor,
    uMax: u + (v.uMax - u) * factor,
    vMin: w + (v.vMin - w) * factor,
    vMax: w + (v.vMax - w) * factor,
  };
}

/** The area moved so that the content follows a drag of (dx, dy) window pixels (y up). */
export function panBy(v: FractalView, dx: number, dy: number): FractalView {
  const du = ((v.uMax - v.uMin) / v.width) * dx,
    dv = ((v.vMax - v.vMin) / v.height) * dy;
  return { ...v, uMin: v.uMin - du, uMax: v.uMax - du, vMin: v.vMin - dv, vMax: v.vMax - dv };
}

/** The area of the window rectangle between two corners (any order); null when it is degenerate. */
export function zoomToRect(v: FractalView, fx0: number, fy0: number, fx1: number, fy1: number): FractalView | null {
  if (Math.abs(fx1 - fx0) < 2 || Math.abs(fy1 - fy0) < 2) return null;
  const [u0, w0] = planePoint(v, Math.min(fx0, fx1), Math.min(fy0, fy1));
  const [u1, w1] = planePoint(v, Math.max(fx0, fx1), Math.max(fy0, fy1));
  return { ...v, uMin: u0, uMax: u1, vMin: w0, vMax: w1 };
}

/**
 * How many distinct doubles a pixel step is worth: the step of formula (1) divided by the spacing
 * of doubles (or floats) near the area. Below ~16 neighbouring pixels start to share a point and
 * the image turns blocky; that is where the precision runs out.
 */
function stepsPerUlp(v: FractalView, mantissaBits = 52): number {
  const mag = Math.max(Math.abs(v.uMin), Math.abs(v.uMax), Math.abs(v.vMin), Math.abs(v.vMax), 2 ** -1000);
  const ulp = 2 ** (Math.floor(Math.log2(mag)) - mantissaBits);
  const step = Math.min((v.uMax - v.uMin) / v.width, (v.vMax - v.vMin) / v.height);
  return step / ulp;
}
/** Below this many ulps per pixel we stop zooming (float64) or warn (float32). */
export const MIN_STEPS_PER_ULP = 16;

export function float64Exhausted(v: FractalView): boolean {
  return stepsPerUlp(v, 52) < MIN_STEPS_PER_ULP;
}
export function float32Exhausted(v: FractalView): boolean {
  return stepsPerUlp(v, 23) < MIN_STEPS_PER_ULP;
}
