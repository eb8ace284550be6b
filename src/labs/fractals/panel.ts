// One explorable fractal view: a CanvasView filled tile by tile from Web Workers (coarse pass
// first, cancelled when the view changes), wheel zoom about the cursor, drag to pan, shift-drag a
// rectangle to zoom into it, click to pick a point. Pure view arithmetic lives in src/fractal/view.ts;
// the gestures are in panel-gestures.ts, the workers in workers.ts, the presenting of tiles in
// panel-present.ts. Past float64 the view is a deep one (exact centre and width): the
// gestures move it in decimals (fractal/deep/gestures.ts), a worker computes its reference orbit once, and the
// tile workers render it by perturbation; the switch is seamless both ways.
import {
  TileScheduler,
  placeTile,
  palette,
  colorize,
  colorizeSmooth,
  float64Exhausted,
  viewProblem,
  type FractalView,
  type PaletteName,
} from '../../fractal/index.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { drawKeyboardCursor } from '../../ui/canvas-keys.ts';
import { h } from '../../ui/dom.ts';
import { listenGestures, type GestureOp, type PanelGestures, type ViewChange } from './panel-gestures.ts';
import { listenPinch } from './panel-pinch.ts';
import { webWorker, workerCount, referenceWorker, type ReferenceWorker } from './workers.ts';
import { TilePresenter } from './panel-present.ts';
import { gestureView, referenceStatus, deepPreviewStatus, deepDoneStatus } from '../../fractal/deep/gestures.ts';
import { pixelCenter, type DeepReference, type DeepView } from '../../fractal/deep/index.ts';

export type { ViewChange } from './panel-gestures.ts';

export interface PanelOptions {
  label: string;
  /** A view change from a gesture (`deep`: the exact view, past float64); `commit` false while a drag is still going on. */
  onView(v: FractalView, deep: DeepView | null, how: ViewChange, commit: boolean): void;
  /** A click (no drag) at pixel (x0, y0), or a hover with Alt held (`live`). */
  onPick?(x0: number, y0: number, live: boolean): void;
  /** The fine pass is complete. */
  onRendered?(): void;
  /** The view R / Home goes back to (the assignment's example). */
  home?(): FractalView;
  /** Extra overlay (e.g. the marker of c). */
  overlay?(ctx: CanvasRenderingContext2D, view: CanvasView, v: FractalView): void;
}

export class FractalPanel {
  readonly element: HTMLElement;
  readonly status: HTMLElement;
  readonly coords: HTMLElement;
  cv: CanvasView;
  private fb: Framebuffer;
  private counts: Uint32Array;
  private nu: Float32Array;
  private scheduler: TileScheduler;
  private view: FractalView;
  /** The exact view while past float64, else null. */
  private deep: DeepView | null = null;
  private refWorker: ReferenceWorker | null = null;
  private pal: Uint32Array;
  private palName: PaletteName;
  private smooth: boolean;
  private readonly presenter: TilePresenter;
  private readonly gestures: PanelGestures;
  private readonly pinchStop = new AbortController();
  /** 'rendering' | 'done' | 'invalid': e2e tests wait for 'done'. */
  state = 'rendering';
  /** Counts of the last complete fine pass (for the WebGL comparison). */
  doneCounts: Uint32Array | null = null;

