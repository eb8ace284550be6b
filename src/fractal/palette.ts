// Colour by k (8.3 step 5): a palette is m + 1 packed RGBA colours, entry k for the pixels of
// count k; entry m is the set itself (the sequence did not escape within m iterations). Up to
// m = CYCLE a ramp is spread over 0 … m (figure 8.2's look); past it the ramp goes back and forth
// every CYCLE counts, so that a large m (deep views) still shows bands instead of one colour.
import { rgba } from '../raster/color.ts';

export const PALETTES = ['assignment', 'grey', 'fire', 'bands', 'bw'] as const;
export type PaletteName = (typeof PALETTES)[number];

export const PALETTE_LABELS: Record<PaletteName, string> = {
  assignment: 'assignment (fig. 8.2)',
  grey: 'grey ramp',
  fire: 'fire',
  bands: 'alternating bands',
  bw: 'set only (black on white)',
};

type Stop = [number, number, number, number]; // t, r, g, b
function ramp(stops: Stop[], t: number): number {
  let i = 0;
  while (i < stops.length - 2 && t > stops[i + 1][0]) i++;
  const [t0, r0, g0, b0] = stops[i],
    [t1, r1, g1, b1] = stops[i + 1];
  const f = t1 > t0 ? Math.min(1, Math.max(0, (t - t0) / (t1 - t0))) : 0;
  return rgba(Math.round(r0 + (r1 - r0) * f), Math.round(g0 + (g1 - g0) * f), Math.round(b0 + (b1 - b0) * f));
}

// Figure 8.2 look: the set black, the outside going from deep blue (escapes at once) through
// cyan and yellow to white next to the set; with m = 16 every k is its own visible band.
const ASSIGNMENT: Stop[] = [
  [0, 0, 7, 100],
  [0.2, 32, 107, 203],
  [0.4, 140, 220, 255],
  [0.55, 255, 255, 210],
  [0.7, 255, 200, 40],
  [0.85, 235, 90, 10],
  [1, 120, 0, 30],
];
const FIRE: Stop[] = [
  [0, 0, 0, 0],
  [0.35, 150, 20, 0],
  [0.7, 255, 160, 0],
  [1, 255, 255, 200],
];

/** Counts per sweep of a ramp once m is larger: k / m up to it, then back and forth over CYCLE counts. */
export const CYCLE = 256;

/**
 * Where count k < m lies on a ramp: k / m, or past CYCLE a triangle wave between 0 and (CYCLE − 1) / CYCLE
 * (the first CYCLE counts as at m = CYCLE, no jump between neighbours, never the ramp's end that is
 * the set's colour in the grey ramp).
 */
function rampAt(k: number, m: number): number {
  if (m <= CYCLE) return m > 0 ? k / m : 0;
  const top = CYCLE - 1,
    r = k % (2 * top);
  return (r <= top ? r : 2 * top - r) / CYCLE;
}

/** m + 1 colours for counts 0 … m. */
export function palette(name: PaletteName, m: number): Uint32Array {
  const out = new Uint32Array(m + 1);
  for (let k = 0; k <= m; k++) {
    const t = rampAt(k, m);
    switch (name) {
      case 'assignment':
        out[k] = k === m ? rgba(0, 0, 0) : ramp(ASSIGNMENT, t);
        break;
      case 'grey': {
        const g = k === m ? 0 : Math.round(255 * (1 - t));
        out[k] = rgba(g, g, g);
        break;
      }
      case 'fire':
        out[k] = k === m ? rgba(0, 0, 40) : ramp(FIRE, Math.sqrt(t));
        break;
      case 'bands':
        out[k] = k === m ? rgba(0, 0, 0) : k % 2 === 0 ? rgba(250, 236, 180) : rgba(40, 70, 140);
        break;
      case 'bw':
        out[k] = k === m ? rgba(0, 0, 0) : rgba(255, 255, 255);
        break;
    }
  }
  return out;
}

/** Pixels from counts (same layout: row-major, top row first). */
export function colorize(counts: Uint32Array, pal: Uint32Array, out: Uint32Array): Uint32Array {
  const last = pal.length - 1;
  for (let i = 0; i < counts.length; i++) {
    const k = counts[i];
    out[i] = pal[k > last ? last : k];
  }
  return out;
}

/** Smooth colouring: ν between two counts blends their colours; the set (ν = m) keeps colour m. */
export function colorizeSmooth(nu: Float32Array, pal: Uint32Array, out: Uint32Array): Uint32Array {
  const last = pal.length - 1;
  for (let i = 0; i < nu.length; i++) {
    const x = nu[i];
    if (x >= last) {
      out[i] = pal[last];
      continue;
    }
    const k = Math.floor(x),
      f = x - k;
    const a = pal[k],
      b = pal[Math.min(k + 1, last - 1)]; // never blend towards the set's colour
    out[i] = lerp(a, b, f);
  }
  return out;
}

function lerp(a: number, b: number, f: number): number {
  const r = (a & 255) + ((b & 255) - (a & 255)) * f;
  const g = ((a >>> 8) & 255) + (((b >>> 8) & 255) - ((a >>> 8) & 255)) * f;
  const bl = ((a >>> 16) & 255) + (((b >>> 16) & 255) - ((a >>> 16) & 255)) * f;
  return rgba(Math.round(r), Math.round(g), Math.round(bl));
}
