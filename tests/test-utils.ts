// One "close to" helper for numbers and arrays (nested arrays and typed arrays too).
import { expect } from 'vitest';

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
