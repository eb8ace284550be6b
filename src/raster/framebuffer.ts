// The pixel buffer every software renderer draws into. Coordinates are the assignment's window
// coordinates: integer (x, y) names a pixel, origin bottom-left, y up. Rows are stored top-down, as
// canvas ImageData wants them; `index` is the one place where y is flipped.
/**
 * Index of window pixel (0, y), y up, in a width × height buffer stored top row first (as canvas
 * ImageData and `--json` want it). The only y flip: Framebuffer and the fractal frames use it.
 */
export function rowStartOf(width: number, height: number, y: number): number {
  return (height - 1 - y) * width;
}

/** The window row (y up) of storage row r (top row first): rowStartOf undone. */
export function windowRow(height: number, r: number): number {
  return height - 1 - r;
}

export class Framebuffer {
  readonly width: number;
  readonly height: number;
  /** RGBA bytes, top row first (what putImageData takes). */
  readonly bytes: Uint8ClampedArray;
  /** The same memory as one packed colour per pixel (see color.ts). */
  readonly color: Uint32Array;
  /** Optional depth buffer, same indexing as `color`. */
  depth: Float32Array | null;

  constructor(width: number, height: number, options: { depth?: boolean } = {}) {
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1)
      throw new RangeError(`framebuffer size must be whole numbers ≥ 1, not ${width}×${height}`);
    this.width = width;
    this.height = height;
    this.bytes = new Uint8ClampedArray(width * height * 4);
    this.color = new Uint32Array(this.bytes.buffer);
    this.depth = options.depth ? new Float32Array(width * height).fill(Infinity) : null;
  }

  /** Index into `color`/`depth` of window pixel (x, y), y up. The only y flip. */
  index(x: number, y: number): number {
    return rowStartOf(this.width, this.height, y) + x;
  }
  /** Index of the first pixel of window row y (y up); pixels of the row follow with step +1. */
  rowStart(y: number): number {
    return rowStartOf(this.width, this.height, y);
  }
  inside(x: number, y: number): boolean {
    return x >= 0 && y >= 0 && x < this.width && y < this.height;
  }
  clear(c = 0): this {
    this.color.fill(c);
    return this;
  }
  clearDepth(value = Infinity): this {
    if (!this.depth) this.depth = new Float32Array(this.width * this.height);
    this.depth.fill(value);
    return this;
  }
  /** Sets pixel (x, y); pixels outside the buffer are ignored. */
  setPixel(x: number, y: number, c: number): void {
    if (x >= 0 && y >= 0 && x < this.width && y < this.height) this.color[this.index(x, y)] = c;
  }
  /** The colour of pixel (x, y), 0 outside the buffer. */
  getPixel(x: number, y: number): number {
    if (x >= 0 && y >= 0 && x < this.width && y < this.height) return this.color[this.index(x, y)];
    return 0;
  }
  /** All pixels of colour c as [x, y] in window coordinates (for tests and comparisons). */
  pixelsOf(c: number): [number, number][] {
    const out: [number, number][] = [];
    for (let y = 0; y < this.height; y++) {
      const row = this.rowStart(y);
      for (let x = 0; x < this.width; x++) if (this.color[row + x] === c) out.push([x, y]);
    }
    return out;
  }
  /** Pixels whose colour is not c. */
  countNot(c: number): number {
    let n = 0;
    for (let i = 0; i < this.color.length; i++) if (this.color[i] !== c) n++;
    return n;
  }
}
