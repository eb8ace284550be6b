// Comments in src/ say why the code is so, not where it came from: no "issue 14" (the issue tracker
// is not part of the code, and the reason is what a reader needs), so none may creep back in.
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const ISSUE = /\bissues?\s+#?\d+/i;

function sourceFiles(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) out.push(...sourceFiles(p));
    else if (/\.(ts|js|css)$/.test(name)) out.push(p);
  }
  return out;
}

/** The 1-based numbers of the lines whose comment (`//`, `/* … *\/`, or a block comment's body) names an issue. */
export function issueMentions(text: string): number[] {
  const found: number[] = [];
  let inBlock = false;
  text.split('\n').forEach((line, i) => {
    let comment = '';
    let rest = line;
    if (inBlock) {
      const end = rest.indexOf('*/');
      comment += end < 0 ? rest : rest.slice(0, end);
      inBlock = end < 0;
      rest = end < 0 ? '' : rest.slice(end + 2);
    }
    while (rest) {
      const m = /\/\/|\/\*/.exec(rest);
      if (!m) break;
      if (m[0] === '//') {
        comment += rest.slice(m.index + 2);
        break;
      }
      const body = rest.slice(m.index + 2);
      const end = body.indexOf('*/');
      comment += end < 0 ? body : body.slice(0, end);
      inBlock = end < 0;
      rest = end < 0 ? '' : body.slice(end + 2);
    }
    if (ISSUE.test(comment)) found.push(i + 1);
  });
  return found;
}

describe('comments', () => {
  it('finds "issue N" in line and block comments, not in code', () => {
    const text = [
      'const a = 1; // issue 14: faster',
      '/** The view (issue 15). */',
      '/*',
      ' * Issue #12 made it so',
      ' */',
      "const s = 'issue 3'; // a string is code",
      '/* why */ const b = 2;',
    ].join('\n');
    expect(issueMentions(text)).toEqual([1, 2, 4]);
  });

  it('no comment in src/ names an issue: comments say why the code is so', () => {
    const found: string[] = [];
    for (const file of sourceFiles(join(ROOT, 'src'))) {
      for (const n of issueMentions(readFileSync(file, 'utf8'))) found.push(`${relative(ROOT, file)}:${n}`);
    }
    expect(found).toEqual([]);
  });

  it('no doc (README.md, docs/) names an issue either', () => {
    const docs = (dir: string): string[] =>
      readdirSync(dir).flatMap((n) =>
        statSync(join(dir, n)).isDirectory() ? docs(join(dir, n)) : n.endsWith('.md') ? [join(dir, n)] : [],
      );
    const found: string[] = [];
    for (const file of [join(ROOT, 'README.md'), ...docs(join(ROOT, 'docs'))]) {
      readFileSync(file, 'utf8')
        .split('\n')
        .forEach((line, i) => ISSUE.test(line) && found.push(`${relative(ROOT, file)}:${i + 1}`));
    }
    expect(found).toEqual([]);
  });
});
