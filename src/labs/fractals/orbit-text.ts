// The words of lab 8's orbit step-through (orbit.ts) about the traced pixel, DOM-free: which point it
// is, the verdict beside the image's k, and the notes on the eps circle, precision and clipping.
import type { FractalKind, FractalView } from '../../fractal/index.ts';
import { verdictText, type OrbitTrace } from './orbit-trace.ts';
import { epsCircleWhere, toWindow, onView, DRAWN_POINTS } from './orbit-draw.ts';

export const NAMES: Record<FractalKind, string> = { mandelbrot: 'Mandelbrot', julia: 'Julia' };

const cut = (s: string) => (s.length > 40 ? `${s.slice(0, 40)}…` : s);

/** The lines about trace `t` on the view `v`; `imageK` is the image's k at the pixel (null: still rendering). */
export function describeTrace(t: OrbitTrace, v: FractalView, imageK: number | null): { point: string; verdict: string; note: string } {
  const where = t.exact
    ? `${t.kind === 'mandelbrot' ? 'c' : 'z_0'} = ${cut(t.exact.re)} + ${cut(t.exact.im)}i (exact, past float64)`
    : t.kind === 'mandelbrot'
      ? `c = u0 + i·v0 = ${t.c[0]} + ${t.c[1]}i by formula (1), z_0 = 0`
      : `z_0 = u0 + i·v0 = ${t.z0[0]} + ${t.z0[1]}i by formula (1), c = ${t.c[0]} + ${t.c[1]}i`;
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
    const [fx, fy] = toWindow(v, t.re[i], t.im[i]);
    if (!onView(fx, fy, v.width, v.height)) n++;
  }
  return n;
}
