// Lab 2's comparison: two lines drawn white on transparent, and which pixels only one of them has.
import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { WHITE } from '../../../src/raster/color.ts';
import { compareLines } from '../../../src/raster/diff.ts';

function line(pixels: [number, number][]): Framebuffer {
  const fb = new Framebuffer(8, 5);
  for (const [x, y] of pixels) fb.setPixel(x, y, WHITE);
  return fb;
}

describe('compareLines', () => {
  it('the same pixels: no difference', () => {
    const px: [number, number][] = [
      [0, 0],
      [1, 1],
      [2, 2],
    ];
    expect(compareLines(line(px), line(px))).toEqual({ count: 0, oursOnly: [], glOnly: [] });
  });
  it('a step taken at another pixel: one pixel ours only, one WebGL only, in window coordinates', () => {
    const ours = line([
      [0, 0],
      [1, 0],
      [2, 1],
    ]);
    const gl = line([
      [0, 0],
      [1, 1],
      [2, 1],
    ]);
    expect(compareLines(ours, gl)).toEqual({ count: 2, oursOnly: [[1, 0]], glOnly: [[1, 1]] });
  });
});
