#!/usr/bin/env node
// The CLI. It runs the compiled build, dist-cli/icg.cjs (made by `npm ci` through the `prepare`
// script, or `npm run build:cli`; see scripts/build-cli.js), while every file it was built from is
// unchanged (same size and mtime as listed in dist-cli/inputs.json), compiled with V8's code cache
// (dist-cli/icg.cache) so that it starts about as fast as bare node. Otherwise, or with no build,
// it runs the TypeScript directly through tsx, as before, so `npx icg` works in any state of the tree.
import { readFileSync, statSync, writeFileSync, renameSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { Script } from 'node:vm';
import { dirname } from 'node:path';

const root = new URL('../', import.meta.url);
const dist = new URL('dist-cli/', root);

/** The build's manifest when the build is there and current, else null. */
function currentBuild() {
  let manifest;
  try {
    manifest = JSON.parse(readFileSync(new URL('inputs.json', dist), 'utf8'));
  } catch {
    return null; // not built
  }
  const inputs = manifest?.inputs;
  if (!inputs || typeof manifest.entry !== 'string') return null;
  for (const [path, [size, mtimeMs]] of Object.entries(inputs)) {
    const s = statSync(new URL(path, root), { throwIfNoEntry: false });
    if (!s || s.size !== size || s.mtimeMs !== mtimeMs) return null; // edited since the build
  }
  return manifest;
}

/**
 * The bundle's exports: compiled as CommonJS in the same wrapper as scripts/build-cli.js, with the
 * cache. Its require() resolves from the project (bunny and fast-check are loaded from node_modules).
 */
function loadBuild(manifest) {
  const file = fileURLToPath(new URL(manifest.entry, dist));
  const cacheFile = manifest.cache ? fileURLToPath(new URL(manifest.cache, dist)) : null;
  let cachedData;
  try {
    if (cacheFile) cachedData = readFileSync(cacheFile);
  } catch {
    cachedData = undefined;
  }
  const code = `(function (exports, require, module, __filename, __dirname) {${readFileSync(file, 'utf8')}\n})`;
  const script = new Script(code, { filename: file, cachedData });
  const mod = { exports: {} };
  script.runInThisContext().call(mod.exports, mod.exports, createRequire(new URL('package.json', root)), mod, file, dirname(file));
  if (cacheFile && (!cachedData || script.cachedDataRejected)) {
    // another Node than the one that built it: make the cache for this one (best effort)
    try {
      const tmp = `${cacheFile}.${process.pid}`;
      writeFileSync(tmp, script.createCachedData());
      renameSync(tmp, cacheFile);
    } catch {
      // a read-only tree: start without the cache
    }
  }
  return mod.exports;
}

const manifest = currentBuild();
let main;
if (manifest) ({ main } = loadBuild(manifest));
else {
  const { register } = await import('tsx/esm/api');
  register();
  ({ main } = await import('../src/cli/main.ts'));
}
process.exitCode = await main(process.argv.slice(2));
