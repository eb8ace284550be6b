// #/vectors' step-through on the kit's control set: how the page finds T's barycentric
// coordinates (1.3, 1.4 task 3), in the steps barycentric() takes (src/math/barycentric-trace.ts):
// the system [A B C | T], its determinant, the row replaced by t1 + t2 + t3 = 1 when [A B C] is
// singular, the inverse by Gauss–Jordan one pivot per step, t = inverse · T term by term, and the
// check with the page's verdict; at the last step the triangle view marks T's sub-triangles with
// their weights. The link's `bstep` keeps the step (-1: not walking). The same panel walks 1.4.2:
// elimination with partial pivoting column by column as solveLinearSystem() does it (src/math/
// solve-trace.ts), then the solution or why there is none; the link's `estep` keeps its step.
import { barycentricTrace, type BarycentricTrace } from '../../math/barycentric-trace.ts';
import { h, clear } from '../../ui/dom.ts';
import { stepThrough, towardsResult, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLinkKit } from '../../app/step-link.ts';
import { solveTrace } from '../../math/solve-trace.ts';
import { baryWalk, solveWalk, num, type MatView, type WalkStep } from './steps-text.ts';
import './steps.css';

export interface VectorsStepsKit extends StepLinkKit<'bstep'> {
  readonly p: { tri: number[]; bstep: number };
  draw(fn: () => void): void;
}

export interface BaryStepsPanel {
  readonly el: HTMLElement;
  readonly st: StepThrough;
  /** T's weights for the triangle view (at the walk's last step), else null. */
  weights(): [number, number, number] | null;
}

function matTable(m: MatView): HTMLElement {
  const t = h('table', { class: 'm' });
  m.rows.forEach((row, i) =>
    t.append(
      h(
        'tr',
        { class: i === m.hiRow ? 'hi-row' : '' },
        ...row.map((x, j) =>
          h('td', {
            class: [j === m.hiCol ? 'hi-col' : '', j === m.split ? 'bar' : ''].filter(Boolean).join(' '),
            'data-value': String(x),
            text: num(x),
          }),
        ),
      ),
    ),
  );
  return h('figure', { class: 'bary-step-mat' }, h('figcaption', { text: m.caption }), t);
}

/** Each walk's words, by the link parameter that keeps its step: the controls' id prefix, the controls' label, the heading. */
const WALKS = {
  bstep: { id: 'bary-step', label: 'barycentric walk', heading: 'Step through: how t is computed' },
  estep: { id: 'solve-step', label: 'elimination walk', heading: 'Step through: how the system is solved' },
} as const;

interface WalkSpec<K extends keyof typeof WALKS> {
  key: K;
  /** The page's numbers the walk reads (the steps are recomputed when they change). */
  input(): readonly number[];
  /** The steps for those numbers. */
  compute(input: readonly number[]): WalkStep[];
  /** Called after each step is shown (the triangle view's weights). */
  shown?: () => void;
}

/** A walk's panel on the kit's control set: a heading, the controls, and the step's matrices and lines. */
function walkPanel<K extends keyof typeof WALKS>(kit: StepLinkKit<K> & { draw(fn: () => void): void }, spec: WalkSpec<K>) {
  const { id, label, heading } = WALKS[spec.key];
  let steps: WalkStep[] = [],
    seen: string | null = null;
  const title = h('h3', { id: `${id}-title`, class: 'bary-step-title' });
  const mats = h('div', { id: `${id}-mats`, class: 'bary-step-mats' });
  const lines = h('ul', { id: `${id}-lines`, class: 'bary-step-lines mono' });
  const body = h('div', { class: 'bary-step-body', id: `${id}-body` }, title, mats, lines);
  const st = stepThrough(
    kit,
    towardsResult('result', {
      id,
      label,
      titles: { next: 'next step (starts at the system)' },
      count: () => steps.length,
      show: (i) => {
        paint(i);
        link.moved(i);
        spec.shown?.();
        return { sentence: i < 0 ? 'the result' : `Step ${i + 1} of ${steps.length}, ${steps[i].sentence}` };
      },
    }),
  );
  const link = stepLink(kit, spec.key, () => st.playing); // a shared link reopens the walk there
  const paint = (i: number) => {
    body.hidden = i < 0;
    body.dataset.step = i < 0 ? '' : steps[i].name;
    clear(mats);
    clear(lines);
    if (i < 0) return;
    const s = steps[i];
    title.textContent = `${i + 1}. ${s.title}`;
    for (const m of s.mats) mats.append(matTable(m));
    for (const l of s.lines) lines.append(h('li', { text: l }));
  };
  paint(-1);
  kit.draw(() => {
    const wanted = link.take(); // a link's step (at the start, Back / Forward), clamped to this walk's last step
    const input = spec.input();
    const key = input.join(',');
    if (key === seen && wanted === null) return;
    const changed = key !== seen;
    seen = key;
    if (changed) steps = spec.compute(input);
    if (wanted !== null && wanted >= 0) st.set(wanted);
    else if (changed || wanted !== null) st.reset(); // a new input (or a link without a step): leave the walk
  });
  const el = h(
    'div',
    { class: 'bary-steps', id: `${id}s`, role: 'region', 'aria-label': heading },
    h('h3', { class: 'bary-steps-head', text: heading }),
    st.el,
    body,
  );
  return { el, st, count: () => steps.length };
}

/** The barycentric walk's panel; `repaint` draws the triangle view again (its weights change at the last step). */
export function baryStepsPanel(kit: VectorsStepsKit, repaint: () => void): BaryStepsPanel {
  const p = kit.p;
  let tr: BarycentricTrace | null = null;
  const w = walkPanel(kit, {
    key: 'bstep',
    input: () => p.tri,
    compute: (tri) => {
      const P = [0, 1, 2, 3].map((i) => tri.slice(i * 3, i * 3 + 3));
      tr = barycentricTrace(P[0], P[1], P[2], P[3]);
      return tr ? baryWalk(tr, P) : [];
    },
    shown: repaint,
  });
  return {
    el: w.el,
    st: w.st,
    weights: () => (tr && w.st.index >= 0 && w.st.index === w.count() - 1 ? [tr.t[0], tr.t[1], tr.t[2]] : null),
  };
}

/** The walk through the three equations of 1.4.2 (the link's `estep`). */
export function solveStepsPanel(kit: StepLinkKit<'estep'> & { readonly p: { eq: number[] }; draw(fn: () => void): void }): {
  el: HTMLElement;
  st: StepThrough;
} {
  const p = kit.p;
  const w = walkPanel(kit, {
    key: 'estep',
    input: () => p.eq,
    compute: (k) =>
      solveWalk(
        solveTrace(
          [0, 1, 2].map((i) => [k[4 * i], k[4 * i + 1], k[4 * i + 2]]),
          [0, 1, 2].map((i) => k[4 * i + 3]),
        ),
      ),
  });
  return { el: w.el, st: w.st };
}
