// The WebGL comparison: the same procedure in a float32 fragment shader, its image beside the
// pixels where it differs from ours (float64), and why they differ.
import { palette, colorize, float32Exhausted, type FractalKind, type FractalView, type PaletteName } from '../../fractal/index.ts';
import type { DeepView } from '../../fractal/deep/index.ts';
import type { DiffResult } from '../../raster/diff.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { ComparisonView } from '../../ui/comparison.ts';
import { h, select, button } from '../../ui/dom.ts';
import { createGlFractal, type GlFractal } from '../../gl/fractal.ts';
import type { FractalPanel } from './panel.ts';
import { widthText } from '../../fractal/deep/approx.ts';

/** Iterations (an upper bound, pixels × m) above which the software WebGL comparison waits for a click. */
const GL_AUTO_BUDGET = 2e7;

const VIEW_CHOICES: [string, string][] = [
  ['mandelbrot', 'Mandelbrot view'],
  ['julia', 'Julia view'],
];

/** A section of the page with its heading. */
export const section = (id: string, title: string, ...children: (HTMLElement | string)[]) =>
  h('section', { class: 'panel', id }, h('h2', { text: title }), ...children);

/** A choice of the Mandelbrot or the Julia view. */
export const viewSelect = (label: string, onPick: (kind: FractalKind) => void) =>
  select(label, VIEW_CHOICES, 'mandelbrot', (v) => onPick(v as FractalKind)).el;

/** Why a view past float64 is not compared: the shader's float32 cannot go that deep. */
const deepText = (exact: DeepView) =>
  `This view is ${widthText(exact)} wide, past float64 (drawn by perturbation) and far past float32: the shader does not go that deep (its 24 significant bits cannot tell the pixels apart), so it is not compared here.`;

/** Why a view that costs more than GL_AUTO_BUDGET iterations is compared only on a click. */
const budgetText = (v: FractalView) =>
  `This view is a lot of work for WebGL here (software rendering, up to ${((v.width * v.height * v.m) / 1e6).toFixed(0)} M iterations), so it is not compared automatically: press “Compare now”.`;

/** How many pixels differ between our image and the shader's, and why they differ. */
const diffText = (d: DiffResult, v: FractalView) =>
  `${d.count} of ${v.width * v.height} pixels differ (${(d.share * 100).toFixed(2)} %) between our float64 kernel and the shader. ` +
  'The shader runs the same procedure in float32: 24 significant bits (about 7 decimal digits) instead of 53, so u0, v0 and every z are rounded about 5·10⁸ times more coarsely. ' +
  'Near the boundary of the set an orbit amplifies such differences at every step, so there the rounded orbit reaches eps at another k, or not at all; far from the boundary both agree. ' +
  (float32Exhausted(v)
    ? 'At this zoom float32 cannot even tell neighbouring pixels apart (the pixel step is below its spacing), so the shader’s image turns blocky while ours stays sharp.'
    : 'Zoom in far enough (pixel steps below about 10⁻⁷·|u|) and float32 cannot tell neighbouring pixels apart: the shader’s image turns blocky.');

/** The section: the view to compare, "Compare now", the text and the images. */
function compareLayout(pick: (kind: FractalKind) => void, now: () => void, text: HTMLElement, row: HTMLElement): HTMLElement {
  const choice = h('div', {}, viewSelect('compare', pick), button('Compare now', now, { class: 'small' }));
  return section('compare-section', 'WebGL fragment shader, the same procedure in float32', choice, text, row);
}

export interface CompareSection {
  el: HTMLElement;
  /** A view finished rendering: compare it once it has been still for a moment. */
  onRendered(kind: FractalKind): void;
  dispose(): void;
}

export function compareSection(panels: Record<FractalKind, FractalPanel>, pal: () => PaletteName): CompareSection {
  let made = false; // the renderer is made at the first comparison (a software shader costs its start-up)
  let kind: FractalKind = 'mandelbrot';
  let timer = 0;
  let colours: Uint32Array | null = null;
  const life = new AbortController();
  let ours = new Framebuffer(1, 1); // our image of the view compared, in k colours
  const cmp = new ComparisonView<GlFractal>({
    display: ours,
    view: { toolbar: false, label: 'our image in k colours' },
    renderer: null,
    policy: { kind: 'exact' },
    compare: (gl) => ({ ours, gl: gl.render(panels[kind].current, colours!) }),
    captions: { ours: 'float64, k colours (no smoothing)', gl: 'float32 fragment shader' },
    signal: life.signal,
  });
  const row = cmp.element;
  row.hidden = true; // until there is something compared
  const text = h('div', { id: 'gl-compare', class: 'fractal-compare-text' });

  function compare(force: boolean): void {
    const panel = panels[kind];
    const counts = panel.doneCounts;
    const v = panel.current;
    if (panel.exact) {
      // past float64 the shader (float32) has nothing to offer: say so rather than draw its blocks
      row.hidden = true;
      delete text.dataset.differing;
      text.dataset.deep = 'true';
      text.textContent = deepText(panel.exact);
      return;
    }
    delete text.dataset.deep;
    if (!counts || counts.length !== v.width * v.height) {
      text.textContent = 'Waiting for our rendering to finish…';
      return;
    }
    if (!force && v.width * v.height * v.m > GL_AUTO_BUDGET) {
      text.textContent = budgetText(v);
      return;
    }
    if (!made) {
      made = true;
      cmp.setRenderer(createGlFractal(v.width, v.height));
    }
    if (cmp.result.state === 'off') {
      text.textContent = cmp.result.error;
      return;
    }
    colours = palette(pal(), v.m);
    if (ours.width !== v.width || ours.height !== v.height) cmp.setDisplay((ours = new Framebuffer(v.width, v.height)));
    colorize(counts, colours, ours.color); // k colours (smooth colouring off for the comparison)
    const r = cmp.update();
    if (r.state !== 'done') return;
    row.hidden = false;
    text.dataset.differing = String(r.diff.count);
    text.textContent = diffText(r.diff, v);
  }

  const pick = (k: FractalKind) => ((kind = k), compare(true));
  return {
    el: compareLayout(pick, () => compare(true), text, row),
    // the (synchronous, software) WebGL comparison waits until the view has been still for a moment
    onRendered(k) {
      if (k !== kind) return;
      clearTimeout(timer);
      timer = window.setTimeout(() => compare(false), 250);
    },
    dispose() {
      clearTimeout(timer);
      life.abort(); // frees the renderer
    },
  };
}
