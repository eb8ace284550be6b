// Every export of src/ is imported somewhere: by src/, the tests, the benchmarks or the scripts. An
// export nothing imports is either dead code or a name that should be the module's own (drop the
// `export`). Names are followed through re-exports (`export { x } from`, `export * from`); a
// namespace import or a dynamic import used as a whole counts as a use of every export. A type
// (interface or type alias) that its own file uses may stay exported: it names a parameter or a
// result of that file's exported functions for their callers.
import { describe, it, expect } from 'vitest';
import ts from 'typescript';
import { codeFiles, readModule, type Module } from './source-graph.ts';

/** Exports kept although nothing in the repository imports them, each with its reason. */
const KEEP: Record<string, string> = {};

/** Whether a module names `name` besides declaring it. */
function usesOwn(m: Module, name: string): boolean {
  let count = 0;
  const visit = (n: ts.Node): void => {
    if (ts.isIdentifier(n) && n.text === name) count++;
    ts.forEachChild(n, visit);
  };
  visit(m.sf);
  return count > 1;
}

/** `path#name` of every export of `mods` that no module imports, directly or through a re-export. */
export function unusedExports(mods: Module[], inScope: (path: string) => boolean): string[] {
  const byPath = new Map(mods.map((m) => [m.path, m]));
  const used = new Set<string>();
  const reexports = (m: Module) => m.imports.filter((i) => i.kind === 're-export');
  const exported = (path: string, seen = new Set<string>()): Set<string> => {
    const m = byPath.get(path);
    const out = new Set<string>(m ? m.exports.keys() : []);
    if (!m || seen.has(path)) return out;
    seen.add(path);
    for (const r of reexports(m))
      r.as!.forEach((as, k) =>
        as === '*' ? exported(r.target, seen).forEach((n) => n !== 'default' && out.add(n)) : out.add(as) && k >= 0,
      );
    return out;
  };
  const use = (path: string, name: string, seen = new Set<string>()): void => {
    const m = byPath.get(path);
    if (!m || seen.has(`${path}#${name}`)) return;
    seen.add(`${path}#${name}`);
    for (const n of name === '*' ? exported(path) : [name]) {
      if (m.exports.has(n)) used.add(`${path}#${n}`);
      for (const r of reexports(m))
        r.as!.forEach((as, k) => {
          if (as === n) {
            used.add(`${path}#${n}`);
            use(r.target, r.names[k], seen);
          } else if (as === '*' && exported(r.target).has(n)) use(r.target, n, seen);
        });
    }
    if (name === '*') for (const r of reexports(m)) if (r.as!.includes('*')) use(r.target, '*', seen);
  };
  for (const m of mods) for (const i of m.imports) if (i.kind !== 're-export') for (const n of i.names) use(i.target, n);
  const out: string[] = [];
  for (const m of mods) {
    if (!inScope(m.path)) continue;
    for (const [n, e] of m.exports) if (!used.has(`${m.path}#${n}`) && !(e.type && usesOwn(m, n))) out.push(`${m.path}:${e.line} ${n}`);
    for (const r of reexports(m))
      r.as!.forEach((as) => as !== '*' && !used.has(`${m.path}#${as}`) && out.push(`${m.path}:${r.line} ${as} (re-exported)`));
  }
  return out;
}

const mods = codeFiles(['src', 'tests', 'bench', 'scripts', 'bin', '.']).map((p) => readModule(p));

describe('exports of src/', () => {
  it('finds an unused export, also behind re-exports (the check below can fail)', () => {
    const probe = [
      readModule(
        'src/a.ts',
        'export const used = 1;\nexport const unused = 2;\nexport interface Shape { n: number }\nexport const make = (): Shape => ({ n: used });\nexport interface Alone { n: number }\n',
      ),
      readModule('src/barrel.ts', "export { make, unused as renamed } from './a.ts';\nexport * from './c.ts';\n"),
      readModule('src/c.ts', 'export const viaStar = 3;\nexport const notViaStar = 4;\n'),
      readModule('tests/user.test.ts', "import { used } from '../src/a.ts';\nimport { make, viaStar } from '../src/barrel.ts';\n"),
    ];
    expect(unusedExports(probe, (p) => p.startsWith('src/'))).toEqual([
      'src/a.ts:2 unused',
      'src/a.ts:5 Alone',
      'src/barrel.ts:1 renamed (re-exported)',
      'src/c.ts:2 notViaStar',
    ]);
  });

  it('every export is imported somewhere (src, tests, bench, scripts)', () => {
    const unused = unusedExports(mods, (p) => p.startsWith('src/')).filter((u) => !(u.replace(/:\d+ /, '#').split(' ')[0] in KEEP));
    expect(unused, `exports nothing imports (drop the export, or the code if nothing uses it):\n${unused.join('\n')}`).toEqual([]);
  });
});
