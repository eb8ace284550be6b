// icg harness NAME --lang L [--out DIR]: the program for each function and language, its first
// comment lines (build:, run:), its markers; usage mistakes exit 2.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { runCli, tempFolder } from '../../test-utils.ts';
import { SPECS } from '../../../src/check/index.ts';
import { HARNESSES } from '../../../src/check/harness/index.ts';
import { main } from '../../../src/cli/main.ts';

const tmp = tempFolder('icg-harness-command-');

describe('icg harness', () => {
  it('prints a program with build: and run: in its first comment lines and the starter between the markers, for every function and language there is', async () => {
    for (const [lang, g] of Object.entries(HARNESSES))
      for (const spec of SPECS) {
        const r = await runCli(['harness', spec.name, '--lang', lang]);
        expect(r.code).toBe(0);
        const head = r.out.split('\n').slice(0, 3).join('\n');
        const build = g!.build(spec.name);
        if (build) expect(head).toContain(`build: ${build}`);
        expect(head).toContain(`run: ${g!.run(spec.name)}`);
        const lines = r.out.split('\n');
        const begin = lines.findIndex((l) => l.includes('YOUR CODE BEGINS'));
        const end = lines.findIndex((l) => l.includes('YOUR CODE ENDS'));
        expect(begin).toBeGreaterThan(0);
        expect(end).toBeGreaterThan(begin);
        const part = lines.slice(begin + 1, end).join('\n');
        expect(part).toContain(`${spec.name}(`);
        expect(part).toContain(
          spec.starter
            .split('\n')[0]
            .replace(/^\/\/ /, '')
            .slice(0, 12),
        ); // the starter's comment
      }
  });

  it('--out DIR writes the file under the name it needs and prints its path', async () => {
    const io = { out: '', err: '' };
    const fs = await import('node:fs/promises');
    const code = await main(['harness', 'insidePolygon', '--lang', 'python', '--out', tmp.dir], {
      out: (t) => void (io.out += t),
      err: (t) => void (io.err += t),
      writeFile: (p, d) => fs.writeFile(p, d),
      readFile: async (p) => new Uint8Array(await fs.readFile(p)),
    });
    expect(code).toBe(0);
    expect(io.out.trim()).toBe(`${tmp.dir}/insidePolygon.py`);
    expect(readFileSync(`${tmp.dir}/insidePolygon.py`, 'utf8')).toMatch(/^# run: python3 insidePolygon\.py\n/);
  });

  it('usage mistakes exit 2 with a message', async () => {
    for (const [argv, message] of [
      [['harness'], /give the function/],
      [['harness', 'lines', '--lang', 'python'], /no function named "lines"/],
      [['harness', 'line'], /--lang is missing/],
      [['harness', 'line', '--lang', 'rust'], /--lang must be one of cpp, python, java, js, not "rust"/],
      [['harness', 'line', '--lang', 'python', '--out'], /--out needs a value/],
      [['check', 'line', '--code', 'a.js', '--exec', 'python3 line.py'], /--code or --exec, not both/],
      [['check', 'line', '--exec', ' '], /--exec: the command is empty/],
    ] as [string[], RegExp][]) {
      const r = await runCli(argv);
      expect(r.code, argv.join(' ')).toBe(2);
      expect(r.err).toMatch(message);
    }
  });
});
