// The WebGL comparison: the same procedure in a float32 fragment shader, its image beside the
// pixels where it differs from ours (float64), and why they differ.
import { palette, colorize, float32Exhausted, type FractalKind, type PaletteName } from '../../fractal/index.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { diffFramebuffers } from '../../raster/diff.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, select, button } from '../../ui/dom.ts';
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

export interface CompareSection {
  el: HTMLElement;
  /** A view finished rendering: compare it once it has been still for a moment. */
  onRendered(kind: FractalKind): void;
  dispose(): void;
}

export function compareSection(panels: Record<FractalKind, FractalPanel>, pal: () => PaletteName): CompareSection {
  let gl: GlFractal | null = null;
  let glError: string | null = null;
  let kind: FractalKind = 'mandelbrot';
  let timer = 0;
  const glHolder = h('div', { class: 'fractal-gl' });
  const diffHolder = h('div', { class: 'fractal-gl' });
  const text = h('div', { id: 'gl-compare', class: 'fractal-compare-text' });

  function compare(force: boolean): void {
    const panel = panels[kind];
    const counts = panel.doneCounts;
    const v = panel.current;
    if (panel.exact) {
      // past float64 the shader (float32) has nothing to offer: say so rather than draw its blocks
      clear(glHolder);
      clear(diffHolder);
      delete text.dataset.differing;
      text.dataset.deep = 'true';
      text.textContent = `This view is ${widthText(panel.exact)} wide, past float64 (drawn by perturbation) and far past float32: the shader does not go that deep (its 24 significant bits cannot tell the pixels apart), so it is not compared here.`;
      return;
    }
    delete text.dataset.deep;
    if (!counts || counts.length !== v.width * v.height) {
      text.textContent = 'Waiting for our rendering to finish…';
      return;
    }
    if (!force && v.width * v.height * v.m > GL_AUTO_BUDGET) {
      text.textContent = `This view is a lot of work for WebGL here (software rendering, up to ${((v.width * v.height * v.m) / 1e6).toFixed(0)} M iterations), so it is not compared automatically: press “Compare now”.`;
      return;
    }
    if (!gl && !glError) {
      const g = createGlFractal(v.width, v.height);
      if (g.ok) gl = g.value;
      else glError = g.error;
    }
    if (!gl) {
      text.textContent = glError ?? 'WebGL2 is not available.';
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
    text.dataset.differing = String(d.count);
    text.textContent =
      `${d.count} of ${v.width * v.height} pixels differ (${(d.share * 100).toFixed(2)} %) between our float64 kernel and the shader. ` +
      'The shader runs the same procedure in float32: 24 significant bits (about 7 decimal digits) instead of 53, so u0, v0 and every z are rounded about 5·10⁸ times more coarsely. ' +
      'Near the boundary of the set an orbit amplifies such differences at every step, so there the rounded orbit reaches eps at another k, or not at all; far from the boundary both agree. ' +
      (float32Exhausted(v)
        ? 'At this zoom float32 cannot even tell neighbouring pixels apart (the pixel step is below its spacing), so the shader’s image turns blocky while ours stays sharp.'
        : 'Zoom in far enough (pixel steps below about 10⁻⁷·|u|) and float32 cannot tell neighbouring pixels apart: the shader’s image turns blocky.');
  }

  const pick = (k: FractalKind) => ((kind = k), compare(true));
  const el = section(
    'compare-section',
    'WebGL fragment shader, the same procedure in float32',
    h(
      'div',
      {},
      viewSelect('compare', pick),
      button('Compare now', () => compare(true), { class: 'small' }),
    ),
    text,
    h(
      'div',
      { class: 'fractal-row' },
      h('figure', {}, glHolder, h('figcaption', { class: 'muted', text: 'WebGL (float32)' })),
      h('figure', {}, diffHolder, h('figcaption', { class: 'muted', text: 'differing pixels in magenta' })),
    ),
  );
  return {
    el,
    // the (synchronous, software) WebGL comparison waits until the view has been still for a moment
    onRendered(k) {
      if (k !== kind) return;
      clearTimeout(timer);
      timer = window.setTimeout(() => compare(false), 250);
    },
    dispose() {
      clearTimeout(timer);
      gl?.dispose();
    },
  };
}