  constructor(
    view: FractalView,
    palName: PaletteName,
    smooth: boolean,
    private opts: PanelOptions,
  ) {
    this.view = { ...view };
    this.palName = palName;
    this.smooth = smooth;
    this.pal = palette(palName, view.m);
    this.fb = new Framebuffer(view.width, view.height).clear(0xff202020);
    this.counts = new Uint32Array(view.width * view.height);
    this.nu = new Float32Array(view.width * view.height);
    this.cv = new CanvasView(this.fb, { toolbar: false, label: opts.label });
    this.cv.canvas.classList.add('fractal-canvas');
    this.cv.canvas.style.cursor = 'crosshair';
    this.cv.canvas.style.touchAction = 'none';
    this.cv.addOverlay((o) => this.drawOverlay(o));
    this.presenter = new TilePresenter(
      () => this.cv.canvas,
      () => this.fb,
    );
    this.scheduler = new TileScheduler(
      () =>
        webWorker((msg) => {
          this.status.textContent = `Not drawn: ${msg}.`;
          this.status.classList.add('bad');
        }),
      workerCount(),
    );
    this.status = h('div', { class: 'fractal-status muted', 'aria-live': 'polite' });
    this.coords = h('div', { class: 'fractal-coords mono muted', text: '\u00a0' });
    this.element = h(
      'div',
      { class: 'fractal-panel', 'data-kind': view.kind, 'data-state': 'rendering' },
      this.cv.element,
      this.coords,
      this.status,
    );
    this.gestures = listenGestures({
      cv: this.cv,
      coords: this.coords,
      view: () => this.view,
      state: () => ({ float: { ...this.view }, deep: this.deep }),
      propose: (op, how, commit) => this.propose(op, how, commit),
      coordsText: (x, y) => {
        if (!this.deep) return null;
        const c = pixelCenter(this.deep, x, y);
        const cut = (t: string) => (t.length > 40 ? `${t.slice(0, 40)}…` : t);
        return `u = ${cut(c.re)}, v = ${cut(c.im)}`;
      },
      onPick: (x0, y0, live) => this.opts.onPick?.(x0, y0, live),
      home: () => this.opts.home?.(),
    });
    listenPinch(
      {
        cv: this.cv,
        state: () => ({ float: { ...this.view }, deep: this.deep }),
        propose: (op, how, commit) => this.propose(op, how, commit),
      },
      this.pinchStop.signal,
    );
  }

  /** Presents so far (the browser bench counts them per second). */
  get presents(): number {
    return this.presenter.presents;
  }

  get current(): FractalView {
    return { ...this.view };
  }
  /** The exact view while past float64, else null. */
  get exact(): DeepView | null {
    return this.deep;
  }

  /** Takes a palette without rendering; true when it differs from the one shown. */
  setPaletteQuiet(name: PaletteName, smooth: boolean): boolean {
    const changed = name !== this.palName || smooth !== this.smooth;
    this.palName = name;
    this.smooth = smooth;
    return changed;
  }

  setPalette(name: PaletteName, smooth: boolean): void {
    this.palName = name;
    this.smooth = smooth;
    this.render(this.view);
  }

  private setState(s: string): void {
    this.state = s;
    this.element.dataset.state = s;
  }

  /** Renders a view (cancels whatever was rendering); `deep` past float64. Problems are shown, not thrown. */
  render(v: FractalView, deep: DeepView | null = null): void {
    const problem = deep ? null : viewProblem(v, { maxSide: 2048, maxPixels: 2048 * 2048 });
    if (problem) {
      this.scheduler.cancel();
      this.status.textContent = `Not drawn: ${problem}.`;
      this.status.classList.add('bad');
      this.setState('invalid');
      return;
    }
    this.status.classList.remove('bad');
    const resized = v.width !== this.view.width || v.height !== this.view.height;
    this.view = { ...v };
    this.deep = deep ? { ...deep } : null;
    if (resized || this.fb.width !== v.width || this.fb.height !== v.height) {
      this.fb = new Framebuffer(v.width, v.height).clear(0xff202020);
      this.counts = new Uint32Array(v.width * v.height);
      this.nu = new Float32Array(v.width * v.height);
      this.presenter.clear();
      this.cv.setFramebuffer(this.fb);
    }
    this.pal = palette(this.palName, v.m);
    this.doneCounts = null;
    this.setState('rendering');
    this.status.textContent = 'rendering…';
    delete this.element.dataset.pass;
    if (deep)
      this.element.dataset.limit = 'float64'; // past float64: drawn by perturbation
    else delete this.element.dataset.limit;
    if (deep) {
      // the reference orbit first (BigInt, in a worker), then the tiles by perturbation from it
      this.status.textContent = referenceStatus(deep);
      this.refWorker ??= referenceWorker();
      const want = { ...deep };
      this.scheduler.cancel();
      const current = () => this.deep !== null && JSON.stringify(this.deep) === JSON.stringify(want);
      this.refWorker.compute(
        want,
        (ref, ms) => current() && this.renderTiles(v, { view: want, ref, ms }),
        (n) => current() && (this.status.textContent = referenceStatus(want, n)), // a long orbit says how far it is
      );
      return;
    }
    this.renderTiles(v, null);
  }

