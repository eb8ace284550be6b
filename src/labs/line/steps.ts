// #/line's step-through on the kit's control set: one step per pixel of the chosen
// procedure (integer Bresenham of 2.7 or the float procedure of 2.6.1, whichever the page draws):
// the current pixel, the two candidates for the next one with their distances d1 and d2 from the
// ideal line (2.4.1) marked on the canvas, the decision variable (d, or the float procedure's D)
// before and after the step, whether the minor coordinate stepped, and a table of the steps so far.
// Not drawn pixels are dimmed on the overlay while stepping.
import { bresenhamTrace, bresenhamFloatTrace, type LineStep, type LineTrace } from '../../raster/line-trace.ts';
import { formatNumber } from '../../math/common.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear } from '../../ui/dom.ts';
import { stepThrough, towardsResult, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLinkKit } from '../../app/step-link.ts';
import type { LineParams } from './picture.ts';
import './steps.css';

export interface LineStepsKit extends StepLinkKit<'step'> {
  readonly p: LineParams & { step: number };
  draw(fn: () => void): void;
  slot(name: 'walk'): HTMLElement;
}

function traceOf(p: LineParams): LineTrace {
  return (p.algo === 'float' ? bresenhamFloatTrace : bresenhamTrace)(p.x1, p.y1, p.x2, p.y2);
}

const num = (v: number | null, digits = 4) => (v === null ? '—' : formatNumber(v, digits));
const at = ([x, y]: readonly [number, number]) => `(${x}, ${y})`;

/** The decision in words: "d = 3 > 0, y steps". */
export function decision(s: LineStep, name: string, minor: string): string {
  if (s.d === null) return `the procedure has no ${name} (x2 = x1)`;
  const what = `${minor} ${s.stepped ? 'steps' : 'stays'}`;
  if (s.d !== 0) return `${name} = ${num(s.d)} ${s.d > 0 ? '>' : '<'} 0, ${what}`;
  return name === 'd' ? `d = 0, a tie: ${what} (the pixel on the left of the line)` : `${name} = 0, not > 0: ${what}`;
}

/** One step's sentence, what the live region reads. */
export function stepSentence(tr: LineTrace, i: number, name: string): string {
  const s = tr.steps[i],
    n = tr.steps.length;
  const minor = tr.major === 'x' ? 'y' : 'x';
  const head = `Pixel ${i + 1} of ${n}: ${at([s.x, s.y])}${i === n - 1 ? ', the last one' : ''}.`;
  if (s.d === null) return `${head} ${decision(s, name, minor)}.`;
  const next =
    i < n - 1
      ? ` Candidates ${at(s.straight)} at d1 = ${num(s.d1, 3)} and ${at(s.diagonal)} at d2 = ${num(s.d2, 3)}; next ${at(s.stepped ? s.diagonal : s.straight)}.`
      : '';
  return `${head} ${decision(s, name, minor)}; ${name} after = ${num(s.dAfter)}.${next}`;
}

export interface LineSteps {
  readonly el: HTMLElement;
  readonly st: StepThrough;
  /** Draws the walk on the canvas overlay (dimmed pixels not yet drawn, the current one, the candidates). */
  overlay(o: CanvasRenderingContext2D, v: CanvasView): void;
}

