// Julia's c on the Mandelbrot view: the verdict (in the set or not, with the procedure's k) and
// the marker drawn on the Mandelbrot canvas.
import { escapeCount, type FractalView } from '../../fractal/index.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { viewOf, type Params } from './params.ts';

const MEMBERSHIP_ITERATIONS = 10000;
/** The marker's two arms, half-lengths in CSS pixels. */
const ARMS = [
  [7, 0],
  [0, 7],
] as const;

const fmt = (x: number) => String(Number(x.toPrecision(15)));
const complexText = (re: number, im: number) => `${fmt(re)} ${im < 0 ? '−' : '+'} ${fmt(Math.abs(im))}i`;

/** Writes whether c is in the Mandelbrot set (|z| ≤ 2 for many iterations) into `el`. */
export function showVerdict(el: HTMLElement, p: Params): void {
  const [re, im] = p.c;
  const mv = viewOf(p, 'mandelbrot');
  const k = escapeCount(re, im, 0, 0, mv.eps, mv.m);
  const deep = escapeCount(re, im, 0, 0, 2, MEMBERSHIP_ITERATIONS); // |z| > 2 means escape for sure
  const inSet = deep === MEMBERSHIP_ITERATIONS;
  el.dataset.inSet = String(inSet);
  el.classList.toggle('in-set', inSet);
  el.textContent =
    `c = ${complexText(re, im)}: ` +
    (inSet
      ? `|z| stays ≤ 2 for ${MEMBERSHIP_ITERATIONS} iterations, so c is in the Mandelbrot set and this Julia set is connected.`
      : `|z| exceeds 2 after ${deep + 1} iterations, so c is not in the Mandelbrot set and this Julia set is not connected (it is dust).`) +
    ` With the Mandelbrot view’s eps = ${fmt(mv.eps)} and m = ${mv.m} the procedure gives c the count k = ${k}${k === mv.m ? ' = m' : ''}.`;
}

/** The marker of c (a magenta cross on a dark one) on the Mandelbrot view, when c is inside it. */
export function drawCMarker(o: CanvasRenderingContext2D, cv: CanvasView, v: FractalView, c: readonly number[]): void {
  const fx = (c[0] - v.uMin) / ((v.uMax - v.uMin) / v.width) + 0.5;
  const fy = (c[1] - v.vMin) / ((v.vMax - v.vMin) / v.height) + 0.5;
  if (!(fx >= 0 && fy >= 0 && fx <= v.width && fy <= v.height)) return;
  const [x, y] = cv.toCss(fx, fy);
  const cross = (width: number, colour: string) => {
    o.lineWidth = width;
    o.strokeStyle = colour;
    o.beginPath();
    for (const [dx, dy] of ARMS) {
      o.moveTo(x - dx, y - dy);
      o.lineTo(x + dx, y + dy);
    }
    o.stroke();
  };
  cross(3, 'rgba(0,0,0,0.7)');
  cross(1.5, '#ff3bd4');
}
