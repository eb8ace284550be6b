// #/fractals' step-through (issue 15, lab 8): the escape procedure of 8.3 for one pixel, z_0 … z_i
// one per step on the kit's control set (Step, Back, Play with a speed, the keys, a polite live
// region). Hovering a view rings the pixel a click would trace; a click traces it (on the
// Mandelbrot view the click also picks it as Julia's c, as before), and so does Enter on a focused
// view, for its centre. The orbit is drawn on the panel's overlay (orbit-draw.ts) and listed in a
// table that keeps a window of rows (orbits run to m = 1e6). The traced pixel is in the link as
// orbit=m:x0,y0 (or j:…); a view change of its panel ends the trace. The data: orbit-trace.ts.
import type { FractalKind, FractalView } from '../../fractal/index.ts';
import { storageIndex } from '../../fractal/index.ts';
import type { Kit } from '../../app/page-kit.ts';
import { stepThrough } from '../../app/step-through.ts';
import { h } from '../../ui/dom.ts';
import type { FractalPanel } from './panel.ts';
import type { schema } from './params.ts';
import { traceFloat, traceDeep, stepSentence, verdictText, parseOrbitParam, formatOrbitParam, type OrbitTrace } from './orbit-trace.ts';
import { drawOrbit, drawHover, epsCircleWhere, toWindow, onView, DRAWN_POINTS } from './orbit-draw.ts';
import { orbitTable } from './orbit-table.ts';
import './orbit.css';

const NAMES: Record<FractalKind, string> = { mandelbrot: 'Mandelbrot', julia: 'Julia' };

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
      return { sentence: s };
    },
  });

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
    if (!cur) {
      point.textContent = 'No pixel traced yet.';
      verdict.textContent = note.textContent = '';
      delete verdict.dataset.k;
      delete verdict.dataset.imageK;
      return;
    }
    const t = cur.t;
    const where = t.exact
      ? `${t.kind === 'mandelbrot' ? 'c' : 'z_0'} = ${cut(t.exact.re)} + ${cut(t.exact.im)}i (exact, past float64)`
      : t.kind === 'mandelbrot'
        ? `c = u0 + i·v0 = ${t.c[0]} + ${t.c[1]}i by formula (1), z_0 = 0`
        : `z_0 = u0 + i·v0 = ${t.z0[0]} + ${t.z0[1]}i by formula (1), c = ${t.c[0]} + ${t.c[1]}i`;
    point.textContent = `Traced: ${NAMES[t.kind]} pixel (${t.x0}, ${t.y0}): ${where}; eps = ${t.eps}, m = ${t.m}.`;
    const k = cur.imageK;
    verdict.dataset.k = String(t.k);
    if (k === null) delete verdict.dataset.imageK;
    else verdict.dataset.imageK = String(k);
    const image =
      k === null
        ? ' (the image is still rendering)'
        : k === t.k
          ? `; the image has the same k = ${k} at this pixel`
          : `; the image has k = ${k} here (perturbation)`;
    verdict.textContent = `Verdict: ${verdictText(t)}${image}.`;
    const v = panels[t.kind].current;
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
    note.textContent = notes.join(' ');
  };
  const cut = (s: string) => (s.length > 40 ? `${s.slice(0, 40)}…` : s);

  const setLink = (text: string) => {
    if (p.orbit === text) return;
    p.orbit = written = text;
    kit.changed({ redraw: false });
  };

  const doTrace = (kind: FractalKind, x0: number, y0: number) => {
    const panel = panels[kind];
    const v = panel.current;
    if (panel.state === 'invalid' || x0 < 0 || y0 < 0 || x0 >= v.width || y0 >= v.height) return false;
    const t = panel.exact ? traceDeep(panel.exact, x0, y0) : traceFloat(v, x0, y0);
    const other = cur && cur.t.kind !== kind ? cur.t.kind : null;
    cur = { t, key: viewKey(kind), imageK: panel.state === 'done' ? imageK(kind, x0, y0) : null };
    st.reset();
    describe();
    if (other) panels[other].refreshOverlay();
    panel.refreshOverlay();
    return true;
  };
  const drop = () => {
    if (!cur) return;
    const kind = cur.t.kind;
    cur = null;
    st.reset();
    describe();
    panels[kind].refreshOverlay();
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
      const want = parseOrbitParam(p.orbit);
      if (cur && viewKey(cur.t.kind) !== cur.key && !fromLink) {
        drop(); // the traced panel's view (or c, eps, m) changed: its pixel is another point now
        setLink('');
        return;
      }
      if (!want) {
        if (p.orbit) setLink(''); // a link's bad orbit= is ignored
        return drop();
      }
      const same = cur && cur.t.kind === want.kind && cur.t.x0 === want.x0 && cur.t.y0 === want.y0 && viewKey(want.kind) === cur.key;
      if (!same && !doTrace(want.kind, want.x0, want.y0)) {
        drop();
        setLink('');
      }
    },
  };
}

/** How many of the orbit's points lie outside the view (stops counting at DRAWN_POINTS·50 for speed). */
function countOutside(t: OrbitTrace, v: FractalView): number {
  let n = 0;
  const end = Math.min(t.n, DRAWN_POINTS * 50);
  for (let i = 0; i < end; i++) {
    const [fx, fy] = toWindow(v, t.re[i], t.im[i]);
    if (!onView(fx, fy, v.width, v.height)) n++;
  }
  return n;
}
