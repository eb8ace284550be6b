// #/fractals' step-through (lab 8): the escape procedure of 8.3 for one pixel, z_0 … z_i
// one per step on the kit's control set (Step, Back, Play with a speed, the keys, a polite live
// region). Hovering a view rings the pixel a click would trace; a click traces it (on the
// Mandelbrot view the click also picks it as Julia's c, as any click there does), and so does Enter on a focused
// view, for its centre. The orbit is drawn on the panel's overlay (orbit-draw.ts) and listed in a
// table that keeps a window of rows (orbits run to m = 1e6). The traced pixel is in the link as
// orbit=m:x0,y0 (or j:…) and the walk's step as ostep (a reload or a shared link reopens the walk
// there, once its orbit is traced); a view change of its panel ends the trace. The data: src/fractal/orbit-trace.ts.
import type { FractalKind } from '../../fractal/index.ts';
import { storageIndex } from '../../fractal/index.ts';
import type { Kit } from '../../app/page-kit.ts';
import { stepThrough, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLink } from '../../app/step-link.ts';
import { h } from '../../ui/dom.ts';
import type { FractalPanel } from './panel.ts';
import { parseOrbitParam, formatOrbitParam, type schema } from './params.ts';
import { traceFloat, traceFromReference, pixelView, type OrbitTrace } from '../../fractal/orbit-trace.ts';
import { describeTrace, stepSentence, verdictText, NAMES } from './orbit-text.ts';
import { drawOrbit, drawHover } from './orbit-draw.ts';
import { orbitTable } from './orbit-table.ts';
import { referenceWorker, type ReferenceWorker } from './workers.ts';
import './orbit.css';

export interface OrbitSteps {
  readonly el: HTMLElement;
  /** Listens to the panels (after they are made). */
  attach(): void;
  /** Traces pixel (x0, y0) of a panel (a click, Enter). */
  trace(kind: FractalKind, x0: number, y0: number): void;
  /** After the page's drawing: follows a link's orbit=…, ends the trace when its view changed. */
  sync(): void;
}

interface Traced {
  t: OrbitTrace;
  /** The panel's view when traced. */
  key: string;
  /** The image's k at the pixel, once the panel has it. */
  imageK: number | null;
}

/** A pixel on a panel, with the panel's view (`key`) it was on. */
type At = { kind: FractalKind; key: string };

export function orbitSteps(kit: Kit<typeof schema>, panels: Record<FractalKind, FractalPanel>): OrbitSteps {
  return new OrbitWalk(kit, panels);
}

const IDLE_HINT =
  'Hover a view: a ring marks the pixel a click traces (on the Mandelbrot view the click also picks it as Julia’s c). Keyboard: Tab to a view and press Enter to trace its centre.';

class OrbitWalk implements OrbitSteps {
  readonly el: HTMLElement;
  private cur: Traced | null = null;
  private hover: (At & { x: number; y: number }) | null = null;
  private written: string; // what we wrote into the link: anything else came from a link
  // past float64 the exact orbit is computed in a worker (BigInt, long at great depth): the one asked for
  private pending: (At & { x0: number; y0: number }) | null = null;
  private refWorker: ReferenceWorker | null = null;
  private linkStep: number | null = null; // a link's ostep, for the orbit of its orbit= once that is traced
  private readonly hint = h('p', { id: 'orbit-hint', class: 'orbit-hint muted' });
  private readonly point = h('p', { id: 'orbit-point', class: 'orbit-point' });
  private readonly now = h('p', { id: 'orbit-now', class: 'orbit-now mono' });
  private readonly verdict = h('p', { id: 'orbit-verdict', class: 'orbit-verdict' });
  private readonly note = h('p', { id: 'orbit-note', class: 'orbit-note muted' });
  private readonly table = orbitTable();
  private readonly st: StepThrough;
  private readonly link: StepLink;
  private readonly kit: Kit<typeof schema>;
  private readonly panels: Record<FractalKind, FractalPanel>;

  constructor(kit: Kit<typeof schema>, panels: Record<FractalKind, FractalPanel>) {
    this.kit = kit;
    this.panels = panels;
    this.written = kit.p.orbit;
    kit.onCleanup(() => this.refWorker?.dispose());
    this.st = stepThrough(kit, {
      id: 'orbit-step',
      label: 'step through the orbit',
      unit: 'step',
      allText: 'whole orbit',
      titles: { next: 'next z (z_0 first)', prev: 'previous z', all: 'leave the walk: the whole orbit and k' },
      idleText: 'the whole orbit',
      count: () => this.cur?.t.n ?? 0,
      show: (i) => this.showStep(i),
    });
    this.link = stepLink(kit, 'ostep', () => this.st.playing); // the link's `ostep`: a shared link reopens the walk there
    const { hint, point, now, verdict, note, table } = this;
    const title = h('h2', { text: 'Step through the escape procedure (8.3) for one pixel' });
    this.el = h(
      'section',
      { class: 'panel fractal-orbit', id: 'fractal-orbit' },
      title,
      hint,
      point,
      this.st.el,
      now,
      verdict,
      note,
      table.el,
    );
    this.describe();
    this.showHint();
  }

