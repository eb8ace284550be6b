// The rules of docs/architecture.md ("Rules of the house"), checked on the source: every import
// (`import`, `export … from`, `import()`, `import('…').T`, `new URL('…', import.meta.url)`) and
// every identifier, read by TypeScript's parser, so comments and strings never count. Each rule
// is one test; a broken rule names the files, lines and imports that break it.
import { describe, it, expect } from 'vitest';
import ts from 'typescript';
import { codeFiles, cyclesOf, readModule, type Module } from './source-graph.ts';

const CORE = ['math', 'raster', 'geometry', 'view', 'shading', 'fractal', 'formats', 'check'];
/** Packages the core may use: plain JavaScript that needs neither the DOM nor Node. Add one only after checking that. */
const CORE_PACKAGES = ['bunny', 'fast-check', 'gl-matrix'];

const modules = codeFiles(['src']).map((p) => readModule(p));
const byPath = new Map(modules.map((m) => [m.path, m]));
/** 'src/math/vec3.ts' → 'math/vec3.ts' ('node:fs' stays). */
const inSrc = (p: string) => (p.startsWith('src/') ? p.slice(4) : p);
/** The top folder of a src path: 'math', 'labs', … ('(root)' for src/main.ts); null for a package. */
const layerOf = (p: string): string | null =>
  p.startsWith('src/') ? (p.slice(4).includes('/') ? p.slice(4, p.indexOf('/', 4)) : '(root)') : null;
const isCore = (p: string) => CORE.includes(layerOf(p) ?? '');

interface Edge {
  from: string;
  to: string;
  line: number;
  text: string;
}
/** Every import of src/ as from → to, relative ones as src paths, packages as their names. */
const edges: Edge[] = modules.flatMap((m) =>
  m.imports.map((i) => ({ from: m.path, to: i.target, line: i.line, text: `${inSrc(m.path)}:${i.line} imports ${inSrc(i.target)}` })),
);
const importsFrom = (pred: (p: string) => boolean) => edges.filter((e) => pred(e.from));

/** Identifiers used as names in code: not a property after a dot (but `globalThis.x`), not a member's own name. */
function identifiersOf(m: Module): { name: string; line: number }[] {
  const out: { name: string; line: number }[] = [];
  const visit = (n: ts.Node): void => {
    if (ts.isIdentifier(n) && !isMemberName(n))
      out.push({ name: n.text, line: m.sf.getLineAndCharacterOfPosition(n.getStart(m.sf)).line + 1 });
    ts.forEachChild(n, visit);
  };
  visit(m.sf);
  return out;
}
function isMemberName(n: ts.Identifier): boolean {
  const p = n.parent;
  if (ts.isPropertyAccessExpression(p) && p.name === n) return !/^(globalThis|self)$/.test(p.expression.getText());
  if (ts.isQualifiedName(p) && p.right === n) return true;
  if (ts.isBindingElement(p) && p.propertyName === n) return true;
  const members = [ts.isPropertyAssignment, ts.isPropertyDeclaration, ts.isPropertySignature, ts.isMethodDeclaration, ts.isMethodSignature];
  if (members.some((is) => is(p)) || ts.isGetAccessor(p) || ts.isSetAccessor(p) || ts.isEnumMember(p))
    return (p as ts.NamedDeclaration).name === n;
  return false;
}

/** Browser globals and DOM types: none of them exists in Node or in a worker's core code. */
const DOM_NAME =
  /^(document|window|navigator|localStorage|sessionStorage|requestAnimationFrame|cancelAnimationFrame|getComputedStyle|matchMedia|customElements|Document|Window|Element|Node|NodeList|HTML\w*|SVG\w*|CSS\w*|DOM\w*|CanvasRenderingContext2D|OffscreenCanvas\w*|ImageBitmap\w*|ImageData|Path2D|WebGL\w*|Image|MouseEvent|PointerEvent|KeyboardEvent|TouchEvent|WheelEvent|DragEvent|FocusEvent|InputEvent|ClipboardEvent|ResizeObserver|MutationObserver|IntersectionObserver|FileReader|DataTransfer)$/;
