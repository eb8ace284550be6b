// Lab 8, #/fractals: the Mandelbrot and Julia sets of assignment 8 side by side, explorable
// (wheel zoom, drag pan, shift-drag rectangle, Reset, Back/Forward), c picked on the Mandelbrot
// view, a WebGL (float32) rendering compared pixel by pixel, and PNG export at any resolution.
import './fractals.css';
import {
  escapeCount,
  palette,
  colorize,
  PALETTES,
  PALETTE_LABELS,
  float32Exhausted,
  type FractalKind,
  type FractalView,
  type PaletteName,
} from '../../fractal/index.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { diffFramebuffers } from '../../raster/diff.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select, checkbox, button } from '../../ui/dom.ts';
import { readParams, writeParams, defaults } from '../../formats/params.ts';
import type { PageContext } from '../types.ts';
import { schema, viewOf, setView, PAGE_MAX_SIDE, EXPORT_MAX_SIDE, MAX_COORD, MAX_EPS, type Params } from './params.ts';

export { schema }; // tests/e2e/garbage.spec.ts feeds garbage to each of its keys
import { FractalPanel, type ViewChange } from './panel.ts';
import { createGlFractal, type GlFractal } from '../../gl/fractal.ts';
import { shortestInPixel } from '../../fractal/pick.ts';
import { exportPng, download, type ExportJob } from './export.ts';

const KINDS: FractalKind[] = ['mandelbrot', 'julia'];
/** Iterations (an upper bound, pixels × m) above which the software WebGL comparison waits for a click. */
const GL_AUTO_BUDGET = 2e7;
const MEMBERSHIP_ITERATIONS = 10000;

const fmt = (x: number) => String(Number(x.toPrecision(15)));
const complexText = (re: number, im: number) => `${fmt(re)} ${im < 0 ? '−' : '+'} ${fmt(Math.abs(im))}i`;

