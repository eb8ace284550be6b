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
