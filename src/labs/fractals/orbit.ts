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
import { stepThrough } from '../../app/step-through.ts';
import { stepLink } from '../../app/step-link.ts';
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

export function orbitSteps(kit: Kit<typeof schema>, panels: Record<FractalKind, FractalPanel>): OrbitSteps {
  const p = kit.p;
  let cur: Traced | null = null;
  let hover: { kind: FractalKind; x: number; y: number; key: string } | null = null; // key: the view it was on
  let written = p.orbit; // what we wrote into the link: anything else came from a link
  // past float64 the exact orbit is computed in a worker (BigInt, long at great depth): the one asked for
  let pending: { kind: FractalKind; x0: number; y0: number; key: string } | null = null;
  let refWorker: ReferenceWorker | null = null;
  let linkStep: number | null = null; // a link's ostep, for the orbit of its orbit= once that is traced
  kit.onCleanup(() => refWorker?.dispose());

  const viewKey = (kind: FractalKind) => {
    const v = panels[kind].current;
    return JSON.stringify({ ...v, cRe: kind === 'julia' ? v.cRe : 0, cIm: kind === 'julia' ? v.cIm : 0, d: panels[kind].exact });
  };
  const imageK = (kind: FractalKind, x: number, y: number): number | null => {
    const counts = panels[kind].doneCounts,
      v = panels[kind].current;
    return counts && x < v.width && y < v.height ? counts[storageIndex(v, x, y)] : null;
  };

  const hint = h('p', { id: 'orbit-hint', class: 'orbit-hint muted' });
  const point = h('p', { id: 'orbit-point', class: 'orbit-point' });
  const now = h('p', { id: 'orbit-now', class: 'orbit-now mono' });
  const verdict = h('p', { id: 'orbit-verdict', class: 'orbit-verdict' });
  const note = h('p', { id: 'orbit-note', class: 'orbit-note muted' });
  const table = orbitTable();

  const st = stepThrough(kit, {
    id: 'orbit-step',
    label: 'step through the orbit',
    unit: 'step',
    allText: 'whole orbit',
    titles: { next: 'next z (z_0 first)', prev: 'previous z', all: 'leave the walk: the whole orbit and k' },
    idleText: 'the whole orbit',
    count: () => cur?.t.n ?? 0,
    show: (i) => {
      const s = cur ? (i < 0 ? `The whole orbit: ${verdictText(cur.t)}.` : stepSentence(cur.t, i)) : '';
      now.textContent = cur && i >= 0 ? s : '';
      now.dataset.outside = String(!!cur && i >= 0 && i === cur.t.n - 1 && cur.t.escaped);
      showTable(i);
      if (cur) panels[cur.t.kind].refreshOverlay();
      link.moved(cur ? i : -1);
      return { sentence: s };
    },
  });
  const link = stepLink(kit, 'ostep', () => st.playing); // the link's `ostep`: a shared link reopens the walk there
  /** The link's step, now that its orbit is on the page (clamped to the orbit's last z). */
  const takeLinkStep = () => {
    if (linkStep === null || !cur) return;
    const s = linkStep;
    linkStep = null;
    if (s !== st.index) st.set(s);
  };

  const el = h(
    'section',
    { class: 'panel fractal-orbit', id: 'fractal-orbit' },
    h('h2', { text: 'Step through the escape procedure (8.3) for one pixel' }),
    hint,
    point,
    st.el,
    now,
    verdict,
    note,
    table.el,
  );

  const idleHint = () =>
    'Hover a view: a ring marks the pixel a click traces (on the Mandelbrot view the click also picks it as Julia’s c). Keyboard: Tab to a view and press Enter to trace its centre.';
  const showHint = () => {
    if (!hover) return void (hint.textContent = idleHint());
    const k = imageK(hover.kind, hover.x, hover.y);
    hint.textContent = `Under the cursor: ${NAMES[hover.kind]} pixel (${hover.x}, ${hover.y})${k === null ? '' : `, k = ${k} in the image`}. Click to trace it.`;
  };

  const showTable = (i: number) => {
    if (!cur) return table.clear();
    table.show(cur.t, i < 0 ? cur.t.n - 1 : i, i >= 0);
  };

  const describe = () => {
    const d = cur ? describeTrace(cur.t, panels[cur.t.kind].current, cur.imageK) : null;
    point.textContent = d?.point ?? 'No pixel traced yet.';
    verdict.textContent = d?.verdict ?? '';
    note.textContent = d?.note ?? '';
    if (cur) verdict.dataset.k = String(cur.t.k);
    else delete verdict.dataset.k;
    if (cur && cur.imageK !== null) verdict.dataset.imageK = String(cur.imageK);
    else delete verdict.dataset.imageK;
  };

  const setLink = (text: string) => {
    if (p.orbit === text) return;
    p.orbit = written = text;
    kit.changed({ redraw: false });
  };

  const doTrace = (kind: FractalKind, x0: number, y0: number) => {
    const panel = panels[kind];
    const v = panel.current;
    if (panel.state === 'invalid' || x0 < 0 || y0 < 0 || x0 >= v.width || y0 >= v.height) return false;
    const key = viewKey(kind);
    const deep = panel.exact;
    pending = null;
    if (!deep) show(kind, traceFloat(v, x0, y0), key);
    else {
      drop();
      const asked = (pending = { kind, x0, y0, key });
      point.textContent = `Computing the exact orbit of ${NAMES[kind]} pixel (${x0}, ${y0}) past float64…`;
      refWorker ??= referenceWorker();
      refWorker.compute(pixelView(deep, x0, y0), (ref) => {
        if (pending !== asked || viewKey(kind) !== key) return; // another pixel or view since
        pending = null;
        show(kind, traceFromReference(deep, x0, y0, ref), key);
      });
    }
    return true;
  };
  const show = (kind: FractalKind, t: OrbitTrace, key: string) => {
    const other = cur && cur.t.kind !== kind ? cur.t.kind : null;
    const panel = panels[kind];
    cur = { t, key, imageK: panel.state === 'done' ? imageK(kind, t.x0, t.y0) : null };
    st.reset();
    describe();
    if (other) panels[other].refreshOverlay();
    panel.refreshOverlay();
    takeLinkStep();
  };
  const drop = () => {
    const was = pending !== null || cur !== null;
    const kind = cur?.t.kind;
    pending = cur = null;
    if (!was) return;
    st.reset();
    describe();
    if (kind) panels[kind].refreshOverlay();
  };

  /** The fine pass has come in: the image's k at the traced pixel (and under the cursor). */
  const rendered = (kind: FractalKind) => {
    if (cur && cur.t.kind === kind && cur.imageK === null && panels[kind].doneCounts && viewKey(kind) === cur.key) {
      cur.imageK = imageK(kind, cur.t.x0, cur.t.y0);
      describe();
    }
    if (hover?.kind === kind) showHint();
  };
  const overlay = (kind: FractalKind) => (o: CanvasRenderingContext2D) => {
    const panel = panels[kind];
    if (cur && cur.t.kind === kind) {
      const i = st.index;
      drawOrbit(o, panel.cv, panel.current, { trace: cur.t, upto: i < 0 ? cur.t.n - 1 : i, current: i >= 0 });
    }
    if (hover && hover.kind === kind && !(cur && cur.t.kind === kind && cur.t.x0 === hover.x && cur.t.y0 === hover.y))
      drawHover(o, panel.cv, hover.x, hover.y);
  };

  describe();
  showHint();
  return {
    el,
    attach() {
      for (const kind of ['mandelbrot', 'julia'] as const) {
        const panel = panels[kind];
        panel.cv.addOverlay(overlay(kind));
        const seen = new MutationObserver(() => panel.state === 'done' && rendered(kind));
        seen.observe(panel.element, { attributes: true, attributeFilter: ['data-state'] });
        kit.onCleanup(() => seen.disconnect());
        const c = panel.cv.canvas;
        c.addEventListener(
          'pointermove',
          (e) => {
            const q = panel.cv.toPixel(e);
            const next = q.inside && !e.buttons ? { kind, x: q.x, y: q.y, key: viewKey(kind) } : null;
            if (next?.x === hover?.x && next?.y === hover?.y && next?.kind === hover?.kind && next?.key === hover?.key) return;
            hover = next;
            showHint();
            panel.refreshOverlay();
          },
          { signal: kit.signal },
        );
        c.addEventListener(
          'pointerleave',
          () => {
            if (!hover) return;
            hover = null;
            showHint();
            panel.refreshOverlay();
          },
          { signal: kit.signal },
        );
      }
    },
    trace(kind, x0, y0) {
      linkStep = null; // a new pixel starts at the whole orbit
      if (doTrace(kind, x0, y0)) setLink(formatOrbitParam(kind, x0, y0));
    },
    sync() {
      if (hover && viewKey(hover.kind) !== hover.key) {
        // the view moved under a still mouse: no ring until it moves again
        const kind = hover.kind;
        hover = null;
        showHint();
        panels[kind].refreshOverlay();
      }
      const fromLink = p.orbit !== written;
      written = p.orbit;
      const wantStep = link.take(); // a link's step (at the start, Back / Forward)
      if (wantStep !== null) linkStep = wantStep;
      const want = parseOrbitParam(p.orbit);
      const traced = cur ? { kind: cur.t.kind, key: cur.key } : pending;
      if (traced && viewKey(traced.kind) !== traced.key && !fromLink) {
        drop(); // the traced panel's view (or c, eps, m) changed: its pixel is another point now
        setLink('');
        return;
      }
      if (!want) {
        if (p.orbit) setLink(''); // a link's bad orbit= is ignored
        linkStep = null;
        link.moved(-1); // no orbit, no step
        return drop();
      }
      const at = (q: { kind: FractalKind; x0: number; y0: number; key: string } | null) =>
        !!q && q.kind === want.kind && q.x0 === want.x0 && q.y0 === want.y0 && viewKey(want.kind) === q.key;
      const shown = at(cur && { ...cur.t, key: cur.key });
      if (shown) return takeLinkStep(); // the same orbit: only the step may have changed
      if (at(pending)) return; // on its way: show() takes the step
      if (!doTrace(want.kind, want.x0, want.y0)) {
        drop();
        setLink('');
      }
    },
  };
}