/** The step-through section, in the page's walk slot (above the canvas), and its overlay layer. */
export function lineSteps(kit: LineStepsKit, view: CanvasView): LineSteps {
  const p = kit.p;
  let tr = traceOf(p),
    key = '';
  const keyOf = () => `${p.x1},${p.y1},${p.x2},${p.y2},${p.algo}`;
  const dName = () => (p.algo === 'float' ? 'D' : 'd');
  const now = h('p', { id: 'line-step-now', class: 'line-step-now' });
  const table = stepTable();
  const st = stepThrough(
    kit,
    towardsResult('whole line', {
      id: 'line-step',
      label: 'step through',
      unit: 'pixel',
      titles: { prev: 'previous pixel', next: 'next pixel (starts at V1)' },
      count: () => tr.steps.length,
      show: (i) => {
        table.show(tr, i, dName());
        now.textContent =
          i < 0
            ? `${tr.steps.length} pixels; Step or Play walks them from V1 by ${p.algo === 'float' ? 'the float procedure of 2.6.1 (its D)' : 'integer Bresenham (2.7, its d)'}.`
            : stepSentence(tr, i, dName());
        view.drawOverlay();
        if (i >= 0) revealBelow(view, tr.steps[i], el);
        link.moved(i);
        return { sentence: i < 0 ? 'the whole line' : stepSentence(tr, i, dName()) };
      },
    }),
  );
  const link = stepLink(kit, 'step', () => st.playing); // the link's `step`: a shared link reopens the walk there
  const inner = h('div', {}, h('h2', { text: 'Step through', style: 'font-size:15px;margin:0 0 4px' }), st.el, now, table.box);
  const el = h('section', { class: 'panel line-steps', id: 'line-steps', 'aria-label': 'Step through the procedure' }, inner);
  wholePixelsHigh(el, inner, kit.signal);

  kit.draw(() => {
    const wanted = link.take(); // a link's step (at the start, Back / Forward), clamped to the line's last pixel
    if (keyOf() === key && wanted === null) return;
    if (keyOf() !== key) tr = traceOf(p);
    key = keyOf();
    if (wanted !== null && wanted >= 0) st.set(wanted);
    else st.reset(); // a new line (or a link without a step): leave the walk
  });

  const overlay = (o: CanvasRenderingContext2D, v: CanvasView) => drawWalk(o, v, p, tr, st.index);
  view.addOverlay(overlay);
  kit.slot('walk').append(el);
  return { el, st, overlay };
}

/** The panel a whole number of pixels high, so that the canvas below stays on whole pixels (crisp, and its screenshots one size). */
function wholePixelsHigh(el: HTMLElement, inner: HTMLElement, signal: AbortSignal): void {
  const whole = new ResizeObserver(() => {
    const cs = getComputedStyle(el);
    const pad = ['paddingTop', 'paddingBottom', 'borderTopWidth', 'borderBottomWidth'].reduce(
      (a, k) => a + parseFloat(cs[k as 'paddingTop']),
      0,
    );
    el.style.height = `${Math.ceil(inner.getBoundingClientRect().height + pad)}px`;
  });
  whole.observe(inner);
  signal.addEventListener('abort', () => whole.disconnect());
}

/** The table of the steps so far (hidden while not walking), the current row scrolled into its box. */
function stepTable(): { box: HTMLElement; show(tr: LineTrace, i: number, name: string): void } {
  const head = h('tr', {});
  const body = h('tbody', {});
  const table = h('table', { class: 'data line-step-table', id: 'line-step-table' }, h('thead', {}, head), body);
  const box = h('div', { class: 'line-step-box', tabindex: '0', role: 'region', 'aria-label': 'the steps so far' }, table);
  const show = (tr: LineTrace, i: number, name: string) => {
    const minor = tr.major === 'x' ? 'y' : 'x';
    clear(head);
    for (const t of ['k', 'pixel', `${name} before`, `${minor} stepped`, `${name} after`, 'd1', 'd2'])
      head.append(h('th', { text: t, scope: 'col' }));
    clear(body);
    box.style.display = i < 0 ? 'none' : '';
    let cur: HTMLElement | null = null;
    for (let k = 0; k <= i; k++) {
      const s = tr.steps[k],
        last = k === tr.steps.length - 1;
      const row = h(
        'tr',
        { class: k === i ? 'current' : '', 'aria-current': k === i ? 'step' : undefined },
        h('td', { text: String(k + 1) }),
        h('td', { text: at([s.x, s.y]) }),
        h('td', { class: 'num', text: num(s.d) }),
        h('td', { text: s.d === null ? '—' : s.stepped ? 'yes' : 'no' }),
        h('td', { class: 'num', text: num(s.dAfter) }),
        h('td', { class: 'num', text: last ? '—' : num(s.d1, 3) }),
        h('td', { class: 'num', text: last ? '—' : num(s.d2, 3) }),
      );
      body.append(row);
      if (k === i) cur = row;
    }
    if (cur) box.scrollTop = Math.max(0, cur.offsetTop - box.clientHeight + cur.offsetHeight + 4); // the current row in view
  };
  return { box, show };
}

