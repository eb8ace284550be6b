// One explorable fractal view: a CanvasView filled tile by tile from Web Workers (coarse pass
// first, cancelled when the view changes), wheel zoom about the cursor, drag to pan, shift-drag a
// rectangle to zoom into it, click to pick a point. Pure view arithmetic lives in src/fractal/view.ts.
import {
  TileScheduler,
  placeTile,
  palette,
  colorize,
  colorizeSmooth,
  zoomAbout,
  panBy,
  zoomToRect,
  float64Exhausted,
  planePoint,
  viewProblem,
  type FractalView,
  type PaletteName,
  type TileResult,
  type TileWorker,
} from '../../fractal/index.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { drawKeyboardCursor } from '../../ui/canvas-keys.ts';
import { h } from '../../ui/dom.ts';
import { attachDrag } from '../../ui/drag.ts';

export function webWorker(onError?: (message: string) => void): TileWorker {
  const w = new Worker(new URL('../../fractal/worker.ts', import.meta.url), { type: 'module' });
  w.onerror = (e) => {
    e.preventDefault();
    onError?.(`a render worker failed (${e.message || 'it could not be loaded'}); reload the page`);
  };
  return {
    post: (req) => w.postMessage(req),
    onResult: (fn) => {
      w.onmessage = (e: MessageEvent<TileResult>) => fn(e.data);
    },
    terminate: () => w.terminate(),
  };
}

export function workerCount(): number {
  const n = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency : 2;
  return Math.max(1, Math.min(16, n || 2));
}

export type ViewChange = 'zoom' | 'pan' | 'rect' | 'live-pan';

