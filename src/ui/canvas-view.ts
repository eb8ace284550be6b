// Shows a Framebuffer on a canvas through one putImageData, at an integer zoom with crisp pixels,
// an optional pixel grid, pointer → pixel mapping in window coordinates (y up) and PNG export.
// The pixels are one canvas of the framebuffer's size scaled by CSS, so a zoom costs no memory;
// the overlay (handles, labels, grid) is drawn at the device's resolution, so at a high zoom it
// covers only the part of the view that is on screen and follows the scrolling.
import { Framebuffer } from '../raster/framebuffer.ts';
import { h, button } from './dom.ts';
import { download } from './download.ts';
import { WindowedOverlay, devicePixels } from './canvas-overlay.ts';
import { clearOfStickyBars } from './sticky.ts';
import { sizeCanvas } from '../gl/canvas-size.ts';

export interface PixelPoint {
  /** Pixel column, 0 at the left. */
  x: number;
  /** Pixel row in window coordinates, 0 at the bottom. */
  y: number;
  /** Continuous window coordinates (pixel (x, y) covers [x, x+1) × [y, y+1)). */
  fx: number;
  fy: number;
  /** Inside the framebuffer. */
  inside: boolean;
}

export interface CanvasViewOptions {
  zoom?: number;
  grid?: boolean;
  /** Accessible name of the canvas. */
  label?: string;
  /** File name for PNG export. */
  exportName?: string;
  /** Show the zoom / grid / export toolbar. */
  toolbar?: boolean;
  zooms?: number[];
  /**
   * The part of the picture to keep on screen when the user changes the zoom, as pixel corners
   * [x0, y0, x1, y1] in window coordinates (the line's end points, the polygon's box), or null.
   * Without it a zoom change keeps the scroll position.
   */
  keepInView?: () => readonly [number, number, number, number] | null;
  /** Told when the user picks another zoom in the toolbar (pages keep it in their parameters). */
  onZoom?: (zoom: number) => void;
  /** Told when the user switches the pixel grid in the toolbar. */
  onGrid?: (on: boolean) => void;
}

/**
 * The largest side of a zoomed view in CSS pixels. The view itself is CSS-scaled (no memory per
 * zoom); this keeps the page's layout sane. 16× of the 400 × 250 line canvas is 6400 pixels wide.
 */
const MAX_VIEW_PX = 8192;

export class CanvasView {
  readonly element: HTMLDivElement;
  readonly canvas: HTMLCanvasElement;
  /** Overlay in CSS pixels (already scaled for the device pixel ratio); redrawn by `drawOverlay`. */
  readonly overlayCanvas: HTMLCanvasElement;
  readonly coords: HTMLSpanElement;
  private ctx: CanvasRenderingContext2D;
  private image: ImageData | null = null;
  private fb: Framebuffer;
  private zoomValue: number;
  /** CSS pixels per pixel as shown: the zoom, or less where the view shrinks to a narrow box (canvas-size.ts). */
  private scaleValue = 1;
  private gridOn: boolean;
  private overlayFns: ((ctx: CanvasRenderingContext2D, view: CanvasView) => void)[] = [];
  private watchers: ((view: CanvasView) => void)[] = [];
  private readonly opts: CanvasViewOptions;
  private zoomSelect: HTMLSelectElement | null = null;
  private gridBox: HTMLInputElement | null = null;
  private readonly stack: HTMLDivElement;
  private readonly overlay: WindowedOverlay;

