// Lab 6's plot of the weight functions over t ∈ [0, 1]: on the left the Bernstein
// polynomials b_i,n(t) (6.1), on the right the assignment's f_i,n(t) (recursion 3, f_0,n = 1), each
// curve named at its label, the current t marked by a vertical line and each curve's value at t by
// a dot. Always shown, under the editor views; it follows t and the number of control points.
import { bernstein, weightFunction } from '../../geometry/bezier.ts';
import { h } from '../../ui/dom.ts';

const W = 230,
  H = 150,
  PAD = { l: 24, r: 8, t: 14, b: 18 };
const SAMPLES = 80;
/** Labels only up to this degree (beyond it the curves crowd each other). */
const MAX_LABELLED = 10;
const CURVE_COLORS = ['#2458c6', '#e07000', '#1b8f3a', '#8a3cc8', '#c0306a', '#00879a', '#7a6a00', '#555'];

export interface WeightsPlot {
  element: HTMLElement;
  /** Draws both plots for degree n with t marked. */
  draw(n: number, t: number): void;
}

export function weightsPlot(): WeightsPlot {
  const make = (id: string, label: string) => {
    const c = h('canvas', { id, class: 'weights-canvas', role: 'img', 'aria-label': label });
    c.width = W * (window.devicePixelRatio || 1);
    c.height = H * (window.devicePixelRatio || 1);
    c.style.width = `${W}px`;
    c.style.height = `${H}px`;
    return c;
  };
  const bc = make('bernstein-plot', 'the Bernstein polynomials b_i,n(t) over t from 0 to 1');
  const fc = make('weights-plot', 'the weight functions f_i,n(t) of the assignment over t from 0 to 1');
  const caption = h('p', { id: 'weights-caption', class: 'muted weights-caption' });
  const element = h(
    'div',
    { class: 'weights', id: 'weights' },
    h('div', { class: 'view-label', text: 'the weights over t: Bernstein b_i,n (left) and f_i,n (right)' }),
    h('div', { class: 'weights-row' }, bc, fc),
    caption,
  );
  return {
    element,
    draw(n, t) {
      plot(bc, n, t, (i, u) => bernstein(i, n, u), 'b');
      plot(fc, n, t, (i, u) => weightFunction(i, n, u), 'f');
      const at = (fn: (i: number) => number, name: string) =>
        Array.from({ length: Math.min(n + 1, MAX_LABELLED + 1) }, (_, i) => `${name}${i},${n} = ${fn(i).toFixed(3)}`).join(', ');
      caption.textContent = `At t = ${t.toFixed(3)}: ${at((i) => bernstein(i, n, t), 'b')}; ${at((i) => weightFunction(i, n, t), 'f')}${n > MAX_LABELLED ? ', …' : ''}.`;
      bc.dataset.t = fc.dataset.t = String(t);
      bc.dataset.n = fc.dataset.n = String(n);
    },
  };
}

function plot(c: HTMLCanvasElement, n: number, t: number, f: (i: number, t: number) => number, name: string): void {
  const ctx = c.getContext('2d');
  if (!ctx) return;
  const k = c.width / W;
  ctx.setTransform(k, 0, 0, k, 0, 0);
  ctx.clearRect(0, 0, W, H);
  const x = (u: number) => PAD.l + u * (W - PAD.l - PAD.r),
    y = (v: number) => H - PAD.b - v * (H - PAD.t - PAD.b);
  ctx.strokeStyle = '#c4cbd6';
  ctx.lineWidth = 1;
  ctx.strokeRect(x(0), y(1), x(1) - x(0), y(0) - y(1));
  ctx.font = '10px system-ui, sans-serif';
  ctx.fillStyle = '#5b6675';
  ctx.fillText('0', x(0) - 3, H - 5);
  ctx.fillText('1', x(1) - 3, H - 5);
  ctx.fillText('t', (x(0) + x(1)) / 2, H - 5);
  ctx.fillText('1', 10, y(1) + 3);
  ctx.fillText('0', 10, y(0) + 3);
  for (let i = 0; i <= n; i++) {
    const color = CURVE_COLORS[i % CURVE_COLORS.length];
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (let s = 0; s <= SAMPLES; s++) {
      const u = s / SAMPLES;
      const px = x(u),
        py = y(f(i, u));
      if (s) ctx.lineTo(px, py);
      else ctx.moveTo(px, py);
    }
    ctx.stroke();
    if (n <= MAX_LABELLED) {
      // the label where the curve is highest (Bernstein: at t = i / n), kept inside the plot
      const u = name === 'b' ? (n ? i / n : 0.5) : Math.min(0.95, Math.max(0.05, (i - 0.5) / n));
      ctx.fillStyle = color;
      const lx = Math.min(x(1) - 24, Math.max(x(0) + 1, x(u) - 10));
      ctx.fillText(`${name}${i},${n}`, lx, Math.max(PAD.t - 2, y(f(i, u)) - 4));
    }
  }
  ctx.strokeStyle = '#b3261e';
  ctx.setLineDash([4, 3]);
  ctx.beginPath();
  ctx.moveTo(x(t), y(0));
  ctx.lineTo(x(t), y(1));
  ctx.stroke();
  ctx.setLineDash([]);
  for (let i = 0; i <= n; i++) {
    ctx.fillStyle = CURVE_COLORS[i % CURVE_COLORS.length];
    ctx.beginPath();
    ctx.arc(x(t), y(f(i, t)), 2.5, 0, Math.PI * 2);
    ctx.fill();
  }
}
