// One "close to" helper for numbers and arrays (nested arrays and typed arrays too), and the
// fixtures the CLI's tests share: running it in-process, temporary input files, reading its PNGs.
import { afterAll, expect } from 'vitest';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { inflateSync } from 'node:zlib';

function flat(v: unknown): number[] {
  if (typeof v === 'number') return [v];
  if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<number>);
  if (Array.isArray(v)) return v.flatMap(flat);
  throw new Error(`not a number or array: ${String(v)}`);
}

export function expectClose(actual: unknown, expected: unknown, eps = 1e-9): void {
  const a = flat(actual),
    e = flat(expected);
  expect(a.length, 'length').toBe(e.length);
  for (let i = 0; i < a.length; i++) {
    const tol = eps * Math.max(1, Math.abs(e[i]));
    if (!(Math.abs(a[i] - e[i]) <= tol))
      expect.fail(`entry ${i}: ${a[i]} is not within ${tol} of ${e[i]}\nactual:   ${JSON.stringify(a)}\nexpected: ${JSON.stringify(e)}`);
  }
}

/** Runs the CLI in-process and captures what it prints. */
export async function runCli(argv: string[]): Promise<{ code: number; out: string; err: string; files: Map<string, Uint8Array> }> {
  const { main } = await import('../src/cli/main.ts');
  const fs = await import('node:fs/promises');
  let out = '',
    err = '';
  const files = new Map<string, Uint8Array>();
  const code = await main(argv, {
    out: (t) => (out += t.endsWith('\n') ? t : t + '\n'),
    err: (t) => (err += t.endsWith('\n') ? t : t + '\n'),
    writeFile: async (p, d) => void files.set(p, d),
    readFile: async (p) => new Uint8Array(await fs.readFile(p)),
  });
  return { code, out, err, files };
}

/** Runs the CLI and expects it to succeed quietly: nothing on stderr, exit code 0. */
export async function runCliOk(argv: string[]): ReturnType<typeof runCli> {
  const r = await runCli(argv);
  expect(r.err).toBe('');
  expect(r.code).toBe(0);
  return r;
}

/** runCliOk, its output read as JSON. */
export const runCliJson = async (argv: string[]): Promise<any> => JSON.parse((await runCliOk(argv)).out);

/**
 * A temporary folder of a test file's input files, made now (with `files`, { name: text }, in it)
 * and removed after the file's tests: `path(name)` names a file in it, `file(name, text)` writes one
 * and returns its path.
 */
export function tempFolder(
  prefix: string,
  files: Record<string, string> = {},
): { dir: string; path(name: string): string; file(name: string, text: string): string } {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const path = (name: string) => join(dir, name);
  const file = (name: string, text: string) => {
    writeFileSync(path(name), text);
    return path(name);
  };
  for (const [name, text] of Object.entries(files)) file(name, text);
  return { dir, path, file };
}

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

/**
 * A y-up box 0.2 × 1 × 0.2 standing on y = 0 as an OBJ text, triangles counter-clockwise seen from
 * outside: tall along y, so it stands upright only once turned y-up to z-up (--up y).
 */
export const TALL_BOX_Y_UP_OBJ = [
  'v 0 0 0',
  'v 0.2 0 0',
  'v 0.2 0 0.2',
  'v 0 0 0.2',
  'v 0 1 0',
  'v 0.2 1 0',
  'v 0.2 1 0.2',
  'v 0 1 0.2',
  'f 1 2 3',
  'f 1 3 4',
  'f 5 8 7',
  'f 5 7 6',
  'f 1 5 6',
  'f 1 6 2',
  'f 2 6 7',
  'f 2 7 3',
  'f 3 7 8',
  'f 3 8 4',
  'f 4 8 5',
  'f 4 5 1',
].join('\n');