  constructor(fb: Framebuffer, opts: CanvasViewOptions = {}) {
    this.fb = fb;
    this.opts = opts;
    this.zoomValue = Math.min(
      Math.max(1, Math.floor(MAX_VIEW_PX / Math.max(fb.width, fb.height))),
      Math.max(1, Math.round(opts.zoom ?? 1)),
    );
    this.gridOn = opts.grid ?? false;
    this.canvas = h('canvas', { class: 'fb', 'aria-label': opts.label ?? 'image', role: 'img', tabindex: 0 });
    this.overlayCanvas = h('canvas', { class: 'fb-overlay', 'aria-hidden': 'true' });
    this.ctx = this.canvas.getContext('2d')!;
    this.coords = h('span', { class: 'coords', text: '\u00a0' });
    const stack = h('div', { class: 'fb-stack' }, this.canvas, this.overlayCanvas);
    this.stack = stack;
    this.overlay = new WindowedOverlay(this.overlayCanvas, this.canvas, stack, () => this.drawOverlay());
    const bar = h('div', { class: 'fb-bar' });
    if (opts.toolbar !== false) {
      // Zooms that keep the view within MAX_VIEW_PX per side (the overlay canvas is that size × dpr).
      const fits = (z: number) => z === 1 || Math.max(fb.width, fb.height) * z <= MAX_VIEW_PX;
      const zooms = (opts.zooms ?? [1, 2, 3, 4, 6, 8, 12, 16]).filter(fits);
      const zs = h('select', { 'aria-label': 'zoom', class: 'zoom' });
      for (const z of zooms) zs.append(h('option', { value: String(z), text: `${z}×` }));
      if (!zooms.includes(this.zoomValue)) zs.append(h('option', { value: String(this.zoomValue), text: `${this.zoomValue}×` }));
      zs.value = String(this.zoomValue);
      zs.addEventListener('change', () => {
        this.setZoom(Number(zs.value));
        this.keepInView();
        opts.onZoom?.(this.zoomValue);
      });
      this.zoomSelect = zs;
      const gb = h('input', { type: 'checkbox', 'aria-label': 'pixel grid' });
      gb.checked = this.gridOn;
      gb.addEventListener('change', () => {
        this.setGrid(gb.checked);
        opts.onGrid?.(gb.checked);
      });
      this.gridBox = gb;
      bar.append(
        h('label', { class: 'field' }, h('span', { text: 'zoom' }), zs),
        h('label', { class: 'check' }, gb, h('span', { text: 'grid' })),
        button('PNG', () => this.exportPng(), { title: 'save this view as a PNG file', class: 'small' }),
      );
    }
    bar.append(this.coords);
    this.element = h('div', { class: 'canvas-view' }, stack, bar);
    this.canvas.addEventListener('pointermove', (e) => this.showCoords(e));
    this.canvas.addEventListener('pointerleave', () => (this.coords.textContent = '\u00a0'));
    // the box's width changes the shown scale: the overlay follows (on a phone turned sideways, say)
    if (typeof ResizeObserver === 'function') new ResizeObserver(() => this.drawOverlay()).observe(this.canvas);
    this.layout();
  }

  get framebuffer(): Framebuffer {
    return this.fb;
  }
  get zoom(): number {
    return this.zoomValue;
  }
  /** CSS pixels per framebuffer pixel as shown (overlays draw and hit-test at this scale). */
  get scale(): number {
    return this.scaleValue;
  }
  get grid(): boolean {
    return this.gridOn;
  }
  /** Told whenever the zoom or the grid changes (by the toolbar or by setZoom / setGrid): views that follow this one. */
  watch(fn: (view: CanvasView) => void): void {
    this.watchers.push(fn);
  }

  setFramebuffer(fb: Framebuffer): void {
    this.fb = fb;
    this.image = null;
    this.layout();
  }
  setZoom(z: number): void {
    const most = Math.max(1, Math.floor(MAX_VIEW_PX / Math.max(this.fb.width, this.fb.height)));
    this.zoomValue = Math.min(most, Math.max(1, Math.round(z)));
    if (this.zoomSelect) this.zoomSelect.value = String(this.zoomValue);
    this.layout();
    for (const fn of this.watchers) fn(this);
  }
  setGrid(on: boolean): void {
    this.gridOn = on;
    if (this.gridBox) this.gridBox.checked = on;
    this.drawOverlay();
    for (const fn of this.watchers) fn(this);
  }

  /** Adds a layer drawn over the pixels after each present (handles, labels, markers). */
  addOverlay(fn: (ctx: CanvasRenderingContext2D, view: CanvasView) => void): void {
    this.overlayFns.push(fn);
  }

  private layout(): void {
    const { width, height } = this.fb;
    const z = this.zoomValue;
    this.canvas.width = width;
    this.canvas.height = height;
    sizeCanvas(this.canvas, width, height, z);
    this.measureScale();
    this.overlay.layout(width, height, this.scaleValue);
    this.present();
  }

  /** Reads the shown scale (a narrow box shrinks the view); true when it changed. */
  private measureScale(): boolean {
    const w = this.canvas.isConnected ? this.canvas.getBoundingClientRect().width : 0;
    const s = w > 0 ? w / this.fb.width : this.zoomValue;
    if (s === this.scaleValue) return false;
    this.scaleValue = s;
    // below one device pixel per pixel, nearest-neighbour sampling would drop rows of a thin line
    this.canvas.style.imageRendering = s * devicePixels() < 1 ? 'auto' : '';
    return true;
  }

