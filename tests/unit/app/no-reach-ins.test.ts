// No module queries another module's DOM: a page places what its parts return (or the kit's
// slots), a part never looks for its neighbours with querySelector or closest. The few queries
// left are of elements the querying module made itself, each listed here with why; any other
// query in the app, the widgets or the labs fails this test.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

const ROOT = join(__dirname, '../../..');
const DIRS = ['src/app', 'src/ui', 'src/labs', 'src/gl'];
const FILES = ['src/main.ts'];
const QUERY = /\b(querySelector(?:All)?|closest|getElementById|getElementsBy(?:ClassName|TagName|Name))\s*(?:<[^>]*>)?\s*\(/;

/** file → what may be queried there (a pattern of the line), and why. */
const ALLOWED: Record<string, [RegExp, string][]> = {
  'src/main.ts': [
    [/^const app = document\.getElementById\('app'\)!;$/, 'the one element of index.html, where the shell starts'],
    [/\bnav\.querySelector(All)?\b/, 'the nav (its links) main.ts made itself'],
  ],
  'src/ui/body-source.ts': [
    [/\bselect\.querySelector<HTMLOptionElement>\('option\[value="file"\]'\)/, 'the “your file” option the body source adds itself'],
  ],
};

function sources(): string[] {
  const out: string[] = [...FILES];
  const walk = (dir: string) => {
    for (const name of readdirSync(join(ROOT, dir))) {
      const rel = join(dir, name);
      if (statSync(join(ROOT, rel)).isDirectory()) walk(rel);
      else if (/\.ts$/.test(name)) out.push(rel);
    }
  };
  DIRS.forEach(walk);
  return out.map((f) => relative(ROOT, join(ROOT, f)));
}

/** Every query of the DOM in the code (comments left out), as "file: line". */
function queries(): string[] {
  const found: string[] = [];
  for (const file of sources()) {
    const lines = readFileSync(join(ROOT, file), 'utf8').split('\n');
    lines.forEach((line, i) => {
      const code = line.replace(/\/\/.*$/, '').trim();
      if (code.startsWith('*') || code.startsWith('/*') || !QUERY.test(code)) return;
      if ((ALLOWED[file] ?? []).some(([allowed]) => allowed.test(code))) return;
      found.push(`${file}:${i + 1}: ${code}`);
    });
  }
  return found;
}

describe('no module reaches into another module’s DOM', () => {
  it('src/app, src/ui, src/labs, src/gl and src/main.ts query only elements they made (the listed ones)', () => {
    expect(queries()).toEqual([]);
  });

  it('the list of allowed queries has no stale entries', () => {
    for (const [file, entries] of Object.entries(ALLOWED)) {
      const code = readFileSync(join(ROOT, file), 'utf8')
        .split('\n')
        .map((l) => l.trim());
      for (const [pattern] of entries)
        expect(
          code.some((l) => pattern.test(l)),
          `${file}: ${pattern}`,
        ).toBe(true);
    }
  });
});
