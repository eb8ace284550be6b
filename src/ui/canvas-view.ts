// Shows a Framebuffer on a canvas through one putImageData, at an integer zoom with crisp pixels,
// an optional pixel grid, pointer → pixel mapping in window coordinates (y up) and PNG export.
import { Framebuffer } from '../raster/framebuffer.ts';
import { h, button } from './dom.ts';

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
}

/** The largest side of a zoomed view in CSS pixels: larger views cost hundreds of MB of canvas. */
export const MAX_VIEW_PX = 4096;

export class CanvasView {
  readonly element: HTMLDivElement;
  readonly canvas: HTMLCanvasElement;
  /** Overlay in CSS pixels (already scaled for the device pixel ratio); redrawn by `drawOverlay`. */
  readonly overlayCanvas: HTMLCanvasElement;
  readonly coords: HTMLSpanElement;
  private ctx: CanvasRenderingContext2D;
  private octx: CanvasRenderingContext2D;
  private image: ImageData | null = null;
  private fb: Framebuffer;
  private zoomValue: number;
  private gridOn: boolean;
  private overlayFns: ((ctx: CanvasRenderingContext2D, view: CanvasView) => void)[] = [];
  private readonly opts: CanvasViewOptions;
  private zoomSelect: HTMLSelectElement | null = null;
  private gridBox: HTMLInputElement | null = null;

  constructor(fb: Framebuffer, opts: CanvasViewOptions = {}) {
    this.fb = fb;
    this.opts = opts;
    this.zoomValue = Math.min(Math.max(1, Math.floor(MAX_VIEW_PX / Math.max(fb.width, fb.height))), Math.max(1, Math.round(opts.zoom ?? 1)));
    this.gridOn = opts.grid ?? false;
    this.canvas = h('canvas', { class: 'fb', 'aria-label': opts.label ?? 'image', role: 'img', tabindex: 0 });
    this.overlayCanvas = h('canvas', { class: 'fb-overlay', 'aria-hidden': 'true' });
    this.ctx = this.canvas.getContext('2d')!;
    this.octx = this.overlayCanvas.getContext('2d')!;
    this.coords = h('span', { class: 'coords', text: '\u00a0' });
    const stack = h('div', { class: 'fb-stack' }, this.canvas, this.overlayCanvas);
    const bar = h('div', { class: 'fb-bar' });
    if (opts.toolbar !== false) {
      // Zooms that keep the view within MAX_VIEW_PX per side (the overlay canvas is that size × dpr).
      const fits = (z: number) => z === 1 || Math.max(fb.width, fb.height) * z <= MAX_VIEW_PX;
      const zooms = (opts.zooms ?? [1, 2, 3, 4, 6, 8, 12, 16]).filter(fits);
      const zs = h('select', { 'aria-label': 'zoom', class: 'zoom' });
      for (const z of zooms) zs.append(h('option', { value: String(z), text: `${z}×` }));
      if (!zooms.includes(this.zoomValue)) zs.append(h('option', { value: String(this.zoomValue), text: `${this.zoomValue}×` }));
      zs.value = String(this.zoomValue);
      zs.addEventListener('change', () => this.setZoom(Number(zs.value)));
      this.zoomSelect = zs;
      const gb = h('input', { type: 'checkbox', 'aria-label': 'pixel grid' });
      gb.checked = this.gridOn;
      gb.addEventListener('change', () => this.setGrid(gb.checked));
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
    this.layout();
  }

  get framebuffer(): Framebuffer {
    return this.fb;
  }
  get zoom(): number {
    return this.zoomValue;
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
  }
  setGrid(on: boolean): void {
    this.gridOn = on;
    if (this.gridBox) this.gridBox.checked = on;
    this.drawOverlay();
  }

  /** Adds a layer drawn over the pixels after each present (handles, labels, markers). */
  addOverlay(fn: (ctx: CanvasRenderingContext2D, view: CanvasView) => void): void {
    this.overlayFns.push(fn);
  }

  private layout(): void {
    const { width, height } = this.fb;
    const z = this.zoomValue;
    const dpr = typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1;
    this.canvas.width = width;
    this.canvas.height = height;
    for (const c of [this.canvas, this.overlayCanvas]) {
      c.style.width = `${width * z}px`;
      c.style.height = `${height * z}px`;
    }
    this.overlayCanvas.width = Math.round(width * z * dpr);
    this.overlayCanvas.height = Math.round(height * z * dpr);
    this.octx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.present();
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
    const o = this.octx;
    const z = this.zoomValue;
    o.clearRect(0, 0, this.fb.width * z, this.fb.height * z);
    if (this.gridOn && z >= 4) {
      o.strokeStyle = 'rgba(128,128,128,0.35)';
      o.lineWidth = 1;
      o.beginPath();
      for (let x = 0; x <= this.fb.width; x++) { o.moveTo(x * z + 0.5, 0); o.lineTo(x * z + 0.5, this.fb.height * z); }
      for (let y = 0; y <= this.fb.height; y++) { o.moveTo(0, y * z + 0.5); o.lineTo(this.fb.width * z, y * z + 0.5); }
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
    const z = this.zoomValue;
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
    c.toBlob((blob) => {
      if (!blob) return;
      const url = URL.createObjectURL(blob);
      const a = h('a', { href: url, download: name });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    }, 'image/png');
  }
}
