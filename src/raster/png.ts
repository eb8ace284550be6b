// PNG encoding of a Framebuffer (8-bit RGBA, filter 0). The compressor is passed in so that the
// core stays free of Node: the CLI hands in zlib's deflateSync; without one, stored blocks are used.
import { Framebuffer } from './framebuffer.ts';

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

function crc32(bytes: Uint8Array, start: number, end: number): number {
  let c = 0xffffffff;
  for (let i = start; i < end; i++) c = CRC_TABLE[(c ^ bytes[i]) & 255] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** zlib stream with stored (uncompressed) deflate blocks. */
function zlibStore(data: Uint8Array): Uint8Array {
  const blocks = Math.max(1, Math.ceil(data.length / 65535));
  const out = new Uint8Array(2 + data.length + blocks * 5 + 4);
  out[0] = 0x78;
  out[1] = 0x01;
  let o = 2;
  for (let b = 0; b < blocks; b++) {
    const start = b * 65535;
    const len = Math.min(65535, data.length - start);
    out[o++] = b === blocks - 1 ? 1 : 0;
    out[o++] = len & 255;
    out[o++] = len >>> 8;
    out[o++] = ~len & 255;
    out[o++] = (~len >>> 8) & 255;
    out.set(data.subarray(start, start + len), o);
    o += len;
  }
  let a = 1,
    s = 0;
  for (let i = 0; i < data.length; i++) {
    a = (a + data[i]) % 65521;
    s = (s + a) % 65521;
  }
  const adler = ((s << 16) | a) >>> 0;
  out[o++] = adler >>> 24;
  out[o++] = (adler >>> 16) & 255;
  out[o++] = (adler >>> 8) & 255;
  out[o++] = adler & 255;
  return out;
}

export function encodePng(fb: Framebuffer, deflate: (raw: Uint8Array) => Uint8Array = zlibStore): Uint8Array {
  const { width, height } = fb;
  const raw = new Uint8Array((width * 4 + 1) * height);
  for (let r = 0; r < height; r++) {
    raw[r * (width * 4 + 1)] = 0; // filter type None
    raw.set(fb.bytes.subarray(r * width * 4, (r + 1) * width * 4), r * (width * 4 + 1) + 1);
  }
  const idat = deflate(raw);
  const chunks: [string, Uint8Array][] = [
    [
      'IHDR',
      (() => {
        const h = new Uint8Array(13);
        const dv = new DataView(h.buffer);
        dv.setUint32(0, width);
        dv.setUint32(4, height);
        h[8] = 8;
        h[9] = 6;
        h[10] = 0;
        h[11] = 0;
        h[12] = 0;
        return h;
      })(),
    ],
    ['IDAT', idat],
    ['IEND', new Uint8Array(0)],
  ];
  const total = 8 + chunks.reduce((s, [, d]) => s + 12 + d.length, 0);
  const png = new Uint8Array(total);
  png.set([137, 80, 78, 71, 13, 10, 26, 10], 0);
  const dv = new DataView(png.buffer);
  let o = 8;
  for (const [type, data] of chunks) {
    dv.setUint32(o, data.length);
    for (let i = 0; i < 4; i++) png[o + 4 + i] = type.charCodeAt(i);
    png.set(data, o + 8);
    dv.setUint32(o + 8 + data.length, crc32(png, o + 4, o + 8 + data.length));
    o += 12 + data.length;
  }
  return png;
}
