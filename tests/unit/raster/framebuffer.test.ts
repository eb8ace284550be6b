import { describe, it, expect } from 'vitest';
import { inflateSync, deflateSync } from 'node:zlib';
import { Framebuffer, rowStartOf, windowRow } from '../../../src/raster/framebuffer.ts';
import { rgba, red, green, blue, alpha, parseHexColor, toHexColor } from '../../../src/raster/color.ts';
import { encodePng } from '../../../src/raster/png.ts';
import { diffFramebuffers } from '../../../src/raster/diff.ts';

describe('Framebuffer', () => {
  it('window pixel (0, 0) is the bottom-left: stored in the last row', () => {
    const fb = new Framebuffer(4, 3);
    fb.setPixel(0, 0, rgba(255, 0, 0));
    expect(fb.color[2 * 4 + 0]).toBe(rgba(255, 0, 0));
    fb.setPixel(3, 2, rgba(0, 255, 0));
    expect(fb.color[3]).toBe(rgba(0, 255, 0));
    expect(fb.getPixel(3, 2)).toBe(rgba(0, 255, 0));
    expect(fb.index(1, 1)).toBe(1 * 4 + 1);
  });
  it('pixels outside are ignored and read as 0', () => {
    const fb = new Framebuffer(2, 2).clear(rgba(1, 2, 3));
    fb.setPixel(-1, 0, 5);
    fb.setPixel(2, 0, 5);
    fb.setPixel(0, 2, 5);
    expect(fb.countNot(rgba(1, 2, 3))).toBe(0);
    expect(fb.getPixel(5, 5)).toBe(0);
  });
  it('bytes are RGBA in ImageData order', () => {
    const fb = new Framebuffer(1, 1);
    fb.setPixel(0, 0, rgba(10, 20, 30, 40));
    expect(Array.from(fb.bytes)).toEqual([10, 20, 30, 40]);
  });
  it('a depth buffer on request, cleared to +Infinity', () => {
    expect(new Framebuffer(2, 2).depth).toBeNull();
    const fb = new Framebuffer(2, 2, { depth: true });
    expect(Array.from(fb.depth!)).toEqual([Infinity, Infinity, Infinity, Infinity]);
  });
  it('refuses sizes that are not whole positive numbers', () => {
    expect(() => new Framebuffer(0, 5)).toThrow(/size/);
    expect(() => new Framebuffer(2.5, 5)).toThrow(/size/);
  });
  it('pixelsOf lists window coordinates', () => {
    const fb = new Framebuffer(3, 3);
    fb.setPixel(1, 2, 7);
    fb.setPixel(2, 0, 7);
    expect(fb.pixelsOf(7).sort()).toEqual(
      [
        [1, 2],
        [2, 0],
      ].sort(),
    );
  });
});

describe('colours', () => {
  it('pack and unpack', () => {
    const c = rgba(1, 2, 3, 4);
    expect([red(c), green(c), blue(c), alpha(c)]).toEqual([1, 2, 3, 4]);
    expect(toHexColor(parseHexColor('#a1b2c3')!)).toBe('#a1b2c3');
    expect(parseHexColor('red')).toBeNull();
  });
});

describe('PNG encoding', () => {
  it('writes a valid PNG whose pixels read back top row first', () => {
    const fb = new Framebuffer(3, 2);
    fb.setPixel(0, 1, rgba(255, 0, 0)); // top-left
    fb.setPixel(2, 0, rgba(0, 0, 255)); // bottom-right
    const png = encodePng(fb, (raw) => new Uint8Array(deflateSync(raw)));
    expect(Array.from(png.subarray(0, 8))).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
    const dv = new DataView(png.buffer);
    expect(dv.getUint32(16)).toBe(3);
    expect(dv.getUint32(20)).toBe(2);
    const idatLen = dv.getUint32(33);
    const raw = inflateSync(png.subarray(41, 41 + idatLen));
    expect(raw.length).toBe(2 * (3 * 4 + 1));
    expect(Array.from(raw.subarray(1, 5))).toEqual([255, 0, 0, 255]);
    expect(Array.from(raw.subarray(13 + 1 + 8, 13 + 1 + 12))).toEqual([0, 0, 255, 255]);
  });
  it('the stored-block fallback is a valid zlib stream', () => {
    const fb = new Framebuffer(200, 200).clear(rgba(9, 8, 7));
    const png = encodePng(fb);
    const dv = new DataView(png.buffer);
    const raw = inflateSync(png.subarray(41, 41 + dv.getUint32(33)));
    expect(raw.length).toBe(200 * (200 * 4 + 1));
    expect(Array.from(raw.subarray(1, 4))).toEqual([9, 8, 7]);
  });
});

describe('diffFramebuffers', () => {
  it('counts pixels differing beyond the tolerance and lists them in window coordinates', () => {
    const a = new Framebuffer(4, 4).clear(rgba(0, 0, 0));
    const b = new Framebuffer(4, 4).clear(rgba(0, 0, 0));
    b.setPixel(1, 3, rgba(10, 0, 0));
    b.setPixel(2, 2, rgba(2, 0, 0));
    const d = diffFramebuffers(a, b, { tolerance: 2 });
    expect(d.count).toBe(1);
    expect(d.pixels).toEqual([[1, 3]]);
    expect(d.maxDelta).toBe(10);
    expect(diffFramebuffers(a, b).count).toBe(2);
  });
});

describe('the one y flip (rowStart)', () => {
  it('row y of a W × H buffer starts at (H − 1 − y) · W, and index, setPixel and getPixel agree with it', () => {
    const fb = new Framebuffer(5, 3);
    expect([0, 1, 2].map((y) => fb.rowStart(y))).toEqual([10, 5, 0]);
    expect(rowStartOf(5, 3, 0)).toBe(10);
    expect(windowRow(3, 0)).toBe(2);
    for (let y = 0; y < 3; y++) expect(windowRow(3, fb.rowStart(y) / 5)).toBe(y);
    fb.setPixel(4, 0, 7);
    expect(fb.color[fb.rowStart(0) + 4]).toBe(7);
    expect(fb.index(4, 0)).toBe(14);
    expect(fb.getPixel(4, 0)).toBe(7);
  });
});
