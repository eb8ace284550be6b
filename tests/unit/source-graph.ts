// The repository's modules as TypeScript's parser reads them (syntax only, no type checking):
// what each file imports, re-exports and exports. Comments and strings are not code, so a
// "window" in a comment or "WebGL" in a caption is no import and no use. Used by the
// architecture test and the unused-exports test.
import ts from 'typescript';
import { readFileSync, readdirSync, statSync, existsSync } from 'node:fs';
import { join, dirname, resolve, relative } from 'node:path';

export const REPO = resolve(__dirname, '../..');

export interface ImportEdge {
  /** Repository path of a relative specifier ('src/math/vec3.ts'), else the bare specifier ('node:fs'). */
  target: string;
  /** The names taken: 'default', named ones, '*' for a namespace or a dynamic import read as a whole; none for a side effect or a worker URL. */
  names: string[];
  /** `export … from`: the names this file gives them (parallel to `names`), '*' for `export *`. */
  as?: string[];
  kind: 'import' | 're-export' | 'dynamic' | 'type' | 'url';
  line: number;
}

export interface ExportInfo {
  line: number;
  /** An interface or a type alias (no value at run time). */
  type: boolean;
}

export interface Module {
  /** Repository path, '/'-separated. */
  path: string;
  sf: ts.SourceFile;
  imports: ImportEdge[];
  /** Names this file exports from its own declarations ('default' included). */
  exports: Map<string, ExportInfo>;
}

const CODE = /\.(ts|mts|js|mjs)$/;

function walkDir(dir: string, out: string[]): string[] {
  if (!existsSync(dir)) return out;
  for (const name of readdirSync(dir)) {
    if (name === 'node_modules' || name.endsWith('-snapshots')) continue;
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walkDir(p, out);
    else if (CODE.test(name) && !name.endsWith('.d.ts')) out.push(p);
  }
  return out;
}

/** Code files under the given repository folders (and code files at the top when '.' is among them). */
export function codeFiles(folders: string[]): string[] {
  const out: string[] = [];
  for (const f of folders) {
    if (f === '.')
      out.push(
        ...readdirSync(REPO)
          .filter((name) => CODE.test(name) && statSync(join(REPO, name)).isFile())
          .map((name) => join(REPO, name)),
      );
    else walkDir(join(REPO, f), out);
  }
  return out.map((abs) => relative(REPO, abs).replace(/\\/g, '/'));
}

function resolveSpec(from: string, spec: string): string {
  if (!spec.startsWith('.')) return spec;
  const bare = spec.replace(/\?.*$/, '');
  const abs = resolve(dirname(join(REPO, from)), bare);
  const tries = [abs, abs.replace(/\.js$/, '.ts'), `${abs}.ts`, join(abs, 'index.ts')];
  const hit = tries.find((p) => existsSync(p) && statSync(p).isFile()) ?? abs;
  return relative(REPO, hit).replace(/\\/g, '/');
}

const lineOf = (sf: ts.SourceFile, n: ts.Node) => sf.getLineAndCharacterOfPosition(n.getStart(sf)).line + 1;
const hasModifier = (n: ts.Node, k: ts.SyntaxKind) =>
  ts.canHaveModifiers(n) ? (ts.getModifiers(n) ?? []).some((m) => m.kind === k) : false;

/** What a dynamic import's result is used for: `const { a } = await import()`, `(await import()).a`, else all of it. */
function dynamicNames(call: ts.CallExpression): string[] {
  let n: ts.Node = call;
  while (ts.isParenthesizedExpression(n.parent)) n = n.parent;
  if (!ts.isAwaitExpression(n.parent)) return ['*'];
  n = n.parent;
  while (ts.isParenthesizedExpression(n.parent)) n = n.parent;
  const p = n.parent;
  if (ts.isVariableDeclaration(p) && ts.isObjectBindingPattern(p.name)) {
    const names = p.name.elements.map((e) => (e.propertyName ?? e.name).getText());
    return p.name.elements.some((e) => e.dotDotDotToken) ? ['*'] : names;
  }
  if (ts.isPropertyAccessExpression(p) && p.expression === n) return [p.name.text];
  return ['*'];
}

function bindingNames(name: ts.BindingName, out: string[]): string[] {
  if (ts.isIdentifier(name)) out.push(name.text);
  else for (const e of name.elements) if (!ts.isOmittedExpression(e)) bindingNames(e.name, out);
  return out;
}