/** WebGL object set-up and drawing calls (`gl.createBuffer(…)`, …). */
const GL_CALL =
  /^(createShader|createProgram|createBuffer|createVertexArray|createTexture|createFramebuffer|createRenderbuffer|shaderSource|compileShader|linkProgram|useProgram|bufferData|bufferSubData|vertexAttribPointer|enableVertexAttribArray|bindVertexArray|bindBuffer|texImage2D|drawArrays|drawElements|readPixels|getUniformLocation|getAttribLocation)$/;

/** `x.name(…)` calls in a module whose method name matches. */
function methodCalls(m: Module, name: RegExp): { name: string; line: number }[] {
  const out: { name: string; line: number }[] = [];
  const visit = (n: ts.Node): void => {
    if (ts.isCallExpression(n) && ts.isPropertyAccessExpression(n.expression) && name.test(n.expression.name.text))
      out.push({ name: n.expression.name.text, line: m.sf.getLineAndCharacterOfPosition(n.getStart(m.sf)).line + 1 });
    ts.forEachChild(n, visit);
  };
  visit(m.sf);
  return out;
}

/** `getContext('webgl2')` and the like: a WebGL context asked for. */
function webglContexts(m: Module): number[] {
  const out: number[] = [];
  const visit = (n: ts.Node): void => {
    if (
      ts.isCallExpression(n) &&
      ts.isPropertyAccessExpression(n.expression) &&
      n.expression.name.text === 'getContext' &&
      n.arguments[0] &&
      ts.isStringLiteralLike(n.arguments[0]) &&
      /webgl/i.test(n.arguments[0].text)
    )
      out.push(m.sf.getLineAndCharacterOfPosition(n.getStart(m.sf)).line + 1);
    ts.forEachChild(n, visit);
  };
  visit(m.sf);
  return out;
}

