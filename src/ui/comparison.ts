// The one comparison view of every page with a WebGL side: our picture, WebGL's and where they
// differ, captioned "ours", "WebGL", "difference". The "ours" panel is a CanvasView with the
// link's zoom and grid; the other two follow its zoom and grid. Without WebGL its panel says why
// (the renderer came as an error value). WebGL's picture is read back and compared at once, or,
// while the pointer drags, once it rests (compare-policy.ts RestGate): a drag draws ours live.
// The renderer is freed through its own dispose when the page is left or it is replaced.
import { Framebuffer } from '../raster/framebuffer.ts';
import { readFramebuffer, setGlZoom } from '../gl/glview.ts';
import type { GlResult, Renderer } from '../gl/program.ts';
import { CanvasView, type CanvasViewOptions } from './canvas-view.ts';
import { h, clear } from './dom.ts';
import { diffByPolicy, policyLegend, RestGate, type DiffPolicy, type Difference } from './compare-policy.ts';
import './comparison.css';

/** The state of the comparison: compared, waiting for the pointer to rest, nothing to compare, or no WebGL (why). */
export type Compared = { state: 'done'; diff: Difference } | { state: 'waiting' } | { state: 'none' } | { state: 'off'; error: string };

export interface ComparisonOptions<R extends Renderer> {
  /** What the "ours" panel shows; the page draws into it and calls `update`. */
  display: Framebuffer;
  /** The "ours" panel's CanvasView: zoom and grid from the link (onZoom / onGrid write them back), label, export name. */
  view: CanvasViewOptions;
  /** WebGL's renderer as created: a value, or the reason there is none (shown in its panel). */
  renderer: GlResult<R> | null;
  policy: DiffPolicy;
  /**
   * Draws WebGL's picture: the two framebuffers to compare, WebGL's as the renderer read it back or,
   * without `gl`, read back from its canvas here (null: nothing to compare).
   */
  compare(r: R): { ours: Framebuffer; gl?: Framebuffer } | null;
  /** Draws WebGL's picture without a read-back while a drag goes on, so its canvas stays live. */
  live?(r: R): void;
  /** A comparison made once the pointer rested (not during `update`): show what depends on it. */
  rested?(): void;
  /** What follows the captions' words ("ours: …", "WebGL: …"). */
  captions?: { ours?: string; gl?: string };
  /** Ids of the three canvases. */
  ids?: { ours?: string; gl?: string; diff?: string };
  /** The most differing pixels listed (default 10 000). */
  listLimit?: number;
  signal: AbortSignal;
}

/** `<figure>` with a caption: the word, then what follows it. */
function figure(word: string, detail: HTMLElement, ...body: HTMLElement[]): HTMLElement {
  return h('figure', { class: 'cmp-figure' }, h('figcaption', {}, h('span', { class: 'cmp-word', text: word }), detail), ...body);
}
const detailText = (s: string | undefined) => (s ? `: ${s}` : '');

export class ComparisonView<R extends Renderer> {
  /** Our picture: the page's working canvas (pointer, keys, overlays). */
  readonly ours: CanvasView;
  readonly figures: { ours: HTMLElement; gl: HTMLElement; diff: HTMLElement };
  /** The state of the last comparison. */
  result: Compared = { state: 'none' };
  private r: R | null = null;
  private diffFb: Framebuffer;
  private glFb: Framebuffer | null = null;
  /** The difference: follows our view's zoom and grid. */
  readonly diffView: CanvasView;
  private readonly glBox = h('div', { class: 'cmp-gl' });
  private readonly diffDetail = h('span', { class: 'cmp-detail' });
  private readonly oursDetail = h('span', { class: 'cmp-detail' });
  private readonly glDetail = h('span', { class: 'cmp-detail' });
  private readonly gate = new RestGate(() => this.compareNow());
  private updating = false;

  constructor(private readonly opts: ComparisonOptions<R>) {
    this.ours = new CanvasView(opts.display, opts.view);
    if (opts.ids?.ours) this.ours.canvas.id = opts.ids.ours;
    this.diffFb = new Framebuffer(opts.display.width, opts.display.height);
    this.diffView = new CanvasView(this.diffFb, { toolbar: false, label: 'difference between ours and WebGL', zoom: this.ours.zoom });
    if (opts.ids?.diff) this.diffView.canvas.id = opts.ids.diff;
    this.oursDetail.textContent = detailText(opts.captions?.ours);
    this.glDetail.textContent = detailText(opts.captions?.gl);
    this.figures = {
      ours: figure('ours', this.oursDetail, this.ours.element),
      gl: figure('WebGL', this.glDetail, this.glBox),
      diff: figure('difference', this.diffDetail, this.diffView.element),
    };
    this.figures.diff.classList.add('cmp-diff');
    this.ours.watch(() => this.follow());
    this.listen(opts.signal);
    this.setRenderer(opts.renderer);
  }