function topLevel(sf: ts.SourceFile, path: string, imports: ImportEdge[], exports: Map<string, ExportInfo>): void {
  for (const st of sf.statements) {
    const line = lineOf(sf, st);
    if (ts.isImportDeclaration(st) && ts.isStringLiteral(st.moduleSpecifier)) {
      const c = st.importClause;
      const names: string[] = [];
      if (c?.name) names.push('default');
      if (c?.namedBindings && ts.isNamespaceImport(c.namedBindings)) names.push('*');
      if (c?.namedBindings && ts.isNamedImports(c.namedBindings))
        for (const s of c.namedBindings.elements) names.push((s.propertyName ?? s.name).getText());
      imports.push({ target: resolveSpec(path, st.moduleSpecifier.text), names, kind: 'import', line });
    } else if (ts.isExportDeclaration(st)) {
      const clause = st.exportClause;
      if (st.moduleSpecifier && ts.isStringLiteral(st.moduleSpecifier)) {
        const target = resolveSpec(path, st.moduleSpecifier.text);
        if (!clause) imports.push({ target, names: ['*'], as: ['*'], kind: 're-export', line });
        else if (ts.isNamespaceExport(clause)) imports.push({ target, names: ['*'], as: [clause.name.getText()], kind: 're-export', line });
        else {
          const els = clause.elements;
          imports.push({
            target,
            names: els.map((e) => (e.propertyName ?? e.name).getText()),
            as: els.map((e) => e.name.getText()),
            kind: 're-export',
            line,
          });
        }
      } else if (clause && ts.isNamedExports(clause))
        for (const e of clause.elements) exports.set(e.name.getText(), { line, type: st.isTypeOnly || e.isTypeOnly });
    } else if (ts.isExportAssignment(st)) exports.set('default', { line, type: false });
    else if (hasModifier(st, ts.SyntaxKind.ExportKeyword)) {
      const type = ts.isInterfaceDeclaration(st) || ts.isTypeAliasDeclaration(st);
      if (hasModifier(st, ts.SyntaxKind.DefaultKeyword)) exports.set('default', { line, type });
      else if (ts.isVariableStatement(st))
        for (const d of st.declarationList.declarations) for (const n of bindingNames(d.name, [])) exports.set(n, { line, type });
      else if ('name' in st && st.name && ts.isIdentifier(st.name as ts.Node)) exports.set((st.name as ts.Identifier).text, { line, type });
    }
  }
}

function nested(sf: ts.SourceFile, path: string, imports: ImportEdge[]): void {
  const visit = (n: ts.Node): void => {
    if (
      ts.isCallExpression(n) &&
      n.expression.kind === ts.SyntaxKind.ImportKeyword &&
      n.arguments[0] &&
      ts.isStringLiteralLike(n.arguments[0])
    )
      imports.push({ target: resolveSpec(path, n.arguments[0].text), names: dynamicNames(n), kind: 'dynamic', line: lineOf(sf, n) });
    else if (ts.isImportTypeNode(n) && ts.isLiteralTypeNode(n.argument) && ts.isStringLiteral(n.argument.literal)) {
      const q = n.qualifier ? (ts.isIdentifier(n.qualifier) ? n.qualifier.text : n.qualifier.getText().split('.')[0]) : '*';
      imports.push({ target: resolveSpec(path, n.argument.literal.text), names: [q], kind: 'type', line: lineOf(sf, n) });
    } else if (
      ts.isNewExpression(n) &&
      ts.isIdentifier(n.expression) &&
      n.expression.text === 'URL' &&
      n.arguments?.length === 2 &&
      ts.isStringLiteralLike(n.arguments[0]) &&
      n.arguments[1].getText() === 'import.meta.url'
    )
      imports.push({ target: resolveSpec(path, n.arguments[0].text), names: [], kind: 'url', line: lineOf(sf, n) });
    ts.forEachChild(n, visit);
  };
  visit(sf);
}

/** Reads and parses one file. */
export function readModule(path: string, text = readFileSync(join(REPO, path), 'utf8')): Module {
  const sf = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, /\.m?js$/.test(path) ? ts.ScriptKind.JS : ts.ScriptKind.TS);
  const imports: ImportEdge[] = [];
  const exports = new Map<string, ExportInfo>();
  topLevel(sf, path, imports, exports);
  nested(sf, path, imports);
  return { path, sf, imports, exports };
}

/** Every cycle met by a depth-first walk of a graph, each as "a → b → … → a". */
export function cyclesOf(g: Map<string, string[]>): string[] {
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