const labFolder = (p: string) => (/^src\/labs\/[^/]+\//.test(p) ? p.split('/')[2] : null);

describe('the rules of the house (docs/architecture.md)', () => {
  it('reads a real graph: imports, dynamic imports and worker URLs are seen, comments and strings are not', () => {
    expect(edges.some((e) => e.from === 'src/cli/main.ts' && e.to === 'src/cli/commands/index.ts')).toBe(true);
    expect(edges.some((e) => e.from.startsWith('src/labs/line/') && e.to === 'src/labs/line/page.ts')).toBe(true);
    expect(modules.length).toBeGreaterThan(100);
    const probe = readModule(
      'src/math/probe.ts',
      "// import '../ui/dom.ts'; document.body\nconst s = 'window.open(1)';\nimport { h } from '../ui/dom.ts';\nnew Worker(new URL('./w.ts', import.meta.url));\nexport const d = (x: HTMLElement) => globalThis.document;\n",
    );
    expect(probe.imports.map((i) => `${i.kind} ${i.target}`)).toEqual(['import src/ui/dom.ts', 'url src/math/w.ts']);
    expect(identifiersOf(probe).filter((i) => DOM_NAME.test(i.name))).toEqual([
      { name: 'HTMLElement', line: 5 },
      { name: 'document', line: 5 },
    ]);
  });

  it('the core (math raster geometry view shading fractal formats check) imports no gl, ui, app, labs or cli, and no Node module or DOM package', () => {
    const bad = importsFrom(isCore)
      .filter((e) => (layerOf(e.to) === null ? !CORE_PACKAGES.includes(e.to.split('/')[0]) : !isCore(e.to)))
      .map((e) => e.text);
    expect(bad, `the core must run in Node, workers and the browser alike; these imports leave it:\n${bad.join('\n')}`).toEqual([]);
  });

  it('the core uses no DOM global or DOM type (document, window, HTMLElement, CanvasRenderingContext2D, WebGL…)', () => {
    const bad = modules
      .filter((m) => isCore(m.path))
      .flatMap((m) =>
        identifiersOf(m)
          .filter((i) => DOM_NAME.test(i.name))
          .map((i) => `${inSrc(m.path)}:${i.line} uses ${i.name}`),
      );
    expect(bad, `the core never touches the DOM:\n${bad.join('\n')}`).toEqual([]);
  });

  it('gl imports only the core (and its own folder)', () => {
    const bad = importsFrom((p) => layerOf(p) === 'gl')
      .filter((e) => (layerOf(e.to) === null ? !CORE_PACKAGES.includes(e.to.split('/')[0]) : !isCore(e.to) && layerOf(e.to) !== 'gl'))
      .map((e) => e.text);
    expect(bad, `gl may import only the core:\n${bad.join('\n')}`).toEqual([]);
  });

  it('ui never imports app, labs or cli', () => {
    const bad = importsFrom((p) => layerOf(p) === 'ui')
      .filter((e) => ['app', 'labs', 'cli'].includes(layerOf(e.to) ?? ''))
      .map((e) => e.text);
    expect(bad, `ui is below app and labs:\n${bad.join('\n')}`).toEqual([]);
  });

  it('app never imports labs or cli (src/main.ts hands the manifest to the router)', () => {
    const bad = importsFrom((p) => layerOf(p) === 'app')
      .filter((e) => ['labs', 'cli'].includes(layerOf(e.to) ?? ''))
      .map((e) => e.text);
    expect(bad, `app is below labs:\n${bad.join('\n')}`).toEqual([]);
  });

  it('labs never import each other: a lab folder imports no other lab folder; only labs/index.ts (the manifest) imports a lab, its lab.ts', () => {
    const bad = importsFrom((p) => layerOf(p) === 'labs')
      .filter((e) => {
        const to = labFolder(e.to);
        if (layerOf(e.to) === 'cli') return true;
        if (to === null || to === labFolder(e.from)) return false;
        return !(e.from === 'src/labs/index.ts' && e.to === `src/labs/${to}/lab.ts`);
      })
      .map((e) => e.text);
    expect(bad, `a lab reaches into another lab (or the cli):\n${bad.join('\n')}`).toEqual([]);
  });

  it('cli imports only the core (check included), its own folder and Node; a command is imported only by commands/index.ts', () => {
    const cli = importsFrom((p) => layerOf(p) === 'cli');
    const bad = cli
      .filter((e) =>
        layerOf(e.to) === null
          ? !e.to.startsWith('node:') && !CORE_PACKAGES.includes(e.to.split('/')[0])
          : !isCore(e.to) && layerOf(e.to) !== 'cli',
      )
      .map((e) => e.text);
    const commands = new Set(
      cli.filter((e) => e.from === 'src/cli/commands/index.ts' && e.to.startsWith('src/cli/commands/')).map((e) => e.to),
    );
    for (const e of edges)
      if (commands.has(e.to) && e.from !== 'src/cli/commands/index.ts')
        bad.push(`${e.text} (a command: share its helper through a module of its own)`);
    expect(bad, `cli runs over the core only:\n${bad.join('\n')}`).toEqual([]);
  });

  it('WebGL is asked for and called only under src/gl (no getContext("webgl2"), WebGL types or gl.createBuffer… elsewhere)', () => {
    const bad = modules
      .filter((m) => layerOf(m.path) !== 'gl')
      .flatMap((m) => [
        ...webglContexts(m).map((line) => `${inSrc(m.path)}:${line} asks for a WebGL context`),
        ...identifiersOf(m)
          .filter((i) => /^WebGL\w*$/.test(i.name))
          .map((i) => `${inSrc(m.path)}:${i.line} uses ${i.name}`),
        ...methodCalls(m, GL_CALL).map((c) => `${inSrc(m.path)}:${c.line} calls ${c.name}`),
      ]);
    expect(bad, `WebGL belongs to src/gl:\n${bad.join('\n')}`).toEqual([]);
  });

  it('src/gl/program.ts makes every shader, program, buffer and vertex array', () => {
    const bad = modules
      .filter((m) => layerOf(m.path) === 'gl' && m.path !== 'src/gl/program.ts')
      .flatMap((m) =>
        methodCalls(m, /^(create|delete)(Shader|Program|Buffer|VertexArray)$/).map((c) => `${inSrc(m.path)}:${c.line} calls ${c.name}`),
      );
    expect(bad, `WebGL set-up outside program.ts:\n${bad.join('\n')}`).toEqual([]);
  });

  it('a renderer is created as a value or an error: each `class X implements Renderer` has `createX(width, height): GlResult<X>`, and nothing outside src/gl news one', () => {
    const bad: string[] = [];
    const renderers: string[] = [];
    const classes = modules
      .filter((m) => layerOf(m.path) === 'gl')
      .flatMap((m) => m.sf.statements.filter(ts.isClassDeclaration).map((c) => ({ m, c, name: c.name?.text ?? '' })));
    const heritage = (c: ts.ClassDeclaration, token: ts.SyntaxKind) =>
      (c.heritageClauses ?? []).filter((h) => h.token === token).flatMap((h) => h.types.map((t) => t.expression.getText()));
    const isRenderer = (name: string): boolean => {
      const k = classes.find((x) => x.name === name);
      return (
        !!k &&
        (heritage(k.c, ts.SyntaxKind.ImplementsKeyword).includes('Renderer') ||
          heritage(k.c, ts.SyntaxKind.ExtendsKeyword).some(isRenderer))
      );
    };
    for (const { m, c, name } of classes) {
      const mods = (ts.getModifiers(c) ?? []).map((x) => x.kind);
      if (!isRenderer(name) || !mods.includes(ts.SyntaxKind.ExportKeyword) || mods.includes(ts.SyntaxKind.AbstractKeyword)) continue;
      renderers.push(name);
      const factory = new RegExp(
        `export (const create${name} = \\([^)]*\\): GlResult<${name}>|function create${name}\\([^)]*\\): GlResult<${name}>)`,
      );
      if (!factory.test(m.sf.text)) bad.push(`${inSrc(m.path)}: ${name} has no exported create${name}(width, height): GlResult<${name}>`);
    }
    for (const m of modules.filter((m) => layerOf(m.path) !== 'gl')) {
      const visit = (n: ts.Node): void => {
        if (ts.isNewExpression(n) && ts.isIdentifier(n.expression) && renderers.includes(n.expression.text))
          bad.push(
            `${inSrc(m.path)}:${m.sf.getLineAndCharacterOfPosition(n.getStart(m.sf)).line + 1} news ${n.expression.text} (use create${n.expression.text})`,
          );
        ts.forEachChild(n, visit);
      };
      visit(m.sf);
    }
    expect(renderers.length, 'the renderer classes of src/gl are found').toBeGreaterThanOrEqual(4);
    expect(bad, `renderers are made by their createX, which answers { ok, value } | { ok: false, error }:\n${bad.join('\n')}`).toEqual([]);
  });

  it('finds a cycle when there is one (the two checks below can fail)', () => {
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

  it('has no import circle between files (type-only imports included)', () => {
    const g = new Map(modules.map((m) => [inSrc(m.path), m.imports.filter((i) => byPath.has(i.target)).map((i) => inSrc(i.target))]));
    const cycles = cyclesOf(g);
    expect(cycles, `import circles:\n${cycles.join('\n')}`).toEqual([]);
  });

  it('has no cycle between folders (a folder that imports another is never imported by it)', () => {
    const g = new Map<string, Set<string>>();
    const why = new Map<string, string>();
    for (const e of edges) {
      const a = layerOf(e.from),
        b = layerOf(e.to);
      if (a === null || b === null || a === b) continue;
      if (!g.has(a)) g.set(a, new Set());
      g.get(a)!.add(b);
      if (!why.has(`${a}→${b}`)) why.set(`${a}→${b}`, e.text);
    }
    const cycles = cyclesOf(new Map([...g].map(([k, v]) => [k, [...v]])));
    const explain = cycles.map((c) => {
      const steps = c.split(' → ');
      return `${c}\n${steps
        .slice(1)
        .map((b, i) => `  ${why.get(`${steps[i]}→${b}`)}`)
        .join('\n')}`;
    });
    expect(cycles, `folders in a circle (one example import per step):\n${explain.join('\n')}`).toEqual([]);
  });
});