  private renderTiles(v: FractalView, deep: { view: DeepView; ref: DeepReference; ms: number } | null): void {
    const tileFb = { w: 0, h: 0, color: new Uint32Array(0) };
    const smooth = this.smooth; // deep views too: |z| at the escape comes out of the perturbation loop
    let skipped = 0; // iterations the deep tiles jumped (BLA)
    this.scheduler.render(this.view, {
      smooth,
      coarseStep: 8,
      deep: deep ? { view: deep.view, ref: deep.ref } : undefined,
      onTile: (res) => {
        const { tile } = res;
        if (res.step === 1) skipped += res.skipped ?? 0; // the preview's jumps are no part of the frame's iterations
        if (res.step > 1 && !this.element.dataset.pass) {
          this.element.dataset.pass = 'preview'; // the coarse pass (one pixel per 8 × 8 block) is coming in
          if (deep) this.status.textContent = deepPreviewStatus(deep.view);
        }
        const n = tile.w * tile.h;
        if (tileFb.color.length < n) tileFb.color = new Uint32Array(n);
        const col = tileFb.color.subarray(0, n);
        if (smooth && res.smooth) colorizeSmooth(res.smooth, this.pal, col);
        else colorize(res.counts, this.pal, col);
        placeTile(this.fb.color, v.width, v.height, tile, col);
        if (res.step === 1) {
          placeTile(this.counts, v.width, v.height, tile, res.counts);
          if (res.smooth) placeTile(this.nu, v.width, v.height, tile, res.smooth);
        }
        this.presenter.markDirty(tile);
      },
      onDone: (s) => {
        this.doneCounts = this.counts;
        this.presenter.presentNow(); // the finished image is on the canvas before the state says 'done'
        const it = s.iterations >= 1e6 ? `${(s.iterations / 1e6).toFixed(1)} M` : `${Math.round(s.iterations / 1e3)} k`;
        this.status.textContent = `${v.width}×${v.height} in ${Math.round(s.ms)} ms on ${this.scheduler.size} worker${this.scheduler.size > 1 ? 's' : ''} (${s.tiles} tiles, ${it} iterations of the procedure)`;
        if (deep)
          this.status.textContent =
            deepDoneStatus(deep.view, deep.ref, deep.ms, skipped / Math.max(1, s.iterations)) + this.status.textContent;
        else if (float64Exhausted(v)) {
          this.status.textContent +=
            '. Beyond float64: neighbouring pixels here share a point, so the blocks are a precision limit, not the set.';
          this.status.classList.add('bad');
          this.element.dataset.limit = 'float64';
        }
        this.element.dataset.pass = 'full';
        this.setState('done');
        this.opts.onRendered?.();
      },
    });
  }

  private drawOverlay(o: CanvasRenderingContext2D): void {
    const r = this.gestures.rect();
    if (r) {
      const [a, b] = this.cv.toCss(r[0], r[1]);
      const [c, d] = this.cv.toCss(r[2], r[3]);
      o.strokeStyle = '#fff';
      o.lineWidth = 1.5;
      o.setLineDash([5, 4]);
      o.strokeRect(Math.min(a, c) + 0.5, Math.min(b, d) + 0.5, Math.abs(c - a), Math.abs(d - b));
      o.setLineDash([]);
    }
    this.opts.overlay?.(o, this.cv, this.view);
    // the centre, which Enter picks and + / − zoom about: only while the keyboard is used here
    if (this.gestures.keyboard) drawKeyboardCursor(o, this.cv, Math.floor(this.view.width / 2), Math.floor(this.view.height / 2));
  }

  /** Redraws the overlay only (a moved marker). */
  refreshOverlay(): void {
    this.cv.drawOverlay();
  }

  /** A gesture's new view (fractal/deep/gestures.ts), handed to onView. */
  private propose(op: GestureOp, how: ViewChange, commit: boolean): void {
    if (op.op === 'restore') return this.opts.onView(op.from.float, op.from.deep, how, commit);
    if (op.op === 'home') return this.opts.onView(op.view, null, how, commit);
    const next = gestureView(op, op.op === 'pan' ? op.from : { float: this.view, deep: this.deep });
    if (next) this.opts.onView(next.float, next.deep, how, commit);
  }

  dispose(): void {
    this.presenter.clear();
    this.gestures.dispose();
    this.pinchStop.abort();
    this.presenter.cancel();
    this.scheduler.dispose();
    this.refWorker?.dispose();
  }
}