  /** Step i of the walk (-1: the whole orbit): its sentence, the table's rows, the overlay and the link. */
  private showStep(i: number) {
    const cur = this.cur;
    const s = cur ? (i < 0 ? `The whole orbit: ${verdictText(cur.t)}.` : stepSentence(cur.t, i)) : '';
    this.now.textContent = cur && i >= 0 ? s : '';
    this.now.dataset.outside = String(!!cur && i >= 0 && i === cur.t.n - 1 && cur.t.escaped);
    if (!cur) this.table.clear();
    else this.table.show(cur.t, i < 0 ? cur.t.n - 1 : i, i >= 0);
    if (cur) this.panels[cur.t.kind].refreshOverlay();
    this.link.moved(cur ? i : -1);
    return { sentence: s };
  }

  /** The panel's view as a key: a trace or a hover belongs to the view it was made on. */
  private viewKey(kind: FractalKind) {
    const v = this.panels[kind].current;
    return JSON.stringify({ ...v, cRe: kind === 'julia' ? v.cRe : 0, cIm: kind === 'julia' ? v.cIm : 0, d: this.panels[kind].exact });
  }

  /** The image's k at pixel (x, y), once the panel has its counts. */
  private imageK(kind: FractalKind, x: number, y: number): number | null {
    const counts = this.panels[kind].doneCounts,
      v = this.panels[kind].current;
    return counts && x < v.width && y < v.height ? counts[storageIndex(v, x, y)] : null;
  }

  /** The link's step, now that its orbit is on the page (clamped to the orbit's last z). */
  private takeLinkStep() {
    if (this.linkStep === null || !this.cur) return;
    const s = this.linkStep;
    this.linkStep = null;
    if (s !== this.st.index) this.st.set(s);
  }

  /** The hint line: what a click would trace under the cursor, or how to trace. */
  private showHint() {
    const hover = this.hover;
    if (!hover) return void (this.hint.textContent = IDLE_HINT);
    const k = this.imageK(hover.kind, hover.x, hover.y);
    this.hint.textContent = `Under the cursor: ${NAMES[hover.kind]} pixel (${hover.x}, ${hover.y})${k === null ? '' : `, k = ${k} in the image`}. Click to trace it.`;
  }

  /** The traced point, its verdict and note (and their k as data for the tests). */
  private describe() {
    const { cur, verdict } = this;
    const d = cur ? describeTrace(cur.t, this.panels[cur.t.kind].current, cur.imageK) : null;
    this.point.textContent = d?.point ?? 'No pixel traced yet.';
    verdict.textContent = d?.verdict ?? '';
    this.note.textContent = d?.note ?? '';
    if (cur) verdict.dataset.k = String(cur.t.k);
    else delete verdict.dataset.k;
    if (cur && cur.imageK !== null) verdict.dataset.imageK = String(cur.imageK);
    else delete verdict.dataset.imageK;
  }

  /** Writes orbit= into the link (no redraw). */
  private setLink(text: string) {
    if (this.kit.p.orbit === text) return;
    this.kit.p.orbit = this.written = text;
    this.kit.changed({ redraw: false });
  }

  /** Traces pixel (x0, y0): at once in float64, or in the worker past it; false when the pixel is not on the panel. */
  private doTrace(kind: FractalKind, x0: number, y0: number) {
    const panel = this.panels[kind];
    const v = panel.current;
    if (panel.state === 'invalid' || x0 < 0 || y0 < 0 || x0 >= v.width || y0 >= v.height) return false;
    const key = this.viewKey(kind);
    const deep = panel.exact;
    this.pending = null;
    if (!deep) this.showTrace(kind, traceFloat(v, x0, y0), key);
    else {
      this.drop();
      const asked = (this.pending = { kind, x0, y0, key });
      this.point.textContent = `Computing the exact orbit of ${NAMES[kind]} pixel (${x0}, ${y0}) past float64…`;
      this.refWorker ??= referenceWorker();
      this.refWorker.compute(pixelView(deep, x0, y0), (ref) => {
        if (this.pending !== asked || this.viewKey(kind) !== key) return; // another pixel or view since
        this.pending = null;
        this.showTrace(kind, traceFromReference(deep, x0, y0, ref), key);
      });
    }
    return true;
  }

  /** A computed trace becomes the walk's orbit. */
  private showTrace(kind: FractalKind, t: OrbitTrace, key: string) {
    const other = this.cur && this.cur.t.kind !== kind ? this.cur.t.kind : null;
    const panel = this.panels[kind];
    this.cur = { t, key, imageK: panel.state === 'done' ? this.imageK(kind, t.x0, t.y0) : null };
    this.st.reset();
    this.describe();
    if (other) this.panels[other].refreshOverlay();
    panel.refreshOverlay();
    this.takeLinkStep();
  }

