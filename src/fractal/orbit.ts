// The orbit behind one k of the procedure of 8.3 (lab 8's step-through and
// `icg fractal orbit`): z_0 and every z the procedure computes, with the same arithmetic as
// escapeCount (escape.ts), so k is the same.
//
// How many: the loop `k = −1; do { k = k + 1; z = z² + c; r = |z| } while (r < eps and k < m)`
// runs once for each k = 0 … k_end, computing z_1 … z_{k_end + 1}; with z_0 that is k + 2 points.
// When k < m the loop stopped because |z_{k+1}| ≥ eps, so the last point is the first outside the
// eps circle. When k = m it stopped because k reached m: z_{m+1} was still computed (the test of
// k < m comes after it), and it may lie inside or outside the circle.

export interface EscapeOrbit {
  /** The procedure's k (escapeCount's). */
  k: number;
  /** z_0, z_1, …, z_{k+1} as [re, im]: k + 2 points. */
  orbit: [number, number][];
}

/** The orbit as two arrays (z_0 … z_{n−1}, n = k + 2): m up to 1e6 costs 16 MB and no garbage. */
export interface OrbitArrays {
  k: number;
  n: number;
  re: Float64Array;
  im: Float64Array;
  /** Whether z_{k+1} is outside the eps circle (false: k = m and it stayed). */
  escaped: boolean;
}

/** The procedure of 8.3 for one point (c and z_0 as the set prescribes), every z kept, as [re, im] pairs. */
export function escapeOrbit(cRe: number, cIm: number, z0Re: number, z0Im: number, eps: number, m: number): EscapeOrbit {
  const { k, n, re, im } = orbitArrays(cRe, cIm, z0Re, z0Im, eps, m);
  const orbit: [number, number][] = [];
  for (let i = 0; i < n; i++) orbit.push([re[i], im[i]]);
  return { k, orbit };
}

/** The same orbit in two Float64Arrays (the page's step-through keeps orbits of up to m = 1e6 steps). */
export function orbitArrays(cRe: number, cIm: number, z0Re: number, z0Im: number, eps: number, m: number): OrbitArrays {
  let cap = Math.min(m + 2, 1024);
  let re: Float64Array = new Float64Array(cap),
    im: Float64Array = new Float64Array(cap);
  re[0] = z0Re;
  im[0] = z0Im;
  let k = -1;
  let zr = z0Re,
    zi = z0Im,
    r: number;
  do {
    k = k + 1;
    const t = zr * zr - zi * zi + cRe; // z_{n+1} = z_n² + c, formula (2); as in escapeCount
    zi = 2 * zr * zi + cIm;
    zr = t;
    if (k + 1 >= cap) {
      cap = Math.min(m + 2, cap * 4);
      re = grow(re, cap);
      im = grow(im, cap);
    }
    re[k + 1] = zr;
    im[k + 1] = zi;
    r = Math.sqrt(zr * zr + zi * zi);
  } while (r < eps && k < m);
  const n = k + 2;
  return { k, n, re: re.subarray(0, n), im: im.subarray(0, n), escaped: !(r < eps) };
}

function grow(a: Float64Array, cap: number): Float64Array {
  const b = new Float64Array(cap);
  b.set(a);
  return b;
}
