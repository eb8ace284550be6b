// The words of lab 8's orbit step-through (orbit.ts) about the traced pixel, DOM-free: which point it
// is, the verdict beside the image's k, and the notes on the eps circle, precision and clipping.
import type { FractalKind, FractalView } from '../../fractal/index.ts';
import { shortestInPixel } from '../../fractal/pick.ts';
import { modulus, outside, type OrbitTrace } from '../../fractal/orbit-trace.ts';
import { epsCircleWhere, windowPoint } from '../../fractal/view.ts';
import { onView, DRAWN_POINTS } from './orbit-draw.ts';

const fmt = (x: number) => (Number.isFinite(x) ? String(Number(x.toPrecision(6))) : x > 0 ? '∞' : '−∞');
/** z as text: "0.32 + 0.043i", "−1.25 − 0i". */
function complexText(re: number, im: number): string {
  return `${fmt(re).replace('-', '−')} ${im < 0 || Object.is(im, -0) ? '−' : '+'} ${fmt(Math.abs(im))}i`;
}
export const numText = (x: number): string => fmt(x).replace('-', '−');

/** The verdict of the whole orbit: "escaped at k = 2 …" or "did not escape in m = 16 iterations". */
export function verdictText(t: OrbitTrace): string {
  const last = t.n - 1;
  return t.k < t.m
    ? `escaped at k = ${t.k}: |z_${last}| = ${numText(modulus(t, last))} ≥ eps = ${numText(t.eps)}`
    : `did not escape in m = ${t.m} iterations: k = m${t.escaped ? ` (z_${last}, computed before the test k < m, lies outside)` : ''}`;
}

/** Step i's sentence (step i shows z_i), for the live region and the line under the controls. */
export function stepSentence(t: OrbitTrace, i: number): string {
  const z = `z_${i} = ${complexText(t.re[i], t.im[i])}, |z_${i}| = ${numText(modulus(t, i))}`;
  if (i === 0) return `${z}: the start (${t.kind === 'mandelbrot' ? 'z_0 = 0, c = the pixel’s point' : 'z_0 = the pixel’s point'}).`;
  const head = `k = ${i - 1}: ${z}`;
  const last = i === t.n - 1;
  const out = outside(t, i);
  if (last && t.k < t.m) return `${head} ≥ eps: escaped, k = ${t.k}.`;
  if (last) return `${head} ${out ? '≥' : '<'} eps; k = m = ${t.m}: did not escape in ${t.m} iterations.`;
  return `${head} < eps: go on.`;
}

export const NAMES: Record<FractalKind, string> = { mandelbrot: 'Mandelbrot', julia: 'Julia' };

const cut = (s: string) => (s.length > 40 ? `${s.slice(0, 40)}…` : s);

const signed = (x: number) => String(x).replace('-', '−');
/** re + im·i as text: "0.32 + 0.043i", "−1.083 − 0.583i". */
const complex = (re: number, im: number) => `${signed(re)} ${im < 0 || Object.is(im, -0) ? '−' : '+'} ${signed(Math.abs(im))}i`;

/**
 * The pixel's point u0 + i·v0 as a student would write it: the shortest decimals that formula (1)
 * maps back to the pixel (as a pick gives), "=" when they are the double itself, else "≈" (the
 * double's own digits, −0.26249999999999996, are formula (1)'s rounding, not the point).
 */
function pixelPointText(v: FractalView, t: OrbitTrace, p: readonly number[]): string {
  const re = shortestInPixel(v.uMin, v.uMax, v.width, t.x0),
    im = shortestInPixel(v.vMin, v.vMax, v.height, t.y0);
  const same = re === p[0] && im === p[1];
  return `u0 + i·v0 ${same ? '=' : '≈'} ${complex(re, im)} by formula (1)${same ? '' : ' (the shortest decimals in the pixel, as a pick gives)'}`;
}

/** The lines about trace `t` on the view `v`; `imageK` is the image's k at the pixel (null: still rendering). */
export function describeTrace(t: OrbitTrace, v: FractalView, imageK: number | null): { point: string; verdict: string; note: string } {
  const where = t.exact
    ? `${t.kind === 'mandelbrot' ? 'c' : 'z_0'} = ${cut(t.exact.re)} + ${cut(t.exact.im)}i (exact, past float64)`
    : t.kind === 'mandelbrot'
      ? `c = ${pixelPointText(v, t, t.c)}, z_0 = 0`
      : `z_0 = ${pixelPointText(v, t, t.z0)}, c = ${complex(t.c[0], t.c[1])}`;
  const point = `Traced: ${NAMES[t.kind]} pixel (${t.x0}, ${t.y0}): ${where}; eps = ${t.eps}, m = ${t.m}.`;
  const image =
    imageK === null
      ? ' (the image is still rendering)'
      : imageK === t.k
        ? `; the image has the same k = ${imageK} at this pixel`
        : `; the image has k = ${imageK} here (by perturbation from the view’s reference orbit)`;
  const circle = epsCircleWhere(v, t.eps);
  const notes = [
    circle === 'crosses'
      ? `The dashed circle is |z| = eps = ${t.eps}.`
      : circle === 'encloses'
        ? `The eps circle |z| = ${t.eps} lies outside the view (it encloses the whole view).`
        : `The eps circle |z| = ${t.eps} lies outside the view (the view is outside it).`,
  ];
  if (t.exact)
    notes.push(
      'The orbit is computed exactly (BigInt fixed point) from the pixel’s exact point; its values are shown and drawn as doubles.',
    );
  if (t.n > DRAWN_POINTS) notes.push(`Only the last ${DRAWN_POINTS} points up to the current step are drawn.`);
  const off = countOutside(t, v);
  if (off)
    notes.push(
      `${off} of the ${t.n} points ${off === 1 ? 'lies' : 'lie'} outside the view: the current one is then shown by an arrow at the border.`,
    );
  return { point, verdict: `Verdict: ${verdictText(t)}${image}.`, note: notes.join(' ') };
}

/** How many of the orbit's points lie outside the view. */
function countOutside(t: OrbitTrace, v: FractalView): number {
  let n = 0;
  for (let i = 0; i < t.n; i++) {
    const [fx, fy] = windowPoint(v, t.re[i], t.im[i]);
    if (!onView(fx, fy, v.width, v.height)) n++;
  }
  return n;
}
