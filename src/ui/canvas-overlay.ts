// The overlay canvas of a CanvasView (handles, labels, grid), drawn at the device's resolution.
// When the whole overlay would be too large (a high zoom) it is windowed: it covers only the
// visible part of the view, and is moved and redrawn as the page (or a box around it) scrolls.

/**
 * The most device pixels the overlay canvas gets (64 MB of RGBA). A view whose whole overlay would
 * be larger gets an overlay of the visible part only, moved and redrawn as the page scrolls.
 */
const MAX_OVERLAY_PIXELS = 4096 * 4096;

/** The device pixel ratio, 1 when there is none. */
export function devicePixels(): number {
  return typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1;
}

export class WindowedOverlay {
  readonly ctx: CanvasRenderingContext2D;
  /** The overlay covers [x, x + w) × [y, y + h) of the view, in CSS pixels. */
  x = 0;
  y = 0;
  w = 0;
  h = 0;
  /** Covers only the visible part of the view (and follows the scrolling). */
  windowed = false;
  private W = 0;
  private H = 0;
  private following = false;
  private pending = 0;
  private readonly onScroll = () => {
    if (!this.view.isConnected) {
      this.follow(false);
      return;
    } // the page is gone
    if (!this.pending)
      this.pending = requestAnimationFrame(() => {
        this.pending = 0;
        if (this.place()) this.redraw();
      });
  };

  /**
   * @param canvas the overlay canvas, over `view` inside `stack` (the view's scroll box)
   * @param redraw draws the overlay anew (after it moved on a scroll)
   */
  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly view: HTMLCanvasElement,
    private readonly stack: HTMLDivElement,
    private readonly redraw: () => void,
  ) {
    this.ctx = canvas.getContext('2d')!;
  }

  /** Sizes the overlay for a view of `width` × `height` pixels shown at `zoom`, and places it anew. */
  layout(width: number, height: number, zoom: number): void {
    const dpr = devicePixels();
    this.W = width * zoom;
    this.H = height * zoom;
    this.windowed = width * zoom * dpr * height * zoom * dpr > MAX_OVERLAY_PIXELS;
    this.follow(this.windowed);
    this.w = -1; // place anew
    this.place();
  }

  /** Listens to scrolling (of the page or any box around the view) while the overlay is windowed. */
  private follow(on: boolean): void {
    if (on === this.following || typeof window === 'undefined') return;
    this.following = on;
    const opts = { capture: true, passive: true } as const;
    if (on) {
      window.addEventListener('scroll', this.onScroll, opts);
      window.addEventListener('resize', this.onScroll, opts);
    } else {
      window.removeEventListener('scroll', this.onScroll, opts);
      window.removeEventListener('resize', this.onScroll, opts);
    }
  }

  /** Sizes and places the overlay canvas: the whole view, or (windowed) its visible part. True when it moved. */
  place(): boolean {
    const W = this.W,
      H = this.H;
    let x0 = 0,
      y0 = 0,
      x1 = W,
      y1 = H;
    if (this.windowed) {
      const c = this.view.getBoundingClientRect(),
        s = this.stack.getBoundingClientRect();
      const vw = typeof innerWidth === 'number' ? innerWidth : 1024,
        vh = typeof innerHeight === 'number' ? innerHeight : 768;
      // the visible part: inside the stack's scroll box and inside the window
      const left = Math.max(s.left + this.stack.clientLeft, 0),
        top = Math.max(s.top + this.stack.clientTop, 0);
      const right = Math.min(s.left + this.stack.clientLeft + this.stack.clientWidth, vw),
        bottom = Math.min(s.top + this.stack.clientTop + this.stack.clientHeight, vh);
      x0 = Math.max(0, Math.floor(left - c.left));
      y0 = Math.max(0, Math.floor(top - c.top));
      x1 = Math.min(W, Math.ceil(right - c.left));
      y1 = Math.min(H, Math.ceil(bottom - c.top));
      if (x1 - x0 < 1 || y1 - y0 < 1) {
        x1 = Math.min(W, x0 + 1);
        y1 = Math.min(H, y0 + 1);
      } // off screen: a 1-pixel placeholder
      const dpr = devicePixels(),
        most = Math.floor(Math.sqrt(MAX_OVERLAY_PIXELS) / dpr);
      x1 = Math.min(x1, x0 + most);
      y1 = Math.min(y1, y0 + most); // a window larger than the budget (a huge screen)
    }
    const w = x1 - x0,
      h = y1 - y0;
    if (x0 === this.x && y0 === this.y && w === this.w && h === this.h) return false;
    this.x = x0;
    this.y = y0;
    this.w = w;
    this.h = h;
    const o = this.canvas,
      dpr = devicePixels();
    o.style.left = `${x0}px`;
    o.style.top = `${y0}px`;
    o.style.width = `${w}px`;
    o.style.height = `${h}px`;
    o.width = Math.round(w * dpr);
    o.height = Math.round(h * dpr);
    this.ctx.setTransform(dpr, 0, 0, dpr, -x0 * dpr, -y0 * dpr); // overlay layers draw in view coordinates
    return true;
  }
}