  /** Ends the trace (and forgets the one asked of the worker). */
  private drop() {
    const was = this.pending !== null || this.cur !== null;
    const kind = this.cur?.t.kind;
    this.pending = this.cur = null;
    if (!was) return;
    this.st.reset();
    this.describe();
    if (kind) this.panels[kind].refreshOverlay();
  }

  /** The fine pass has come in: the image's k at the traced pixel (and under the cursor). */
  private rendered(kind: FractalKind) {
    const cur = this.cur;
    if (cur && cur.t.kind === kind && cur.imageK === null && this.panels[kind].doneCounts && this.viewKey(kind) === cur.key) {
      cur.imageK = this.imageK(kind, cur.t.x0, cur.t.y0);
      this.describe();
    }
    if (this.hover?.kind === kind) this.showHint();
  }

  /** The panel's overlay: the orbit up to the step, and the ring under the cursor. */
  private overlay(kind: FractalKind) {
    return (o: CanvasRenderingContext2D) => {
      const { cur, hover } = this;
      const panel = this.panels[kind];
      if (cur && cur.t.kind === kind) {
        const i = this.st.index;
        drawOrbit(o, panel.cv, panel.current, { trace: cur.t, upto: i < 0 ? cur.t.n - 1 : i, current: i >= 0 });
      }
      if (hover && hover.kind === kind && !(cur && cur.t.kind === kind && cur.t.x0 === hover.x && cur.t.y0 === hover.y))
        drawHover(o, panel.cv, hover.x, hover.y);
    };
  }

  /** Sets the pixel under the cursor (null: none) and redraws the hint and ring when it changed. */
  private hoverAt(kind: FractalKind, next: OrbitWalk['hover']) {
    const hover = this.hover;
    if (next?.x === hover?.x && next?.y === hover?.y && next?.kind === hover?.kind && next?.key === hover?.key) return;
    this.hover = next;
    this.showHint();
    this.panels[kind].refreshOverlay();
  }

  attach() {
    for (const kind of ['mandelbrot', 'julia'] as const) {
      const panel = this.panels[kind];
      panel.cv.addOverlay(this.overlay(kind));
      const seen = new MutationObserver(() => panel.state === 'done' && this.rendered(kind));
      seen.observe(panel.element, { attributes: true, attributeFilter: ['data-state'] });
      this.kit.onCleanup(() => seen.disconnect());
      const c = panel.cv.canvas;
      const move = (e: PointerEvent) => {
        const q = panel.cv.toPixel(e);
        this.hoverAt(kind, q.inside && !e.buttons ? { kind, x: q.x, y: q.y, key: this.viewKey(kind) } : null);
      };
      c.addEventListener('pointermove', move, { signal: this.kit.signal });
      c.addEventListener('pointerleave', () => this.hover && this.hoverAt(kind, null), { signal: this.kit.signal });
    }
  }

  trace(kind: FractalKind, x0: number, y0: number) {
    this.linkStep = null; // a new pixel starts at the whole orbit
    if (this.doTrace(kind, x0, y0)) this.setLink(formatOrbitParam(kind, x0, y0));
  }

  sync() {
    const p = this.kit.p;
    const hover = this.hover;
    if (hover && this.viewKey(hover.kind) !== hover.key) this.hoverAt(hover.kind, null); // the view moved under a still mouse: no ring until it moves again
    const fromLink = p.orbit !== this.written;
    this.written = p.orbit;
    const wantStep = this.link.take(); // a link's step (at the start, Back / Forward)
    if (wantStep !== null) this.linkStep = wantStep;
    const want = parseOrbitParam(p.orbit);
    const traced = this.cur ? { kind: this.cur.t.kind, key: this.cur.key } : this.pending;
    if (traced && this.viewKey(traced.kind) !== traced.key && !fromLink) {
      this.drop(); // the traced panel's view (or c, eps, m) changed: its pixel is another point now
      this.setLink('');
      return;
    }
    if (!want) {
      if (p.orbit) this.setLink(''); // a link's bad orbit= is ignored
      this.linkStep = null;
      this.link.moved(-1); // no orbit, no step
      return this.drop();
    }
    const at = (q: (At & { x0: number; y0: number }) | null) =>
      !!q && q.kind === want.kind && q.x0 === want.x0 && q.y0 === want.y0 && this.viewKey(want.kind) === q.key;
    if (at(this.cur && { ...this.cur.t, key: this.cur.key })) return this.takeLinkStep(); // the same orbit: only the step may have changed
    if (at(this.pending)) return; // on its way: showTrace() takes the step
    if (!this.doTrace(want.kind, want.x0, want.y0)) {
      this.drop();
      this.setLink('');
    }
  }
}
