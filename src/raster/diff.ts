// Pixel-by-pixel comparison of two framebuffers of one size (ours against WebGL's read-back).
import { Framebuffer, windowRow } from './framebuffer.ts';
import { rgba } from './color.ts';

export interface DiffResult {
  /** Pixels where some channel differs by more than the tolerance. */
  count: number;
  /** count / (width·height). */
  share: number;
  /** Largest channel difference seen (0–255). */
  maxDelta: number;
  /** Window coordinates of the differing pixels, up to `listLimit`. */
  pixels: [number, number][];
}

/**
 * Compares colour channels (RGB; alpha too when `alpha` is set). A pixel differs when a channel
 * differs by more than `tolerance` (0 = exact). Writes a difference image into `out` when given:
 * differing pixels in `mark`, others as a faint grey of the first image.
 */
export function diffFramebuffers(
  a: Framebuffer,
  b: Framebuffer,
  options: { tolerance?: number; alpha?: boolean; out?: Framebuffer; mark?: number; listLimit?: number } = {},
): DiffResult {
  if (a.width !== b.width || a.height !== b.height)
    throw new RangeError(`cannot compare ${a.width}×${a.height} with ${b.width}×${b.height}`);
  const tol = options.tolerance ?? 0;
  const mark = options.mark ?? rgba(255, 0, 255);
  const limit = options.listLimit ?? 10000;
  const pa = a.bytes,
    pb = b.bytes;
  const out = options.out?.color;
  const channels = options.alpha ? 4 : 3;
  let count = 0,
    maxDelta = 0;
  const pixels: [number, number][] = [];
  for (let i = 0, n = a.width * a.height; i < n; i++) {
    let d = 0;
    for (let ch = 0; ch < channels; ch++) d = Math.max(d, Math.abs(pa[i * 4 + ch] - pb[i * 4 + ch]));
    if (d > maxDelta) maxDelta = d;
    if (d > tol) {
      count++;
      if (out) out[i] = mark;
      if (pixels.length < limit) {
        const row = Math.floor(i / a.width);
        pixels.push([i - row * a.width, windowRow(a.height, row)]);
      }
    } else if (out) {
      const g = (pa[i * 4] + pa[i * 4 + 1] + pa[i * 4 + 2]) / 3;
      const v = 200 + (g * 55) / 255;
      out[i] = rgba(v, v, v);
    }
  }
  return { count, share: count / (a.width * a.height), maxDelta, pixels };
}

export interface LineComparison {
  /** Pixels where our line and WebGL's differ. */
  count: number;
  oursOnly: [number, number][];
  glOnly: [number, number][];
}

/** Compares two buffers drawn white on transparent, `ours` and WebGL's `gl`: which pixels only one of them has. */
export function compareLines(ours: Framebuffer, gl: Framebuffer): LineComparison {
  const d = diffFramebuffers(ours, gl, { alpha: true, tolerance: 127 });
  const oursOnly: [number, number][] = [],
    glOnly: [number, number][] = [];
  for (const [x, y] of d.pixels) (ours.getPixel(x, y) >>> 24 > 127 ? oursOnly : glOnly).push([x, y]);
  return { count: d.count, oursOnly, glOnly };
}
