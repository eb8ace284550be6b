// PNG reading for the CLI tests.
import { expect } from 'vitest';
import { inflateSync } from 'node:zlib';

/** Decodes our own PNGs (8-bit RGBA, filter 0, one IDAT) into width, height and rows top-down. */
export function decodePng(png: Uint8Array): { width: number; height: number; rgba: Uint8Array } {
  const dv = new DataView(png.buffer, png.byteOffset, png.byteLength);
  expect(Array.from(png.subarray(0, 8))).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
  let o = 8,
    width = 0,
    height = 0;
  const idat: Uint8Array[] = [];
  while (o < png.length) {
    const len = dv.getUint32(o);
    const type = String.fromCharCode(...png.subarray(o + 4, o + 8));
    if (type === 'IHDR') {
      width = dv.getUint32(o + 8);
      height = dv.getUint32(o + 12);
    }
    if (type === 'IDAT') idat.push(png.subarray(o + 8, o + 8 + len));
    o += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const rgba = new Uint8Array(width * height * 4);
  for (let r = 0; r < height; r++) rgba.set(raw.subarray(r * (width * 4 + 1) + 1, (r + 1) * (width * 4 + 1)), r * width * 4);
  return { width, height, rgba };
}
/** Window pixels (y up) whose red channel is below 128 (our ink is black on white). */
export function darkPixels(img: { width: number; height: number; rgba: Uint8Array }): string[] {
  const out: string[] = [];
  for (let row = 0; row < img.height; row++)
    for (let x = 0; x < img.width; x++) if (img.rgba[(row * img.width + x) * 4] < 128) out.push(`${x},${img.height - 1 - row}`);
  return out;
}
