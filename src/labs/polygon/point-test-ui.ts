// #/polygon's second walk on the kit's step-through control set: the point test (3.3) edge by edge
// (the words are in point-test.ts). Step i stands on edge b_i of the edge table (the link's
// `tstep`): the edges tested so far are drawn on the canvas in their sign's colour, the current
// one thick with its line dashed and an arrow to its outer side (> 0); a table lists a, b, c and
// a·x + b·y + c at V for each, coloured by its sign; the last step gives the verdict. Only one of
// the page's two walks runs at a time: starting this one leaves the scanline walk, and a scanline
// walk started meanwhile leaves this one.
import type { CanvasView } from '../../ui/canvas-view.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear } from '../../ui/dom.ts';
import { stepThrough, type StepThrough } from '../../app/step-through.ts';
import type { PolyKit } from './params.ts';
import type { PolygonAnalysis as Analysis } from '../../raster/polygon.ts';
import { analysis } from './model.ts';
import { edgeTerms, walkVerdict, type Sign } from '../../raster/polygon-trace.ts';
import { legend, sideWords, stepSentence, verdictSentence, whyNoWalk } from './point-test.ts';

export interface PointTestWalk {
  readonly el: HTMLElement;
  readonly st: StepThrough;
  /** Before the page's drawing: one walk at a time (a scanline walk started since the last drawing wins), tstep within the edges. */
  resolve(): void;
  /** After the page's drawing: the controls, the table and the verdict show the link's tstep. */
  show(): void;
}

/** The colours of the signs, the same on the canvas and in the table (polygon.css). */
const SIGN_COLOURS: Record<Sign, string> = { [-1]: '#1b7f3b', 0: '#d67800', 1: '#b3261e' };
const signClass = (s: Sign) => (s < 0 ? 'sign-neg' : s > 0 ? 'sign-pos' : 'sign-zero');
const PAD = 'padding:2px 5px';

/** The walk; `leaveOther` pauses the scanline walk when this one starts. */
export function pointTestWalk(kit: PolyKit, view: CanvasView, leaveOther: () => void): PointTestWalk {
  const p = kit.p;
  let seenStep = -1; // the scanline walk's step at the last drawing (a link with both: the scanline walk)
  const walkable = () => {
    const a = analysis(p);
    return a && !whyNoWalk(a) ? a : null;
  };
  const count = () => walkable()?.edges.length ?? 0;
  const verdictLine = () => {
    const a = walkable();
    return a ? `Left the point test. ${verdictSentence(a, p.tx, p.ty)}` : 'Left the point test.';
  };
  kit.onLink(() => kit.notice('tstep', null)); // a new link is judged anew
  const why = h('span', { id: 'poly-test-step-why', class: 'muted', style: 'font-size:13px' });
  const st = stepThrough(kit, {
    id: 'poly-test-step',
    label: 'test V edge by edge (3.3)',
    unit: 'edge',
    allText: 'verdict',
    idleText: '',
    titles: { prev: 'previous edge', next: 'next edge (starts at b0)', all: 'leave the walk: the verdict' },
    count,
    show: (i) => {
      const a = walkable();
      kit.notice('tstep', null);
      if (i < 0 || !a) {
        if (p.tstep !== -1) {
          p.tstep = -1;
          kit.changed();
        }
        return { sentence: verdictLine() };
      }
      if (p.step >= 0 && p.step !== seenStep) {
        st.pause(); // the scanline walk was started since the last drawing: it wins
        return { sentence: '' };
      }
      leaveOther();
      p.step = -1;
      p.tstep = i;
      kit.changed({ live: st.playing }); // Play's steps are saved at the kit's live rate
      return { sentence: stepSentence(a, p.tx, p.ty, i) };
    },
    extra: [why],
  });

  const note = h('p', { id: 'poly-test-step-note', class: 'poly-test-note' });
  const table = h('table', { class: 'data poly-test-table', id: 'poly-test-step-table' });
  const verdict = h('p', { id: 'poly-test-step-verdict', class: 'poly-test-verdict' });
  const body = h(
    'div',
    { class: 'poly-test-body', hidden: true },
    note,
    h('div', { class: 'poly-test-scroll', tabindex: 0, role: 'region', 'aria-label': 'the point test’s table' }, table),
    verdict,
  );
  const el = h('div', { id: 'poly-test-steps', class: 'poly-test-steps' }, st.el, body);

  view.addOverlay((o, v) => {
    const a = walkable();
    const i = p.tstep;
    if (a && i >= 0 && i < a.edges.length) drawEdges(o, v, a, p, i);
  });

  return {
    el,
    st,
    resolve() {
      resolveWalks(kit, seenStep, count);
      seenStep = p.step;
    },
    show() {
      const n = count();
      st.sync(p.tstep, () => {
        const a = walkable(); // a link's edge (a reload into the walk) is read too
        return a ? stepSentence(a, p.tx, p.ty, p.tstep) : '';
      });
      const a = analysis(p);
      why.textContent = n === 0 ? (a ? whyNoWalk(a) : whyNoWalk(null)) : p.tstep < 0 ? `${n} edges; ▶ starts at b0` : '';
      body.hidden = p.tstep < 0;
      if (p.tstep >= 0) showTable({ table, verdict, note }, walkable()!, p, p.tstep);
    },
  };
}