/** Keeps the current pixel on screen at a high zoom, below the (sticky) panel `el`. */
function revealBelow(view: CanvasView, s: LineStep, el: HTMLElement): void {
  if (view.zoom < 4) return;
  view.reveal(s.x - 1, s.y - 1, s.x + 1, s.y + 1);
  const [, cy] = view.pixelCentre(s.x, s.y);
  const top = view.canvas.getBoundingClientRect().top + cy - view.zoom * 2;
  const below = el.getBoundingClientRect().bottom + 8;
  if (top < below) window.scrollBy(0, top - below);
}

/** The walk on the overlay at step i: the pixels not drawn yet dimmed, the current one, the two candidates and their distances. */
function drawWalk(o: CanvasRenderingContext2D, v: CanvasView, p: LineParams, tr: LineTrace, i: number): void {
  if (i < 0 || i >= tr.steps.length) return;
  const z = v.scale; // one pixel's side as shown
  const box = (x: number, y: number): [number, number, number, number] => {
    const [l, t] = v.toCss(x, y + 1);
    return [l, t, z, z];
  };
  o.fillStyle = 'rgba(255,255,255,0.72)'; // not drawn yet
  for (let k = i + 1; k < tr.steps.length; k++) o.fillRect(...box(tr.steps[k].x, tr.steps[k].y));
  const s = tr.steps[i];
  o.strokeStyle = '#e06a00';
  o.lineWidth = Math.max(2, z / 6);
  o.strokeRect(...box(s.x, s.y));
  if (i >= tr.steps.length - 1 || s.d1 === null || s.d2 === null) return;
  o.setLineDash([Math.max(2, z / 5), Math.max(2, z / 5)]);
  o.lineWidth = Math.max(1.5, z / 10);
  for (const [c, taken] of [
    [s.straight, !s.stepped],
    [s.diagonal, s.stepped],
  ] as const) {
    o.strokeStyle = taken ? '#0b6b3a' : '#7a4fc4';
    o.strokeRect(...box(c[0], c[1]));
  }
  o.setLineDash([]);
  if (z >= 4) drawDistances(o, v, tr.major, s, idealAt(p, tr.major, s.straight));
}

/** d1 and d2 from the ideal line's point to each candidate, labelled beside the candidate. */
function drawDistances(o: CanvasRenderingContext2D, v: CanvasView, major: 'x' | 'y', s: LineStep, [ix, iy]: [number, number]): void {
  const z = v.scale;
  const [px, py] = v.toCss(ix + 0.5, iy + 0.5);
  o.lineWidth = 2;
  o.font = `${Math.min(14, Math.max(11, z * 0.7))}px system-ui, sans-serif`;
  for (const [name, value, c] of [
    ['d1', s.d1, s.straight],
    ['d2', s.d2, s.diagonal],
  ] as const) {
    const [cx, cy] = v.pixelCentre(...c);
    o.strokeStyle = '#c01870';
    o.beginPath();
    o.moveTo(px, py);
    o.lineTo(cx, cy);
    o.stroke();
    // the label beside its candidate, away from the line: right of it (x major) or below it (y major)
    const text = `${name} = ${formatNumber(value ?? 0, 3)}`,
      w = o.measureText(text).width;
    const [tx, ty] = major === 'x' ? [cx + z * 0.6 + 3, cy + 4] : [cx - w / 2, cy + z * 0.6 + 12];
    o.fillStyle = 'rgba(255,255,255,0.85)';
    o.fillRect(tx - 2, ty - 11, w + 4, 14);
    o.fillStyle = '#c01870';
    o.fillText(text, tx, ty);
  }
  o.fillStyle = '#c01870';
  o.beginPath();
  o.arc(px, py, Math.max(2.5, z / 8), 0, Math.PI * 2);
  o.fill();
}

/** The ideal line's point at the candidates' major coordinate (pixel coordinates, centres at + 0.5). */
function idealAt(p: LineParams, major: 'x' | 'y', straight: readonly [number, number]): [number, number] {
  if (major === 'x') {
    const x = straight[0];
    return [x, p.x2 === p.x1 ? p.y1 : p.y1 + ((p.y2 - p.y1) * (x - p.x1)) / (p.x2 - p.x1)];
  }
  const y = straight[1];
  return [p.y2 === p.y1 ? p.x1 : p.x1 + ((p.x2 - p.x1) * (y - p.y1)) / (p.y2 - p.y1), y];
}