export function mount(root: HTMLElement, ctx: PageContext): void {
  const read = readParams(schema, ctx.query);
  const p = read.values as Params;
  for (const pr of read.problems) ctx.notice(`The link has a bad parameter: ${pr}.`);

  const save = (push: boolean) => ctx.setQuery(writeParams(schema, p), { push });
  const pal = () => p.palette as PaletteName;

  root.append(
    h('h1', { text: 'Lab 8: Mandelbrot and Julia sets' }),
    h('p', {
      class: 'lead',
      text: 'Each pixel (x0, y0) is mapped to u0 + i·v0 by formula (1), y0 counted from the bottom row, and coloured by k from the procedure of 8.3 (k = m: the sequence stayed below eps). Wheel: zoom about the cursor. Drag: pan. Shift-drag: zoom into a rectangle. Click on the Mandelbrot view (or hold Alt and hover) to pick Julia’s c. Keyboard: Tab to a view; the keys are listed under “About this lab”. Back/Forward walk the views.',
    }),
  );

  // --- toolbar -----------------------------------------------------------------------------
  const palSelect = select(
    'palette',
    PALETTES.map((n) => [n, PALETTE_LABELS[n]] as [string, string]),
    p.palette,
    (v) => {
      p.palette = v as PaletteName;
      save(false);
      for (const k of KINDS) panels[k].setPalette(pal(), p.smooth);
    },
  );
  const smoothBox = checkbox('smooth colouring (continuous escape value)', p.smooth, (on) => {
    p.smooth = on;
    save(false);
    for (const k of KINDS) panels[k].setPalette(pal(), p.smooth);
  });
  const resetBtn = button(
    'Reset',
    () => {
      Object.assign(p, defaults(schema));
      save(true);
      applyAll();
    },
    { id: 'fractal-reset', title: 'back to the assignment’s two examples' },
  );
  root.append(h('div', { class: 'panel fractal-toolbar' }, palSelect, smoothBox, resetBtn));

  // --- the two views ---------------------------------------------------------------------
  const fieldSync: Record<FractalKind, () => void> = { mandelbrot: () => {}, julia: () => {} };
  const verdict = h('p', { class: 'fractal-verdict', id: 'julia-verdict' });
  const panels = {} as Record<FractalKind, FractalPanel>;
  const row = h('div', { class: 'fractal-row' });
  root.append(row);

  const onView = (kind: FractalKind) => (v: FractalView, how: ViewChange, commit: boolean) => {
    setView(p, v);
    fieldSync[kind]();
    panels[kind].render(v);
    if (kind === 'mandelbrot') panels.mandelbrot.refreshOverlay();
    if (how !== 'live-pan') save(commit);
  };

  for (const kind of KINDS) {
    const panel = new FractalPanel(viewOf(p, kind), pal(), p.smooth, {
      label: kind === 'mandelbrot' ? 'Mandelbrot set' : 'Julia set',
      onView: onView(kind),
      onPick: kind === 'mandelbrot' ? (x0, y0, live) => pickC(x0, y0, live) : undefined,
      onRendered: () => onRendered(kind),
      home: () => {
        const d = defaults(schema) as Params;
        return { ...viewOf(d, kind), cRe: p.c[0], cIm: p.c[1] };
      },
      overlay: kind === 'mandelbrot' ? (o, cv, v) => drawCMarker(o, cv, v) : undefined,
    });
    panels[kind] = panel;
    const fields = viewFields(kind);
    row.append(
      h(
        'section',
        { class: 'panel fractal-view', id: `${kind}-section` },
        h('h2', { text: kind === 'mandelbrot' ? 'Mandelbrot set: c = u0 + i·v0, z0 = 0' : 'Julia set: z0 = u0 + i·v0, c entered' }),
        fields,
        kind === 'julia' ? verdict : null,
        panel.element,
      ),
    );
  }

  function viewFields(kind: FractalKind): HTMLElement {
    const pre = kind === 'mandelbrot' ? 'm' : 'j';
    const el = h('div', { class: 'fractal-fields' });
    // typing replaces the history entry (a gesture pushes one): Back should not replay keystrokes
    const changed = () => {
      save(false);
      panels[kind].render(viewOf(p, kind));
      if (kind === 'mandelbrot') {
        updateVerdict();
        panels.mandelbrot.refreshOverlay();
      }
    };
    const key = <K extends keyof Params>(k: string) => k as K;
    const pairKey = (s: 'u' | 'v' | 'size') => key<'mu'>(`${pre}${s}`);
    const f = {
      eps: numberField(
        'eps',
        p[key<'meps'>(`${pre}eps`)],
        (x) => {
          p[key<'meps'>(`${pre}eps`)] = x;
          changed();
        },
        { id: `${pre}-eps`, min: 1e-300, max: MAX_EPS, width: '5em' },
      ),
      m: numberField(
        'm',
        p[key<'mm'>(`${pre}m`)],
        (x) => {
          p[key<'mm'>(`${pre}m`)] = x;
          changed();
        },
        { id: `${pre}-m`, min: 1, max: 100000, int: true, width: '5em' },
      ),
      uMin: numberField(
        'u_min',
        p[pairKey('u')][0],
        (x) => {
          p[pairKey('u')] = [x, p[pairKey('u')][1]];
          changed();
        },
        { id: `${pre}-umin`, min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      ),
      uMax: numberField(
        'u_max',
        p[pairKey('u')][1],
        (x) => {
          p[pairKey('u')] = [p[pairKey('u')][0], x];
          changed();
        },
        { id: `${pre}-umax`, min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      ),
      vMin: numberField(
        'v_min',
        p[pairKey('v')][0],
        (x) => {
          p[pairKey('v')] = [x, p[pairKey('v')][1]];
          changed();
        },
        { id: `${pre}-vmin`, min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      ),
      vMax: numberField(
        'v_max',
        p[pairKey('v')][1],
        (x) => {
          p[pairKey('v')] = [p[pairKey('v')][0], x];
          changed();
        },
        { id: `${pre}-vmax`, min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      ),
      w: numberField(
        'x_max',
        p[pairKey('size')][0],
        (x) => {
          p[pairKey('size')] = [x, p[pairKey('size')][1]];
          changed();
        },
        { id: `${pre}-w`, min: 1, max: PAGE_MAX_SIDE, int: true, width: '4.5em' },
      ),
      hh: numberField(
        'y_max',
        p[pairKey('size')][1],
        (x) => {
          p[pairKey('size')] = [p[pairKey('size')][0], x];
          changed();
        },
        { id: `${pre}-h`, min: 1, max: PAGE_MAX_SIDE, int: true, width: '4.5em' },
      ),
    };
    el.append(h('div', {}, f.eps.el, f.m.el, f.w.el, f.hh.el), h('div', {}, f.uMin.el, f.uMax.el), h('div', {}, f.vMin.el, f.vMax.el));
    let cRe: ReturnType<typeof numberField> | null = null,
      cIm: ReturnType<typeof numberField> | null = null;
    if (kind === 'julia') {
      const cChanged = () => {
        save(false);
        panels.julia.render(viewOf(p, 'julia'));
        updateVerdict();
        panels.mandelbrot.refreshOverlay();
      };
      cRe = numberField(
        'c_real',
        p.c[0],
        (x) => {
          p.c = [x, p.c[1]];
          cChanged();
        },
        { id: 'c-re', min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      );
      cIm = numberField(
        'c_imag',
        p.c[1],
        (x) => {
          p.c = [p.c[0], x];
          cChanged();
        },
        { id: 'c-im', min: -MAX_COORD, max: MAX_COORD, width: '9em' },
      );
      el.append(h('div', {}, cRe.el, cIm.el));
    }
    fieldSync[kind] = () => {
      const v = viewOf(p, kind);
      f.eps.set(v.eps);
      f.m.set(v.m);
      f.uMin.set(v.uMin);
      f.uMax.set(v.uMax);
      f.vMin.set(v.vMin);
      f.vMax.set(v.vMax);
      f.w.set(v.width);
      f.hh.set(v.height);
      cRe?.set(p.c[0]);
      cIm?.set(p.c[1]);
    };
    return el;
  }

  function pickC(x0: number, y0: number, live: boolean): void {
    const mv = panels.mandelbrot.current;
    // formula (1): c is the point of that pixel, written as the shortest decimal that maps back to it
    p.c = [shortestInPixel(mv.uMin, mv.uMax, mv.width, x0), shortestInPixel(mv.vMin, mv.vMax, mv.height, y0)];
    fieldSync.julia();
    save(!live);
    panels.julia.render(viewOf(p, 'julia'));
    panels.mandelbrot.refreshOverlay();
    updateVerdict();
  }

  function drawCMarker(o: CanvasRenderingContext2D, cv: CanvasView, v: FractalView): void {
    const fx = (p.c[0] - v.uMin) / ((v.uMax - v.uMin) / v.width) + 0.5;
    const fy = (p.c[1] - v.vMin) / ((v.vMax - v.vMin) / v.height) + 0.5;
    if (!(fx >= 0 && fy >= 0 && fx <= v.width && fy <= v.height)) return;
    const [x, y] = cv.toCss(fx, fy);
    o.lineWidth = 3;
    o.strokeStyle = 'rgba(0,0,0,0.7)';
    const cross = () => {
      o.beginPath();
      o.moveTo(x - 7, y);
      o.lineTo(x + 7, y);
      o.moveTo(x, y - 7);
      o.lineTo(x, y + 7);
      o.stroke();
    };
    cross();
    o.lineWidth = 1.5;
    o.strokeStyle = '#ff3bd4';
    cross();
  }

  function updateVerdict(): void {
    const [re, im] = p.c;
    const mv = viewOf(p, 'mandelbrot');
    const k = escapeCount(re, im, 0, 0, mv.eps, mv.m);
    const deep = escapeCount(re, im, 0, 0, 2, MEMBERSHIP_ITERATIONS); // |z| > 2 means escape for sure
    const inSet = deep === MEMBERSHIP_ITERATIONS;
    verdict.dataset.inSet = String(inSet);
    verdict.classList.toggle('in-set', inSet);
    verdict.textContent =
      `c = ${complexText(re, im)}: ` +
      (inSet
        ? `|z| stays ≤ 2 for ${MEMBERSHIP_ITERATIONS} iterations, so c is in the Mandelbrot set and this Julia set is connected.`
        : `|z| exceeds 2 after ${deep + 1} iterations, so c is not in the Mandelbrot set and this Julia set is not connected (it is dust).`) +
      ` With the Mandelbrot view’s eps = ${fmt(mv.eps)} and m = ${mv.m} the procedure gives c the count k = ${k}${k === mv.m ? ' = m' : ''}.`;
  }

  // --- WebGL comparison --------------------------------------------------------------------
  let gl: GlFractal | null = null;
  let glError: string | null = null;
  let compareKind: FractalKind = 'mandelbrot';
  const glHolder = h('div', { class: 'fractal-gl' });
  const diffHolder = h('div', { class: 'fractal-gl' });
  const compareText = h('div', { id: 'gl-compare', class: 'fractal-compare-text' });
  const compareBtn = button('Compare now', () => compare(true), { class: 'small' });
  root.append(
    h(
      'section',
      { class: 'panel', id: 'compare-section' },
      h('h2', { text: 'WebGL fragment shader, the same procedure in float32' }),
      h(
        'div',
        {},
        select(
          'compare',
          [
            ['mandelbrot', 'Mandelbrot view'],
            ['julia', 'Julia view'],
          ],
          compareKind,
          (v) => {
            compareKind = v as FractalKind;
            compare(true);
          },
        ),
        compareBtn,
      ),
      compareText,
      h(
        'div',
        { class: 'fractal-row' },
        h('figure', {}, glHolder, h('figcaption', { class: 'muted', text: 'WebGL (float32)' })),
        h('figure', {}, diffHolder, h('figcaption', { class: 'muted', text: 'differing pixels in magenta' })),
      ),
    ),
  );

  function compare(force: boolean): void {
    const panel = panels[compareKind];
    const counts = panel.doneCounts;
    const v = panel.current;
    if (!counts || counts.length !== v.width * v.height) {
      compareText.textContent = 'Waiting for our rendering to finish…';
      return;
    }
    if (!force && v.width * v.height * v.m > GL_AUTO_BUDGET) {
      compareText.textContent = `This view is a lot of work for WebGL here (software rendering, up to ${((v.width * v.height * v.m) / 1e6).toFixed(0)} M iterations), so it is not compared automatically: press “Compare now”.`;
      return;
    }
    if (!gl && !glError) {
      const g = createGlFractal(v.width, v.height);
      if (g.ok) gl = g.value;
      else glError = g.error;
    }
    if (!gl) {
      compareText.textContent = glError ?? 'WebGL2 is not available.';
      return;
    }
    const colours = palette(pal(), v.m);
    const ours = new Framebuffer(v.width, v.height);
    colorize(counts, colours, ours.color); // k colours (smooth colouring off for the comparison)
    const theirs = gl.render(v, colours);
    const diffFb = new Framebuffer(v.width, v.height);
    const d = diffFramebuffers(ours, theirs, { out: diffFb });
    clear(glHolder);
    gl.view.canvas.style.width = `${v.width}px`;
    gl.view.canvas.style.height = `${v.height}px`;
    glHolder.append(gl.view.canvas);
    clear(diffHolder);
    diffHolder.append(new CanvasView(diffFb, { toolbar: false, label: 'difference image' }).element);
    const f32 = float32Exhausted(v);
    compareText.dataset.differing = String(d.count);
    compareText.textContent =
      `${d.count} of ${v.width * v.height} pixels differ (${(d.share * 100).toFixed(2)} %) between our float64 kernel and the shader. ` +
      'The shader runs the same procedure in float32: 24 significant bits (about 7 decimal digits) instead of 53, so u0, v0 and every z are rounded about 5·10⁸ times more coarsely. ' +
      'Near the boundary of the set an orbit amplifies such differences at every step, so there the rounded orbit reaches eps at another k, or not at all; far from the boundary both agree. ' +
      (f32
        ? 'At this zoom float32 cannot even tell neighbouring pixels apart (the pixel step is below its spacing), so the shader’s image turns blocky while ours stays sharp.'
        : 'Zoom in far enough (pixel steps below about 10⁻⁷·|u|) and float32 cannot tell neighbouring pixels apart: the shader’s image turns blocky.');
  }

  // the (synchronous, software) WebGL comparison waits until the view has been still for a moment
  let compareTimer = 0;
  function onRendered(kind: FractalKind): void {
    if (kind !== compareKind) return;
    clearTimeout(compareTimer);
    compareTimer = window.setTimeout(() => compare(false), 250);
  }

  // --- PNG export ----------------------------------------------------------------------------
  let exportKind: FractalKind = 'mandelbrot';
  let exportSize: [number, number] = [p.msize[0] * 4, p.msize[1] * 4];
  let job: ExportJob | null = null;
  const exportStatus = h('span', { class: 'muted', id: 'export-status' });
  const ew = numberField('width', exportSize[0], (x) => (exportSize = [x, exportSize[1]]), {
    id: 'export-w',
    min: 1,
    max: EXPORT_MAX_SIDE,
    int: true,
    width: '5em',
  });
  const eh = numberField('height', exportSize[1], (x) => (exportSize = [exportSize[0], x]), {
    id: 'export-h',
    min: 1,
    max: EXPORT_MAX_SIDE,
    int: true,
    width: '5em',
  });
  const scaleExport = () => {
    const v = panels[exportKind].current;
    exportSize = [Math.min(EXPORT_MAX_SIDE, v.width * 4), Math.min(EXPORT_MAX_SIDE, v.height * 4)];
    ew.set(exportSize[0]);
    eh.set(exportSize[1]);
  };
  const cancelBtn = button(
    'Cancel',
    () => {
      job?.cancel();
      job = null;
      exportStatus.textContent = 'cancelled';
    },
    { class: 'small' },
  );
  root.append(
    h(
      'section',
      { class: 'panel', id: 'export-section' },
      h('h2', { text: 'Export as PNG' }),
      h(
        'div',
        {},
        select(
          'view',
          [
            ['mandelbrot', 'Mandelbrot view'],
            ['julia', 'Julia view'],
          ],
          exportKind,
          (v) => {
            exportKind = v as FractalKind;
            scaleExport();
          },
        ),
        ew.el,
        eh.el,
        button('4× the view', scaleExport, { class: 'small' }),
        ' ',
        button('Render and save PNG', startExport, { id: 'export-png', class: 'primary' }),
        ' ',
        cancelBtn,
        ' ',
        exportStatus,
      ),
      h('p', {
        class: 'muted',
        text: `The same area rendered again at this resolution (up to ${EXPORT_MAX_SIDE}×${EXPORT_MAX_SIDE}) in tiles on the workers, so the page keeps responding.`,
      }),
    ),
  );
  function startExport(): void {
    job?.cancel();
    const v = { ...panels[exportKind].current, width: exportSize[0], height: exportSize[1] };
    const t0 = performance.now();
    exportStatus.textContent = 'rendering… 0 %';
    job = exportPng(
      v,
      pal(),
      p.smooth,
      (s) => (exportStatus.textContent = `rendering… ${Math.round(s * 100)} %`),
      (r) => {
        job = null;
        if ('error' in r) {
          exportStatus.textContent = `Cannot export: ${r.error}.`;
          return;
        }
        exportStatus.textContent = `saved ${v.width}×${v.height} (${(r.blob.size / 1e6).toFixed(1)} MB) in ${((performance.now() - t0) / 1000).toFixed(1)} s`;
        download(r.blob, `${v.kind}-${v.width}x${v.height}.png`);
      },
    );
  }

  // --- state changes from outside (Back/Forward, edited URL) --------------------------------
  const viewKey = (v: FractalView) => JSON.stringify({ ...v, cRe: v.kind === 'julia' ? v.cRe : 0, cIm: v.kind === 'julia' ? v.cIm : 0 });
  function applyAll(force = false): void {
    palSelect.querySelector('select')!.value = p.palette;
    smoothBox.querySelector('input')!.checked = p.smooth;
    for (const k of KINDS) {
      fieldSync[k]();
      const v = viewOf(p, k);
      const again = force || panels[k].setPaletteQuiet(pal(), p.smooth);
      if (again || viewKey(v) !== viewKey(panels[k].current) || panels[k].state === 'invalid' || panels[k].state === 'rendering')
        panels[k].render(v);
    }
    panels.mandelbrot.refreshOverlay();
    updateVerdict();
  }
  ctx.onQueryChange((q) => {
    const r = readParams(schema, q);
    ctx.clearNotices();
    for (const pr of r.problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
    Object.assign(p, r.values);
    applyAll();
  });

  ctx.onCleanup(() => {
    clearTimeout(compareTimer);
    job?.cancel();
    for (const k of KINDS) panels[k].dispose();
    gl?.dispose();
  });
  applyAll(true);
}
