// Lab 6's step-through: de Casteljau's construction at its own t (the link's `ct`, 0.5 by default:
// at t = 0 or 1 every level collapses onto an end point; the flight's t moves only the camera), one
// level per step. Level 0 (read "step 1 of n + 1") is the control polygon r_0 … r_n = r⁰, level j
// the n + 1 − j points r^j_k = (1 − t)·r^(j−1)_k + t·r^(j−1)_k+1 (src/geometry/casteljau.ts), the
// last level the one point rⁿ_0 = p(t); the link's `level` is j. Every level so far is drawn on both
// editor views; moving the walk's t moves the construction with it. Beside it the weight functions'
// plot (weights-plot.ts) at the same t, always shown.
import { casteljauLevels, type Point3 } from '../../geometry/casteljau.ts';
import { formatNumber } from '../../math/common.ts';
import { h } from '../../ui/dom.ts';
import { stepThrough, type StepThrough } from '../../app/step-through.ts';
import { stepLink } from '../../app/step-link.ts';
import type { EditorView } from './editor-view.ts';
import { weightsPlot } from './weights-plot.ts';
import type { BezierKit } from './params.ts';
import './steps.css';

/** Level j's name as the assignment's r_i with the level as a superscript: r⁰ (the control polygon), r¹, …, r¹². */
const r = (j: number): string => `r${[...String(j)].map((d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]).join('')}`;

/** The colours of levels 1, 2, … (cycled); level 0 is the control polygon as the views draw it. */
const LEVEL_COLORS = ['#e07000', '#1b8f3a', '#8a3cc8', '#c0306a', '#00879a', '#7a6a00'];

export interface BezierSteps {
  st: StepThrough;
  element: HTMLElement;
  /** After each frame: the construction at the current t on the views, the plot, the controls. */
  draw(): void;
}

export function bezierSteps(kit: BezierKit, views: EditorView[]): BezierSteps {
  const p = kit.p;
  const now = h('p', { id: 'casteljau-now', class: 'mono casteljau-now' });
  const plot = weightsPlot();
  let levels: Point3[][] = [];
  let seen = '';
  const compute = () => (levels = p.pts.length ? casteljauLevels(p.pts, p.ct) : []);
  // A link that walks (level ≥ 0) with a t but no ct walked at the flight's t: it keeps that t, so
  // it reopens the same construction.
  const oldLinkT = () => {
    const q = new URLSearchParams(location.hash.split('?')[1] ?? '');
    if (q.has('ct') || !q.has('t') || p.level < 0 || p.ct === p.t) return;
    p.ct = p.t;
    kit.refresh(true);
    kit.changed({ redraw: false });
  };
  oldLinkT();
  kit.onLink(oldLinkT);
  const { field: tField, slider: tSlider } = tControls(kit);
  const st = stepThrough(kit, {
    id: 'casteljau-step',
    label: 'de Casteljau at t',
    extra: [h('span', { class: 'casteljau-t' }, tField.el, tSlider)],
    titles: { prev: 'previous level', next: 'next level (starts at the control polygon)', all: 'the curve only (leave the walk)' },
    count: () => p.pts.length,
    show: (i) => {
      compute();
      paint(i);
      link.moved(i);
      return { sentence: sentence(i) };
    },
  });
  const link = stepLink(kit, 'level', () => st.playing); // the link's `level`: a shared link reopens the walk there
  const sentence = (i: number) => levelSentence(levels, p.ct, i);
  function paint(i: number) {
    const shown = i < 0 ? null : levels.slice(0, i + 1);
    for (const v of views) {
      v.extraOverlay = shown ? (ctx, css) => drawLevels(ctx, shown, css) : null;
      v.view.drawOverlay();
    }
    now.textContent = i < 0 ? '' : sentence(i);
    now.hidden = i < 0;
    if (views[0]) views[0].view.canvas.dataset.level = i < 0 ? '' : String(i);
  }
  const element = h('div', { class: 'casteljau', id: 'casteljau' }, st.el, now, plot.element);
  return {
    st,
    element,
    draw() {
      const key = `${p.ct} ${JSON.stringify(p.pts)}`;
      tSlider.value = String(p.ct);
      plot.draw(Math.max(0, p.pts.length - 1), p.ct);
      const wanted = link.take(); // a link's level (at the start, Back / Forward), clamped to the degree
      if (key === seen && wanted === null) return; // the views drew again: their overlay callback still draws the levels
      seen = key;
      compute();
      if (wanted !== null && wanted !== st.index) return st.set(wanted);
      const i = Math.min(st.index, levels.length - 1);
      st.sync(i);
      paint(i);
      link.moved(i); // fewer points: the last level
    },
  };
}

/** The construction's t: a number field and a slider, both bound to p.ct. */
function tControls(kit: BezierKit): { field: ReturnType<BezierKit['number']>; slider: HTMLInputElement } {
  const p = kit.p;
  const field = kit.number('ct', 't', { min: 0, max: 1, step: 0.05, id: 'casteljau-t', width: '4.5em' });
  field.input.title = 'the t of the construction (0 … 1); the flight’s t is under the camera view';
  const slider = h('input', {
    type: 'range',
    min: 0,
    max: 1,
    step: 0.01,
    value: String(p.ct),
    id: 'casteljau-t-slider',
    'aria-label': 't of the construction',
    style: 'width:8em;vertical-align:middle',
  });
  slider.addEventListener('input', () => {
    p.ct = Number(slider.value);
    kit.refresh();
    kit.changed();
  });
  kit.onRefresh(() => (slider.value = String(p.ct)));
  return { field, slider };
}

const fmt = (q: readonly number[]) => `(${q.map((x) => formatNumber(x, 4)).join(', ')})`;

/** What level i of the construction at t = ct is (the live region's and the readout's sentence). */
function levelSentence(levels: Point3[][], ct: number, i: number): string {
  if (i < 0 || !levels.length) return 'not stepping: the curve only';
  const n = levels.length - 1,
    head = `Step ${i + 1} of ${n + 1} at t = ${formatNumber(ct, 4)}: ${r(i)}`;
  if (i === 0) return `${head}, the control polygon r_0 … r_${n}, ${n + 1} points.`;
  const pts = levels[i];
  if (i === n) return `${head}, one point: the curve's point p(t) = ${fmt(pts[0])}.`;
  return `${head}, ${pts.length} points ${r(i)}_k = (1 − t)·${r(i - 1)}_k + t·${r(i - 1)}_k+1: ${pts.map(fmt).join(' ')}.`;
}

/** Levels 1 … of the construction: each a polyline with its points; the last level's one point large. */
function drawLevels(ctx: CanvasRenderingContext2D, levels: readonly Point3[][], css: (p: ArrayLike<number>) => [number, number]): void {
  ctx.save();
  for (let j = 1; j < levels.length; j++) {
    const color = LEVEL_COLORS[(j - 1) % LEVEL_COLORS.length];
    const pts = levels[j].map((q) => css(q));
    const final = levels[j].length === 1;
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    pts.forEach(([x, y], k) => (k ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.stroke();
    for (const [x, y] of pts) {
      ctx.beginPath();
      ctx.arc(x, y, final ? 6 : 3.5, 0, Math.PI * 2);
      ctx.fill();
      if (final) {
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 2;
        ctx.stroke();
      }
    }
  }
  ctx.restore();
}
