// The layers of /ARCHITECTURE (docs/architecture.md), checked on the import graph of src/: every
// `import … from`, `export … from`, `import('…')` and `new URL('…', import.meta.url)` is read
// statically, relative specifiers resolved to files. A rule broken names the files.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, dirname, resolve, relative } from 'node:path';

const ROOT = resolve(__dirname, '../../src');
const CORE = ['math', 'raster', 'geometry', 'view', 'shading', 'fractal', 'formats', 'check'];
const MAX_LINES = 300;
/**
 * Files allowed over MAX_LINES for now: the lab pages and the router the page kit is replacing
 * (issue 12 makes each page at most ~200 lines). Remove a name once its file is short; never add one.
 */
const LONG_FOR_NOW = new Set(['app/router.ts', 'labs/bezier/page.ts', 'labs/body/page.ts', 'labs/polygon/page.ts']);

function walk(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else if (/\.ts$/.test(name) && !/\.d\.ts$/.test(name)) out.push(p);
  }
  return out;
}

/** The source without comments (strings kept), so "window coordinates" in a comment is no DOM use. */
function stripComments(src: string): string {
  return src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');
}

const files = walk(ROOT).map((abs) => ({ abs, rel: relative(ROOT, abs).replace(/\\/g, '/') }));
const source = new Map(files.map((f) => [f.rel, readFileSync(f.abs, 'utf8')]));
const SPEC = /(?:\bfrom\s*|\bimport\s*\(\s*|\bimport\s+|new URL\(\s*)['"]([^'"]+)['"]/g;

/** Imports of a file: relative ones resolved to src-relative paths, bare ones ('node:fs', 'bunny') as they are. */
function importsOf(rel: string): string[] {
  const code = stripComments(source.get(rel)!);
  const out: string[] = [];
  for (const m of code.matchAll(SPEC)) {
    const spec = m[1];
    if (!spec.startsWith('.')) out.push(spec);
    else out.push(relative(ROOT, resolve(dirname(join(ROOT, rel)), spec)).replace(/\\/g, '/'));
  }
  return out;
}
const graph = new Map(files.map((f) => [f.rel, importsOf(f.rel)]));
const layer = (rel: string) => (rel.includes('/') ? rel.slice(0, rel.indexOf('/')) : '(root)');

/** Every cycle met by a depth-first walk, as "a → b → … → a". */
function cyclesOf(g: Map<string, string[]>): string[] {
  const cycles: string[] = [];
  const state = new Map<string, 1 | 2>(); // 1: on the stack, 2: done
  const stack: string[] = [];
  const visit = (n: string) => {
    state.set(n, 1);
    stack.push(n);
    for (const d of g.get(n) ?? []) {
      if (!g.has(d)) continue;
      if (state.get(d) === 1) cycles.push([...stack.slice(stack.indexOf(d)), d].join(' → '));
      else if (!state.has(d)) visit(d);
    }
    stack.pop();
    state.set(n, 2);
  };
  for (const n of g.keys()) if (!state.has(n)) visit(n);
  return cycles;
}

describe('the layers of src/', () => {
  it('reads a real graph (the test can see imports)', () => {
    expect(graph.get('cli/main.ts')).toContain('cli/commands/index.ts');
    expect(files.length).toBeGreaterThan(100);
  });

  it('the core never imports gl, ui, app, labs or cli, nor touches document or window', () => {
    const bad: string[] = [];
    for (const [rel, deps] of graph) {
      if (!CORE.includes(layer(rel))) continue;
      for (const d of deps) if (['gl', 'ui', 'app', 'labs', 'cli'].includes(layer(d)) && d.includes('/')) bad.push(`${rel} → ${d}`);
      if (/\b(document|window)\s*[.[(]|\bglobalThis\.(document|window)\b/.test(stripComments(source.get(rel)!)))
        bad.push(`${rel} uses document/window`);
    }
    expect(bad).toEqual([]);
  });

  it('cli imports only the core (and node: modules)', () => {
    const bad: string[] = [];
    for (const [rel, deps] of graph) {
      if (layer(rel) !== 'cli') continue;
      for (const d of deps) {
        const ok = d.startsWith('node:') || d === 'bunny' || (d.includes('/') && [...CORE, 'cli'].includes(layer(d)));
        if (!ok) bad.push(`${rel} → ${d}`);
      }
    }
    expect(bad).toEqual([]);
  });

  it('ui never imports app or labs', () => {
    const bad = [...graph].flatMap(([rel, deps]) =>
      layer(rel) === 'ui' ? deps.filter((d) => ['app', 'labs'].includes(layer(d)) && d.includes('/')).map((d) => `${rel} → ${d}`) : [],
    );
    expect(bad).toEqual([]);
  });

  it('finds a cycle when there is one (the check below can fail)', () => {
    const g = new Map([
      ['a.ts', ['b.ts']],
      ['b.ts', ['c.ts']],
      ['c.ts', ['a.ts', 'node:fs']],
      ['d.ts', ['a.ts']],
    ]);
    expect(cyclesOf(g)).toEqual(['a.ts → b.ts → c.ts → a.ts']);
    expect(
      cyclesOf(
        new Map([
          ['a.ts', ['b.ts']],
          ['b.ts', []],
        ]),
      ),
    ).toEqual([]);
  });

  it('has no import cycle (type-only imports included)', () => {
    expect(cyclesOf(graph)).toEqual([]);
  });

  it(`no file in src is over ${MAX_LINES} lines (but the known exceptions)`, () => {
    const long = [...source].filter(([, s]) => s.split('\n').length - (s.endsWith('\n') ? 1 : 0) > MAX_LINES).map(([rel]) => rel);
    expect(long.filter((rel) => !LONG_FOR_NOW.has(rel))).toEqual([]);
  });
});
