// Pyodide's files (the npm package `pyodide`) served from the app's own origin under pyodide/:
// copied into the build (never committed) and served by the dev server from node_modules, so
// Python on the Your code panel works offline and fetches nothing from elsewhere.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import type { Plugin } from 'vite';

/** The files the page fetches and hands into the sandbox (src/app/your-code/python-bundle.ts). */
export const PYODIDE_FILES = ['pyodide.js', 'pyodide.asm.mjs', 'pyodide.asm.wasm', 'python_stdlib.zip', 'pyodide-lock.json'];

const pyodideDir = () => dirname(createRequire(import.meta.url).resolve('pyodide/package.json'));

export function pyodideFiles(): Plugin {
  return {
    name: 'icg-pyodide-files',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /\/pyodide\/([\w.-]+)$/.exec((req.url ?? '').split('?')[0]);
        if (!m || !PYODIDE_FILES.includes(m[1])) return next();
        res.setHeader('Content-Type', m[1].endsWith('.wasm') ? 'application/wasm' : 'application/octet-stream');
        res.end(readFileSync(join(pyodideDir(), m[1])));
      });
    },
    generateBundle() {
      for (const f of PYODIDE_FILES)
        this.emitFile({ type: 'asset', fileName: `pyodide/${f}`, source: readFileSync(join(pyodideDir(), f)) });
    },
  };
}