  /** The three figures in one wrapping row. */
  get element(): HTMLElement {
    return h('div', { class: 'comparison views' }, this.figures.ours, this.figures.gl, this.figures.diff);
  }
  /** WebGL's and the difference in one row, for a page that places "ours" elsewhere. */
  get others(): HTMLElement {
    return h('div', { class: 'comparison' }, this.figures.gl, this.figures.diff);
  }
  /** The renderer, when there is one. */
  get renderer(): R | null {
    return this.r;
  }

  setCaption(which: 'ours' | 'gl', detail: string): void {
    (which === 'ours' ? this.oursDetail : this.glDetail).textContent = detailText(detail);
  }

  /** Puts a new renderer (or its error, or none: no WebGL side) in place of the old one, which is freed. */
  setRenderer(res: GlResult<R> | null): void {
    this.r?.dispose();
    this.r = null;
    clear(this.glBox);
    this.figures.gl.hidden = this.figures.diff.hidden = res === null;
    this.result = res && !res.ok ? { state: 'off', error: res.error } : { state: 'none' };
    this.diffDetail.textContent = '';
    if (!res) return;
    if (!res.ok) {
      this.glBox.append(h('p', { class: 'notice warn', role: 'status', text: res.error }));
      this.figures.diff.hidden = true;
      return;
    }
    this.r = res.value;
    if (this.opts.ids?.gl) this.r.view.canvas.id = this.opts.ids.gl;
    this.glBox.append(this.r.view.canvas);
    this.follow();
  }

  /** A picture of another size: ours shows `fb`, the difference is made at its size. */
  setDisplay(fb: Framebuffer): void {
    this.ours.setFramebuffer(fb);
    this.diffFb = new Framebuffer(fb.width, fb.height);
    this.diffView.setFramebuffer(this.diffFb);
  }

  /**
   * The page drew `display`: shows it, and compares with WebGL's now or, during a drag, once the
   * pointer rests (WebGL's canvas drawn live by `live` meanwhile). `now`: at once, drag or not (a
   * page that waits for the rest itself); `ours`: our picture only, no comparison.
   */
  update(when: 'auto' | 'now' | 'ours' = 'auto'): Compared {
    this.follow();
    const r = this.r;
    if (!r || when === 'ours') {
      this.ours.present();
      return this.result;
    }
    if (when === 'now') this.gate.stop();
    this.updating = true;
    try {
      if (!this.gate.request()) {
        this.opts.live?.(r);
        this.result = { state: 'waiting' };
        this.diffDetail.textContent = ': compared when the pointer rests';
        this.ours.present();
      }
    } finally {
      this.updating = false;
    }
    return this.result;
  }

  private compareNow(): void {
    const r = this.r;
    if (!r) return;
    const pair = this.opts.compare(r);
    if (!pair) {
      this.result = { state: 'none' };
      this.diffFb.clear(0);
      this.diffDetail.textContent = '';
    } else {
      const gl = pair.gl ?? readFramebuffer(r.view, this.readBack());
      const diff = diffByPolicy(pair.ours, gl, this.opts.policy, this.diffFb, this.opts.listLimit);
      this.result = { state: 'done', diff };
      const n = pair.ours.width * pair.ours.height;
      this.diffDetail.textContent = `: ${diff.count} of ${n} pixels differ (${policyLegend(this.opts.policy)})`;
    }
    this.diffView.canvas.dataset.differing = this.result.state === 'done' ? String(this.result.diff.count) : '';
    this.diffView.present();
    this.ours.present();
    this.follow(); // a renderer may have resized its canvas to the picture
    if (!this.updating) this.opts.rested?.();
  }

  /** A framebuffer of the renderer's size for its read-back (kept while the size stays). */
  private readBack(): Framebuffer {
    const { width, height } = this.r!.view;
    if (this.glFb?.width !== width || this.glFb.height !== height) this.glFb = new Framebuffer(width, height);
    return this.glFb;
  }

  /** WebGL's canvas and the difference at our zoom and grid. */
  private follow(): void {
    const z = this.ours.zoom;
    if (this.r) setGlZoom(this.r.view, z);
    if (this.diffView.zoom !== z) this.diffView.setZoom(z);
    if (this.diffView.grid !== this.ours.grid) this.diffView.setGrid(this.ours.grid);
  }

  /** A press, a move while pressed or a wheel turn on our or WebGL's panel is a drag; a release ends it. */
  private listen(signal: AbortSignal): void {
    const on = { signal, passive: true };
    for (const el of [this.figures.ours, this.figures.gl]) {
      el.addEventListener('pointerdown', () => this.gate.moved(), on);
      el.addEventListener('pointermove', (e) => e.buttons && this.gate.moved(), on);
      el.addEventListener('wheel', () => this.gate.moved(), on);
      el.addEventListener('pointerup', () => this.gate.released(), on);
      el.addEventListener('pointercancel', () => this.gate.released(), on);
    }
    signal.addEventListener('abort', () => {
      this.gate.stop();
      this.r?.dispose();
      this.r = null;
    });
  }
}