  /**
   * Scrolls the page (and the box around the view) so that the pixel rectangle [x0, x1] × [y0, y1]
   * (window coordinates) is on screen: all of it when it fits, else its centre.
   */
  reveal(x0: number, y0: number, x1: number, y1: number): void {
    const [ax, ay] = this.toCss(Math.min(x0, x1), Math.max(y0, y1) + 1),
      [bx, by] = this.toCss(Math.max(x0, x1) + 1, Math.min(y0, y1));
    const vw = Math.min(this.stack.clientWidth || Infinity, typeof innerWidth === 'number' ? innerWidth : Infinity);
    const vh = Math.min(this.stack.clientHeight || Infinity, typeof innerHeight === 'number' ? innerHeight : Infinity);
    const fits = bx - ax <= vw && by - ay <= vh;
    const m = h('div', { 'aria-hidden': 'true', style: 'position:absolute;pointer-events:none;visibility:hidden' });
    const [l, t, w, hh] = fits ? [ax, ay, bx - ax, by - ay] : [(ax + bx) / 2 - 1, (ay + by) / 2 - 1, 2, 2];
    Object.assign(m.style, { left: `${l}px`, top: `${t}px`, width: `${w}px`, height: `${hh}px` });
    this.stack.append(m);
    m.scrollIntoView(fits ? { block: 'nearest', inline: 'nearest' } : { block: 'center', inline: 'center' });
    if (fits) clearOfStickyBars(m);
    m.remove();
    if (this.overlay.place()) this.drawOverlay(); // at once, not a frame later
  }

  private keepInView(): void {
    const r = this.opts.keepInView?.();
    if (r) this.reveal(r[0], r[1], r[2], r[3]);
  }

  /** Copies the framebuffer to the canvas (one putImageData) and redraws the overlay. */
  present(): void {
    const { width, height } = this.fb;
    if (!this.image || this.image.width !== width || this.image.height !== height) this.image = new ImageData(width, height);
    this.image.data.set(this.fb.bytes);
    this.ctx.putImageData(this.image, 0, 0);
    this.drawOverlay();
  }

  drawOverlay(): void {
    const ov = this.overlay;
    if (this.measureScale()) ov.layout(this.fb.width, this.fb.height, this.scaleValue);
    else if (ov.windowed) ov.place(); // the page may have scrolled or laid out since
    const o = ov.ctx;
    const z = this.scaleValue;
    o.clearRect(ov.x, ov.y, ov.w, ov.h);
    if (this.gridOn && z >= 4) {
      o.strokeStyle = 'rgba(128,128,128,0.35)';
      o.lineWidth = 1;
      o.beginPath();
      for (let x = 0; x <= this.fb.width; x++) {
        o.moveTo(x * z + 0.5, 0);
        o.lineTo(x * z + 0.5, this.fb.height * z);
      }
      for (let y = 0; y <= this.fb.height; y++) {
        o.moveTo(0, y * z + 0.5);
        o.lineTo(this.fb.width * z, y * z + 0.5);
      }
      o.stroke();
    }
    for (const fn of this.overlayFns) fn(o, this);
  }

  /** Window coordinates of a pointer event (y up), continuous and as a pixel. */
  toPixel(e: { clientX: number; clientY: number }): PixelPoint {
    const r = this.canvas.getBoundingClientRect();
    const fx = ((e.clientX - r.left) / r.width) * this.fb.width;
    const fyDown = ((e.clientY - r.top) / r.height) * this.fb.height;
    const fy = this.fb.height - fyDown;
    const x = Math.floor(fx);
    const y = Math.floor(fy);
    return { x, y, fx, fy, inside: this.fb.inside(x, y) };
  }

  /** CSS position (in the overlay) of a point in continuous window coordinates. */
  toCss(fx: number, fy: number): [number, number] {
    const z = this.scaleValue;
    return [fx * z, (this.fb.height - fy) * z];
  }
  /** CSS position of the centre of pixel (x, y). */
  pixelCentre(x: number, y: number): [number, number] {
    return this.toCss(x + 0.5, y + 0.5);
  }

  private showCoords(e: PointerEvent): void {
    const p = this.toPixel(e);
    this.coords.textContent = p.inside ? `x = ${p.x}, y = ${p.y}` : '\u00a0';
  }

  /** Saves the framebuffer (at its own resolution) as a PNG download. */
  exportPng(name = this.opts.exportName ?? 'icg-lab.png'): void {
    const c = document.createElement('canvas');
    c.width = this.fb.width;
    c.height = this.fb.height;
    const img = new ImageData(this.fb.width, this.fb.height);
    img.data.set(this.fb.bytes);
    c.getContext('2d')!.putImageData(img, 0, 0);
    c.toBlob((blob) => blob && download(name, blob), 'image/png');
  }
}
