// Builds the CLI into plain JavaScript, so that `icg` starts without compiling TypeScript (tsx) at
// every call. Run by `npm ci` (the `prepare` script) and by `npm run build:cli`. It writes dist-cli/:
// - icg.cjs: src/cli/main.ts and everything it imports, one CommonJS file. CommonJS because Node 20
//   can load it through vm.Script with V8's code cache (no compile at start; ES modules have no code
//   cache before Node 22), and bin/icg.js does so;
// - icg.cache: that code cache, made here by running the bundle's top level once;
// - fractal-worker.mjs: the worker_threads entry of `icg fractal`;
// - inputs.json: every file the bundles were made from with its size and mtime, taken before the
//   build: bin/icg.js uses the build only while all of them are unchanged (and falls back to tsx
//   otherwise), so an edited source never runs from a stale build.
// Two packages stay in node_modules and load only when used: bunny (the bunny body; a dynamic import
// already) and fast-check (icg check's generators), through a namespace whose properties require it
// on first use — at start they would cost more than the rest of the CLI together.
//
// esbuild comes with tsx and vite (node_modules/esbuild). `node scripts/build-cli.js --out DIR`
// builds elsewhere (the unit test does).
import { build } from 'esbuild';
import { mkdirSync, readdirSync, readFileSync, statSync, writeFileSync, renameSync, rmSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { Script } from 'node:vm';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const outIndex = args.indexOf('--out');
const outDir = outIndex >= 0 ? resolve(args[outIndex + 1]) : join(root, 'dist-cli');

/** size and mtime of a file, as bin/icg.js compares them */
function stamp(file) {
  const s = statSync(file);
  return [s.size, s.mtimeMs];
}

function walk(dir, found = new Map()) {
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) walk(p, found);
    else if (e.isFile()) found.set(p, stamp(p));
  }
  return found;
}

const before = walk(join(root, 'src')); // before the build: a file edited meanwhile reads as changed
const started = Date.now();
// a fresh directory beside the old one, swapped in at the end: a running `icg` never sees half a build
const tmp = `${outDir}.tmp-${process.pid}`;
rmSync(tmp, { recursive: true, force: true });
mkdirSync(tmp, { recursive: true });
try {
  const common = {
    absWorkingDir: root,
    bundle: true,
    platform: 'node',
    target: 'node20',
    metafile: true,
    logLevel: 'warning',
    legalComments: 'none',
  };
  const lazy = await lazyPlugin();
  const cli = await build({
    ...common,
    entryPoints: ['src/cli/main.ts'],
    outfile: join(tmp, 'icg.cjs'),
    format: 'cjs',
    supported: { 'dynamic-import': false }, // import() of bundled modules becomes require(): vm.Script has no import()
    define: { 'import.meta.url': '__icgImportMetaUrl' }, // fractal-workers.ts finds its worker beside the bundle
    banner: { js: 'var __icgImportMetaUrl = require("node:url").pathToFileURL(__filename).href;' },
    logOverride: { 'empty-import-meta': 'silent' }, // import.meta.resolve: only on the TypeScript path
    external: ['bunny'],
    plugins: [lazy],
  });
  const worker = await build({
    ...common,
    entryPoints: ['src/cli/fractal-worker.ts'],
    outfile: join(tmp, 'fractal-worker.mjs'),
    format: 'esm',
  });
  writeFileSync(join(tmp, 'icg.cache'), codeCache(join(tmp, 'icg.cjs'), join(outDir, 'icg.cjs')));
  const result = { metafile: { inputs: { ...cli.metafile.inputs, ...worker.metafile.inputs } } };
  const inputs = {};
  for (const input of Object.keys(result.metafile.inputs)) {
    const abs = resolve(root, input.replace(/^[a-z-]+:/, ''));
    if (input.startsWith('icg-lazy:') || !statSync(abs, { throwIfNoEntry: false })) continue; // generated modules
    inputs[relative(root, abs).split(sep).join('/')] = before.get(abs) ?? stamp(abs);
  }
  const manifest = { built: new Date(started).toISOString(), entry: 'icg.cjs', cache: 'icg.cache', inputs };
  writeFileSync(join(tmp, 'inputs.json'), JSON.stringify(manifest, null, 1) + '\n');
  rmSync(outDir, { recursive: true, force: true });
  renameSync(tmp, outDir);
  const n = Object.keys(inputs).length;
  console.log(`build-cli: ${relative(root, outDir) || outDir}/icg.cjs from ${n} files in ${Date.now() - started} ms`);
} catch (e) {
  rmSync(tmp, { recursive: true, force: true });
  console.error(`build-cli: ${e instanceof Error ? e.message : e}`);
  process.exitCode = 1;
}

/** The CommonJS wrapper the bundle is compiled in; bin/icg.js uses the same text, so that the cache fits. */
function wrap(code) {
  return `(function (exports, require, module, __filename, __dirname) {${code}\n})`;
}

/** V8's code cache of the bundle after its top level ran (the functions compiled so far included). */
function codeCache(file, finalName) {
  const script = new Script(wrap(readFileSync(file, 'utf8')), { filename: finalName }); // the name stack traces will show
  const mod = { exports: {} };
  script.runInThisContext().call(mod.exports, mod.exports, createRequire(finalName), mod, finalName, dirname(finalName));
  return script.createCachedData();
}

/** `import * as fc from 'fast-check'` as a namespace whose properties require the package when first read. */
async function lazyPlugin() {
  const keys = Object.keys(await import('fast-check')).filter((k) => k !== 'default');
  const contents = [
    'let m;',
    'const load = () => (m ??= require("fast-check"));',
    `for (const k of ${JSON.stringify(keys)}) Object.defineProperty(exports, k, { enumerable: true, get: () => load()[k] });`,
  ].join('\n');
  return {
    name: 'icg-lazy',
    setup(b) {
      b.onResolve({ filter: /^fast-check$/ }, (args) =>
        args.namespace === 'icg-lazy' ? { path: 'fast-check', external: true } : { path: 'fast-check', namespace: 'icg-lazy' },
      );
      b.onLoad({ filter: /.*/, namespace: 'icg-lazy' }, () => ({ contents, loader: 'js', resolveDir: root }));
    },
  };
}
