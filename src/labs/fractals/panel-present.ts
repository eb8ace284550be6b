// Presenting a panel's tiles: a tile placed in the framebuffer goes to the canvas at the next
// animation frame, with the other tiles that came before it. A present copies only those tiles
// (putImageData of their rectangles from an ImageData over the framebuffer's bytes) and leaves the
// overlay alone: at 2048 × 2048 a whole-canvas copy and overlay clear per tile kept the main thread busy.
import type { Tile } from '../../fractal/index.ts';
import type { Framebuffer } from '../../raster/framebuffer.ts';

/** Canvas pixels per millisecond between two presents (see markDirty). */
const PIXELS_PER_MS = 65536;

export class TilePresenter {
  private pending = 0;
  /** The pixels as an ImageData over the framebuffer's own bytes (no copy per present). */
  private image: ImageData | null = null;
  /** Tiles placed since the last present (window coordinates, y up). */
  private dirty: Tile[] = [];
  private lastPresent = -Infinity;
  /** Presents so far (the browser bench counts them per second). */
  presents = 0;

  constructor(
    private readonly canvas: () => HTMLCanvasElement,
    private readonly fb: () => Framebuffer,
  ) {}

  /** A tile was placed in the framebuffer: present it soon. */
  markDirty(tile: Tile): void {
    this.dirty.push(tile);
    if (this.dirty.length > 32) this.dirty = [boundingTile(this.dirty)];
    if (this.pending) return;
    // a large canvas costs the compositor a copy of all of it per present: space those out
    // (2048 × 2048: about 15 a second; 600 × 600: every frame)
    const fb = this.fb();
    const gap = (fb.width * fb.height) / PIXELS_PER_MS - (performance.now() - this.lastPresent);
    const frame = () => (this.pending = requestAnimationFrame(() => this.presentNow()));
    if (gap <= 0) frame();
    else this.pending = -window.setTimeout(frame, gap);
  }

  /** Forgets the tiles not presented yet (a new framebuffer, or the panel going away). */
  clear(): void {
    this.dirty = [];
  }

  cancel(): void {
    if (this.pending > 0) cancelAnimationFrame(this.pending);
    else if (this.pending < 0) clearTimeout(-this.pending);
    this.pending = 0;
  }

  /** Copies the tiles placed since the last present to the canvas, now. */
  presentNow(): void {
    this.cancel();
    this.lastPresent = performance.now();
    if (this.dirty.length === 0) return;
    const fb = this.fb();
    if (!this.image || this.image.data !== fb.bytes) {
      this.image = new ImageData(fb.bytes as Uint8ClampedArray<ArrayBuffer>, fb.width, fb.height);
    }
    const ctx = this.canvas().getContext('2d')!;
    for (const t of this.dirty) ctx.putImageData(this.image, 0, 0, t.x, fb.height - t.y - t.h, t.w, t.h);
    this.dirty = [];
    this.presents++;
  }
}

/** The smallest tile holding all of them. */
function boundingTile(tiles: Tile[]): Tile {
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const t of tiles) {
    x0 = Math.min(x0, t.x);
    y0 = Math.min(y0, t.y);
    x1 = Math.max(x1, t.x + t.w);
    y1 = Math.max(y1, t.y + t.h);
  }
  return { x: x0, y: y0, w: x1 - x0, h: y1 - y0 };
}