export interface PanelOptions {
  label: string;
  /** A view change from a gesture; `commit` false while a drag is still going on. */
  onView(v: FractalView, how: ViewChange, commit: boolean): void;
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
  private pal: Uint32Array;
  private palName: PaletteName;
  private smooth: boolean;
  private presentPending = 0;
  private readonly abort = new AbortController(); // ends the drag helper's listeners
  private drag: { x: number; y: number; fx: number; fy: number; start: FractalView; rect: boolean; moved: boolean } | null = null;
  private rectEnd: [number, number] | null = null;
  private wheelTimer = 0;
  private wheelGesture = false;
  private livePan = 0;
  private pendingPan: FractalView | null = null;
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
    this.listen();
  }

  get current(): FractalView {
    return { ...this.view };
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

  /** Renders a view (cancels whatever was rendering). Problems are shown, not thrown. */
  render(v: FractalView): void {
    const problem = viewProblem(v, { maxSide: 2048, maxPixels: 2048 * 2048 });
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
    if (resized || this.fb.width !== v.width || this.fb.height !== v.height) {
      this.fb = new Framebuffer(v.width, v.height).clear(0xff202020);
      this.counts = new Uint32Array(v.width * v.height);
      this.nu = new Float32Array(v.width * v.height);
      this.cv.setFramebuffer(this.fb);
    }
    this.pal = palette(this.palName, v.m);
    this.doneCounts = null;
    this.setState('rendering');
    this.status.textContent = 'rendering…';
    const tileFb = { w: 0, h: 0, color: new Uint32Array(0) };
    const smooth = this.smooth;
    this.scheduler.render(this.view, {
      smooth,
      coarseStep: 8,
      onTile: (res) => {
        const { tile } = res;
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
        this.schedulePresent();
      },
      onDone: (s) => {
        this.doneCounts = this.counts;
        cancelAnimationFrame(this.presentPending);
        this.presentPending = 0;
        this.cv.present(); // the finished image is on the canvas before the state says 'done'
        const it = s.iterations >= 1e6 ? `${(s.iterations / 1e6).toFixed(1)} M` : `${Math.round(s.iterations / 1e3)} k`;
        this.status.textContent = `${v.width}×${v.height} in ${Math.round(s.ms)} ms on ${this.scheduler.size} worker${this.scheduler.size > 1 ? 's' : ''} (${s.tiles} tiles, ${it} iterations of the procedure)`;
        if (float64Exhausted(v)) {
          this.status.textContent +=
            '. Beyond float64: neighbouring pixels here share a point, so the blocks are a precision limit, not the set.';
          this.status.classList.add('bad');
          this.element.dataset.limit = 'float64';
        }
        this.setState('done');
        this.opts.onRendered?.();
      },
    });
  }

  private schedulePresent(): void {
    if (this.presentPending) return;
    this.presentPending = requestAnimationFrame(() => {
      this.presentPending = 0;
      this.cv.present();
    });
  }

  private drawOverlay(o: CanvasRenderingContext2D): void {
    if (this.drag?.rect && this.rectEnd) {
      const r = this.aspectRect(this.drag.fx, this.drag.fy, this.rectEnd[0], this.rectEnd[1]);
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
    if (this.keyboard) drawKeyboardCursor(o, this.cv, Math.floor(this.view.width / 2), Math.floor(this.view.height / 2));
  }
  /** The canvas has the focus from the keyboard (Tab or a key), not from a click. */
  private keyboard = false;

  /** Redraws the overlay only (a moved marker). */
  refreshOverlay(): void {
    this.cv.drawOverlay();
  }

  /** A gesture's new view, unless float64 has run out there. */
  private propose(v: FractalView, how: ViewChange, commit: boolean): void {
    if (!(Math.max(v.uMax - v.uMin, v.vMax - v.vMin) <= 1e6)) return; // zoomed far out: nothing more to see
    if (float64Exhausted(v)) {
      this.status.textContent =
        'Zoom limit: here neighbouring pixels would map to the same float64 number (the pixel step is below 16 units in the last place), so the image would turn blocky. This is as deep as double precision goes.';
      this.status.classList.add('bad');
      this.element.dataset.limit = 'float64';
      return;
    }
    delete this.element.dataset.limit;
    this.opts.onView(v, how, commit);
  }

  /** The rectangle of a shift-drag, widened to the view's aspect so that the area is not stretched. */
  private aspectRect(fx0: number, fy0: number, fx1: number, fy1: number): [number, number, number, number] {
    let w = Math.abs(fx1 - fx0),
      hh = Math.abs(fy1 - fy0);
    const aspect = this.view.width / this.view.height;
    if (w / Math.max(hh, 1e-9) < aspect) w = hh * aspect;
    else hh = w / aspect;
    const cx = (fx0 + fx1) / 2,
      cy = (fy0 + fy1) / 2;
    return [cx - w / 2, cy - hh / 2, cx + w / 2, cy + hh / 2];
  }

  private listen(): void {
    const c = this.cv.canvas;
    c.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const p = this.cv.toPixel(e);
        const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
        const factor = Math.exp(Math.max(-300, Math.min(300, dy)) * 0.002);
        // one history entry per wheel gesture: the first event pushes, the ones that follow replace
        this.propose(zoomAbout(this.view, p.fx, p.fy, factor), 'zoom', !this.wheelGesture);
        this.wheelGesture = true;
        clearTimeout(this.wheelTimer);
        this.wheelTimer = window.setTimeout(() => (this.wheelGesture = false), 400);
      },
      { passive: false },
    );
    c.addEventListener('pointermove', (e) => {
      const p = this.cv.toPixel(e);
      const [u, w] = planePoint(this.view, p.fx, p.fy);
      this.coords.textContent = p.inside ? `x0 = ${p.x}, y0 = ${p.y}   u = ${u.toPrecision(8)}, v = ${w.toPrecision(8)}` : '\u00a0';
      if (!this.drag && e.altKey && p.inside) this.opts.onPick?.(p.x, p.y, true);
    });
    type Gesture = NonNullable<typeof this.drag>;
    attachDrag<Gesture>(c, {
      signal: this.abort.signal,
      cursor: { idle: 'crosshair', grabbing: (d) => (d.rect ? 'crosshair' : 'grabbing') },
      grab: ({ event: e }) => {
        const p = this.cv.toPixel(e);
        this.drag = { x: e.clientX, y: e.clientY, fx: p.fx, fy: p.fy, start: { ...this.view }, rect: e.shiftKey, moved: false };
        this.rectEnd = null;
        return this.drag;
      },
      move: (d, { event: e }) => {
        const p = this.cv.toPixel(e);
        if (!d.moved && Math.hypot(e.clientX - d.x, e.clientY - d.y) < 4) return;
        d.moved = true;
        if (d.rect) {
          this.rectEnd = [p.fx, p.fy];
          this.cv.drawOverlay();
        } else {
          // pan live, at most once per frame; the history entry is written on release
          this.pendingPan = panBy(d.start, p.fx - d.fx, p.fy - d.fy);
          if (!this.livePan)
            this.livePan = requestAnimationFrame(() => {
              this.livePan = 0;
              if (this.pendingPan && this.drag) this.propose(this.pendingPan, 'live-pan', false);
            });
        }
      },
      end: (d, { event: e }, cancelled) => {
        this.drag = null;
        const p = this.cv.toPixel(e);
        if (cancelled) {
          // the browser took the gesture: the view goes back to where the drag began
          this.rectEnd = null;
          this.cv.drawOverlay();
          if (d.moved && !d.rect) this.propose(d.start, 'pan', false);
          return;
        }
        if (!d.moved) {
          if (p.inside) this.opts.onPick?.(p.x, p.y, false);
          return;
        }
        if (d.rect) {
          const r = this.aspectRect(d.fx, d.fy, p.fx, p.fy);
          this.rectEnd = null;
          this.cv.drawOverlay();
          const v = zoomToRect(this.view, r[0], r[1], r[2], r[3]);
          if (v) this.propose(v, 'rect', true);
        } else {
          this.propose(panBy(d.start, p.fx - d.fx, p.fy - d.fy), 'pan', true);
        }
      },
    });
    // keyboard: + / − zoom about the centre, arrows pan by a tenth of the view (Shift: half),
    // Enter picks the centre, R / Home back to the example; the centre is marked while in use
    c.parentElement?.classList.add('kb-canvas');
    const setKeyboard = (on: boolean) => {
      if (on !== this.keyboard) {
        this.keyboard = on;
        this.cv.drawOverlay();
      }
    };
    c.addEventListener('focus', () => {
      let v = false;
      try {
        v = c.matches(':focus-visible');
      } catch {
        v = false;
      }
      setKeyboard(v);
    });
    c.addEventListener('blur', () => setKeyboard(false));
    c.addEventListener('pointerdown', () => setKeyboard(false));
    c.addEventListener('keydown', (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return; // Ctrl + / − is the browser's zoom
      const { width: w, height: hh } = this.view;
      const f = e.shiftKey ? 2 : 10;
      const pan = (dx: number, dy: number) => this.propose(panBy(this.view, dx, dy), 'pan', true);
      switch (e.key) {
        case '+':
        case '=':
          this.propose(zoomAbout(this.view, w / 2, hh / 2, 0.8), 'zoom', true);
          break;
        case '-':
        case '_':
          this.propose(zoomAbout(this.view, w / 2, hh / 2, 1.25), 'zoom', true);
          break;
        case 'ArrowLeft':
          pan(w / f, 0);
          break; // the content moves right: we look further left
        case 'ArrowRight':
          pan(-w / f, 0);
          break;
        case 'ArrowUp':
          pan(0, -hh / f);
          break;
        case 'ArrowDown':
          pan(0, hh / f);
          break;
        case 'Enter':
          this.opts.onPick?.(Math.floor(w / 2), Math.floor(hh / 2), false);
          break;
        case 'r':
        case 'R':
        case 'Home': {
          const v = this.opts.home?.();
          if (!v) return;
          this.propose(v, 'zoom', true);
          break;
        }
        default:
          return;
      }
      e.preventDefault();
      setKeyboard(true);
    });
    c.addEventListener('pointerleave', () => {
      if (!this.drag) this.coords.textContent = '\u00a0';
    });
  }

  dispose(): void {
    this.abort.abort();
    cancelAnimationFrame(this.presentPending);
    cancelAnimationFrame(this.livePan);
    clearTimeout(this.wheelTimer);
    this.scheduler.dispose();
  }
}
