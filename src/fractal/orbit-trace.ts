// The orbit behind one pixel's k (lab 8's step-through on #/fractals): z_0 and
// every z the procedure of 8.3 computes, z_1 … z_{k+1} (k + 2 points), kept in two Float64Arrays so
// that m up to 1e6 costs 16 MB and no garbage. The arithmetic is escapeCount's (escape.ts) and the
// point is the pixel's by formula (1) as the kernel computes it, so k is the image's. Past float64
// the pixel's exact point (deep/view.ts pixelCenter) is iterated in BigInt fixed point by the deep
// reference code (deepReference) and the values kept as doubles.
import type { FractalKind, FractalView } from './index.ts';
import { pixelCenter, deepReference, type DeepView, type DeepReference } from './deep/index.ts';
import { orbitArrays } from './orbit.ts';
import { pixelPoint } from './escape.ts';

export interface OrbitTrace {
  kind: FractalKind;
  /** The pixel (x0, y0), y0 from the bottom row. */
  x0: number;
  y0: number;
  /** c and z_0 as doubles (past float64: the nearest doubles of the exact point). */
  c: [number, number];
  z0: [number, number];
  /** The exact point as decimals past float64 (c for Mandelbrot, z_0 for Julia), else null. */
  exact: { re: string; im: string } | null;
  eps: number;
  m: number;
  /** The procedure's k. */
  k: number;
  /** Points z_0 … z_{n−1}, n = k + 2. */
  n: number;
  re: Float64Array;
  im: Float64Array;
  /** Whether z_{k+1} is outside the eps circle (false: k = m and it stayed). */
  escaped: boolean;
}

/** The orbit of pixel (x0, y0) of a float view: Mandelbrot c = u0 + i·v0, z_0 = 0; Julia z_0 = u0 + i·v0, c the view's. */
export function traceFloat(v: FractalView, x0: number, y0: number): OrbitTrace {
  const p = pixelPoint(v, x0, y0);
  const mandel = v.kind === 'mandelbrot';
  const c: [number, number] = mandel ? p : [v.cRe, v.cIm];
  const z0: [number, number] = mandel ? [0, 0] : p;
  const o = orbitArrays(c[0], c[1], z0[0], z0[1], v.eps, v.m);
  return { kind: v.kind, x0, y0, c, z0, exact: null, eps: v.eps, m: v.m, ...o };
}

/**
 * The orbit of pixel (x0, y0) of a deep view, from its exact point: BigInt fixed point at the
 * view's precision (deepReference stops at the first |Z| ≥ max(eps, 2), exactly tested). For
 * eps ≥ 2 that is the procedure's stop; for eps < 2 the first |z| ≥ eps is found in the doubles.
 * Where the exact orbit ends before the procedure does (it stayed for all m steps, or Julia's z_0
 * was outside), the procedure goes on in doubles: z_{m+1}, computed before the test k < m.
 */
export function traceDeep(d: DeepView, x0: number, y0: number): OrbitTrace {
  const at = pixelView(d, x0, y0);
  return traceFromReference(d, x0, y0, deepReference(at));
}

/** The deep view centred on pixel (x0, y0)'s exact point: its reference orbit is that pixel's orbit (the page computes it in a worker). */
export function pixelView(d: DeepView, x0: number, y0: number): DeepView {
  const p = pixelCenter(d, x0, y0);
  return { ...d, centerRe: p.re, centerIm: p.im };
}

/** traceDeep's orbit from the reference orbit of pixelView(d, x0, y0). */
export function traceFromReference(d: DeepView, x0: number, y0: number, ref: DeepReference): OrbitTrace {
  const at = pixelView(d, x0, y0);
  const p = { re: at.centerRe, im: at.centerIm };
  const { eps, m } = d;
  const mandel = d.kind === 'mandelbrot';
  const cRe = mandel ? Number(p.re) : Number(d.cRe ?? 0),
    cIm = mandel ? Number(p.im) : Number(d.cIm ?? 0);
  const len = ref.length,
    O = ref.orbit;
  let last = -1; // the index of z_{k+1}
  if (eps >= 2 && ref.escapedAt >= 1) last = ref.escapedAt;
  else for (let j = 1; j < len && last < 0; j++) if (!(Math.sqrt(O[2 * j] * O[2 * j] + O[2 * j + 1] * O[2 * j + 1]) < eps)) last = j;
  let k: number, n: number, escaped: boolean;
  let re = new Float64Array(0),
    im = re;
  const copy = (count: number, extra: number) => {
    re = new Float64Array(count + extra);
    im = new Float64Array(count + extra);
    for (let j = 0; j < count; j++) [re[j], im[j]] = [O[2 * j], O[2 * j + 1]];
  };
  if (last >= 1) {
    k = last - 1;
    n = last + 1;
    escaped = true;
    copy(n, 0);
  } else {
    // z_1 … z_j all stayed (j = len − 1, at k = j − 1): the procedure goes on from z_j in doubles
    // (z_{m+1} when the reference did all m steps)
    const j = len - 1;
    const rest = orbitArrays(cRe, cIm, O[2 * j], O[2 * j + 1], eps, m - j);
    k = j + rest.k;
    n = j + rest.n;
    escaped = rest.escaped;
    copy(j, rest.n);
    re.set(rest.re, j);
    im.set(rest.im, j);
  }
  return {
    kind: d.kind,
    x0,
    y0,
    c: [cRe, cIm],
    z0: [re[0], im[0]],
    exact: p,
    eps,
    m,
    k,
    n,
    re,
    im,
    escaped,
  };
}

/** |z_i| for the page: hypot, which does not overflow where the procedure's r may read Infinity. */
export const modulus = (t: OrbitTrace, i: number): number => Math.hypot(t.re[i], t.im[i]);
/** Whether z_i is outside the eps circle as the procedure tests it (r < eps false). */
export const outside = (t: OrbitTrace, i: number): boolean => !(Math.sqrt(t.re[i] * t.re[i] + t.im[i] * t.im[i]) < t.eps);
