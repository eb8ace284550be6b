// The README is read in two minutes and points into docs/; every link in the docs leads somewhere;
// no doc carries machine load, dates or leftover build markers.
import { describe, it, expect } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { DOCS, ROOT } from './doc-files.ts';

const read = (p: string) => readFileSync(p, 'utf8');

/** Markdown links and images `[text](target)` outside code blocks and code spans. */
export function links(md: string): string[] {
  const prose = md.replace(/```[\s\S]*?```/g, '').replace(/`[^`\n]*`/g, '');
  return [...prose.matchAll(/!?\[[^\]]*\]\(([^)\s]+)\)/g)].map((m) => m[1]);
}

/** GitHub's anchor for a heading: lower case, punctuation dropped, blanks as hyphens. */
export function slug(heading: string): string {
  return heading
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .trim()
    .replace(/\s/g, '-');
}

function anchors(md: string): Set<string> {
  const prose = md.replace(/```[\s\S]*?```/g, '');
  return new Set([...prose.matchAll(/^#{1,6}\s+(.+)$/gm)].map((m) => slug(m[1])));
}

describe('docs', () => {
  it('finds the links of a page and makes GitHub anchors', () => {
    expect(links('see [a](docs/a.md) and ![b](x/b.png), not `[c](c.md)`\n```\n[d](d.md)\n```')).toEqual(['docs/a.md', 'x/b.png']);
    expect(slug('The body source (labs 4–7)')).toBe('the-body-source-labs-47');
    expect(slug('Lab 1, `#/vectors`: vectors')).toBe('lab-1-vectors-vectors');
  });

  it('the README is at most 250 lines and links into docs/', () => {
    const readme = read(join(ROOT, 'README.md'));
    expect(readme.split('\n').length).toBeLessThanOrEqual(250);
    const targets = links(readme);
    for (const doc of ['cli.md', 'formats.md', 'architecture.md', 'benchmarks.md']) expect(targets).toContain(`docs/${doc}`);
    for (const id of ['vectors', 'line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals'])
      expect(targets).toContain(`docs/labs/${id}.md`);
  });

  it('every relative link in README.md and docs/ points to an existing file and heading', () => {
    const broken: string[] = [];
    for (const file of DOCS) {
      for (const target of links(read(file))) {
        if (/^[a-z]+:/i.test(target)) continue; // http:, https:, mailto:
        const [path, anchor] = target.split('#');
        const dest = path === '' ? file : resolve(dirname(file), decodeURIComponent(path));
        const where = `${relative(ROOT, file)} → ${target}`;
        if (!dest.startsWith(ROOT + '/')) broken.push(`${where} (outside the repository)`);
        else if (!existsSync(dest)) broken.push(`${where} (no such file)`);
        else if (anchor && dest.endsWith('.md') && !anchors(read(dest)).has(anchor)) broken.push(`${where} (no such heading)`);
      }
    }
    expect(broken).toEqual([]);
  });

  it('no doc carries load averages, dates, build markers or paths outside the repository', () => {
    const found: string[] = [];
    for (const file of DOCS) {
      const text = read(file);
      const name = relative(ROOT, file);
      if (/load average/i.test(text)) found.push(`${name}: load average`);
      if (/\b(19|20)\d\d-\d\d/.test(text)) found.push(`${name}: a date`);
      if (/<!--\s*(lab|cli|formats)\d*\s*-->/.test(text)) found.push(`${name}: a leftover marker`);
      if (/\.\.\/shared\/|ARCHITECTURE\.md/.test(text)) found.push(`${name}: a file outside the repository`);
      if (/while building|build machine/i.test(text)) found.push(`${name}: build history`);
    }
    expect(found).toEqual([]);
  });
});