/** One walk at a time (a scanline walk started since the last drawing wins), and the link's tstep within the edges. */
function resolveWalks(kit: PolyKit, seenStep: number, count: () => number): void {
  const p = kit.p;
  if (p.step >= 0 && p.tstep >= 0) {
    if (p.step !== seenStep) p.tstep = -1;
    else p.step = -1;
    kit.changed({ redraw: false }); // the link keeps the walk that won
  }
  const n = count();
  if (p.tstep >= n) {
    // only a link can put it there (an edit of the polygon leaves the walk)
    const why = n ? `past the last edge, b${n - 1}` : 'but this polygon has no point test to walk';
    kit.notice('tstep', `The link's tstep = ${p.tstep} is ${why}: the point test is not walked.`, 'warn');
    p.tstep = -1;
    kit.changed({ redraw: false });
  }
}

/** The edge table up to edge i, the verdict at the last edge, and the legend. */
function showTable(
  parts: { table: HTMLElement; verdict: HTMLElement; note: HTMLElement },
  a: Analysis,
  p: { tx: number; ty: number },
  i: number,
): void {
  const { table, verdict, note } = parts;
  clear(table);
  table.append(
    h(
      'tr',
      {},
      ...['edge', 'V_i → V_i+1', 'a', 'b', 'c', `a·x + b·y + c at V = (${p.tx}, ${p.ty})`, 'side'].map((s) =>
        h('th', { text: s, style: PAD }),
      ),
    ),
  );
  const n = a.vertices.length;
  // every edge has its row from the first step on (the canvas below does not move while stepping); the edges not reached yet have no value
  for (const t of edgeTerms(a, p.tx, p.ty)) {
    const done = t.edge <= i;
    const row = h(
      'tr',
      done ? { 'data-edge': t.edge, 'data-sign': t.sign } : { 'data-edge': t.edge, class: 'pending' },
      h('td', { class: 'label', text: `b${t.edge}`, style: PAD }),
      h('td', { text: `V${t.edge} → V${(t.edge + 1) % n}`, style: PAD }),
      ...[t.a, t.b, t.c].map((v) => h('td', { class: 'coef', text: formatNumber(v), style: PAD })),
      h('td', { class: done ? `value ${signClass(t.sign)}` : 'value', text: done ? formatNumber(t.value) : '', style: PAD }),
      h('td', { class: done ? signClass(t.sign) : '', text: done ? sideWords(t.sign, a.convex) : 'not yet', style: PAD }),
    );
    if (t.edge === i) {
      row.classList.add('current');
      row.setAttribute('aria-current', 'step');
    }
    table.append(row);
  }
  const last = i === n - 1;
  verdict.hidden = !last;
  verdict.textContent = last ? verdictSentence(a, p.tx, p.ty) : '';
  verdict.dataset.verdict = last ? walkVerdict(a, p.tx, p.ty) : '';
  note.textContent = legend(a);
}

