// The palettes at any m: for m up to CYCLE the ramps are spread over 0 … m as the assignment's
// figure (the screenshot baselines at m = 16 are these colours); past it they go back and forth
// over CYCLE counts, so a view at m = 20,000 still shows its bands instead of one flat colour.
import { describe, it, expect } from 'vitest';
import { palette, CYCLE, PALETTES } from '../../../src/fractal/palette.ts';
import { rgba } from '../../../src/raster/color.ts';

const distinct = (p: Uint32Array, from: number, to: number) => new Set(p.subarray(from, to)).size;

describe('palettes at any m', () => {
  it('keep the assignment palette of m = 16 colour for colour (the figure 8.2 look)', () => {
    const p = palette('assignment', 16);
    expect(p[0]).toBe(rgba(0, 7, 100));
    expect(p[16]).toBe(rgba(0, 0, 0));
    expect(distinct(p, 0, 16)).toBe(16); // every k its own band
    // k / m through the ramp, for every m up to CYCLE
    expect(palette('assignment', CYCLE)[CYCLE / 2]).toBe(palette('assignment', 2)[1]);
  });

  it('at m = 20,000 show structure among the counts a view at that m has (not one flat dark blue)', () => {
    for (const name of ['assignment', 'grey', 'fire'] as const) {
      const p = palette(name, 20_000);
      expect(p.length).toBe(20_001);
      // counts 1000 … 1300 (a deep view's pixels near the set): many colours, not one
      expect(distinct(p, 1000, 1300), name).toBeGreaterThan(100);
      // the lowest counts still run through the ramp's start as at m = CYCLE
      expect(p[10], name).toBe(palette(name, CYCLE)[10]);
      // back and forth: neighbouring counts never jump (smooth colouring blends neighbours)
      const ch = (c: number, s: number) => (c >>> s) & 255;
      let jump = 0;
      for (let k = 1; k < 20_000; k++) for (const s of [0, 8, 16]) jump = Math.max(jump, Math.abs(ch(p[k], s) - ch(p[k - 1], s)));
      expect(jump, name).toBeLessThan(40);
      for (let k = 0; k < 20_000; k++) if (p[k] === p[20_000]) throw new Error(`${name}: k = ${k} has the set's colour`);
    }
  });

  it('give every palette m + 1 colours at any m', () => {
    for (const name of PALETTES) for (const m of [1, 16, CYCLE, CYCLE + 1, 100_000]) expect(palette(name, m).length).toBe(m + 1);
  });
});
