// Every source path the docs name (`src/raster/line.ts`, `src/check/specs/*`) exists, so a file
// moved or renamed without its docs fails here rather than misleading a reader.
import { describe, it, expect } from 'vitest';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { DOCS, ROOT } from './doc-files.ts';

/** The `src/…` paths a text names, trailing punctuation dropped; placeholders such as `src/labs/<id>/` are left out. */
export function sourcePaths(md: string): string[] {
  return [...md.matchAll(/(?<![\w./-])src\/[\w./*<>-]*/g)].map((m) => m[0].replace(/[.,:;]+$/, '')).filter((p) => !/[<>]/.test(p));
}

/** Whether a path exists; a `*` in its last part is a wildcard over that folder's entries. */
export function pathExists(root: string, path: string): boolean {
  if (!path.includes('*')) return existsSync(join(root, path));
  const folder = join(root, dirname(path));
  const last = path.slice(path.lastIndexOf('/') + 1);
  const re = new RegExp(`^${last.replace(/[.+?^${}()|[\]\\]/g, '\\$&').replace(/\*/g, '.*')}$`);
  return existsSync(folder) && statSync(folder).isDirectory() && readdirSync(folder).some((n) => re.test(n));
}

describe('paths named in the docs', () => {
  it('finds src/ paths in prose, tables and code, and reads a wildcard', () => {
    const md = 'See `src/raster/line.ts`, src/check/specs/* and (src/math). Not `src/labs/<id>/` nor x/src/a.ts.';
    expect(sourcePaths(md)).toEqual(['src/raster/line.ts', 'src/check/specs/*', 'src/math']);
    expect(pathExists(ROOT, 'src/check/specs/*')).toBe(true);
    expect(pathExists(ROOT, 'src/raster/no-such-*.ts')).toBe(false);
  });

  it('every src/ path in README.md and docs/ exists', () => {
    const missing: string[] = [];
    for (const file of DOCS) {
      for (const p of sourcePaths(readFileSync(file, 'utf8'))) if (!pathExists(ROOT, p)) missing.push(`${relative(ROOT, file)}: ${p}`);
    }
    expect(missing).toEqual([]);
  });
});