/** On the canvas: the edges tested before edge i in their sign's colour, edge i thick with its line dashed and an arrow to its outer side. */
function drawEdges(o: CanvasRenderingContext2D, v: CanvasView, a: Analysis, p: { tx: number; ty: number }, i: number): void {
  const ts = edgeTerms(a, p.tx, p.ty);
  const css = (q: readonly number[]) => v.pixelCentre(q[0], q[1]);
  o.save();
  o.lineCap = 'round';
  for (let k = 0; k < i; k++) {
    o.strokeStyle = SIGN_COLOURS[ts[k].sign];
    o.lineWidth = 2.5;
    segment(o, css(ts[k].from), css(ts[k].to));
  }
  const t = ts[i];
  const [p0, p1] = [css(t.from), css(t.to)];
  const colour = SIGN_COLOURS[t.sign];
  o.strokeStyle = colour;
  o.globalAlpha = 0.6;
  o.lineWidth = 1;
  o.setLineDash([6, 5]); // the edge's line a·x + b·y + c = 0, across the canvas
  const far = (2 * (v.framebuffer.width + v.framebuffer.height) * v.zoom) / Math.max(1e-9, Math.hypot(p1[0] - p0[0], p1[1] - p0[1]));
  segment(o, lerp(p0, p1, -far), lerp(p0, p1, 1 + far));
  o.setLineDash([]);
  o.globalAlpha = 1;
  o.lineWidth = 5;
  segment(o, p0, p1);
  // the arrow along (a, b): the side where a·x + b·y + c > 0 (y up in the window, down on screen)
  const len = Math.hypot(t.a, t.b) || 1;
  const [dx, dy] = [t.a / len, -t.b / len];
  const m = lerp(p0, p1, 0.5),
    tip: [number, number] = [m[0] + 22 * dx, m[1] + 22 * dy];
  o.strokeStyle = o.fillStyle = '#444';
  o.lineWidth = 1.5;
  segment(o, m, tip);
  o.beginPath();
  o.moveTo(tip[0], tip[1]);
  o.lineTo(tip[0] - 7 * dx - 4 * dy, tip[1] - 7 * dy + 4 * dx);
  o.lineTo(tip[0] - 7 * dx + 4 * dy, tip[1] - 7 * dy - 4 * dx);
  o.closePath();
  o.fill();
  o.font = '12px system-ui, sans-serif';
  label(o, '> 0', tip[0] + 12 * dx, tip[1] + 12 * dy, '#444');
  o.font = 'bold 12px system-ui, sans-serif';
  label(o, `b${i}`, m[0] - 16 * dx, m[1] - 16 * dy, colour);
  o.restore();
}

function lerp(a: readonly number[], b: readonly number[], t: number): [number, number] {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
}

/** Text centred at (x, y) on a white backing, readable over the fill. */
function label(o: CanvasRenderingContext2D, text: string, x: number, y: number, colour: string): void {
  const w = o.measureText(text).width;
  o.fillStyle = 'rgba(255,255,255,0.85)';
  o.fillRect(x - w / 2 - 2, y - 8, w + 4, 15);
  o.fillStyle = colour;
  o.fillText(text, x - w / 2, y + 4);
}

function segment(o: CanvasRenderingContext2D, a: readonly number[], b: readonly number[]): void {
  o.beginPath();
  o.moveTo(a[0], a[1]);
  o.lineTo(b[0], b[1]);
  o.stroke();
}
