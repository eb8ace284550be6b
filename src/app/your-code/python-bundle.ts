// Python on the Your code panel: Pyodide's files, fetched once from the app's own origin (the build
// ships them under pyodide/, scripts/pyodide-plugin.ts) when Python is first chosen, and handed into
// the same sandbox frame as JavaScript: the loader and runtime as the workers' program text, the
// wasm and the standard library as bytes. The sandbox itself fetches nothing.
import type { FunctionName, Json } from '../../check/types.ts';
import { PROTOCOL } from '../../check/harness/protocol.ts';
import { pythonGlue, PYODIDE_BASE } from './python-glue.ts';
import { sandboxFrame, type FrameFiles } from './sandbox-frame.ts';
import { workerSandbox, type Sandbox } from './sandbox-worker.ts';

/** Pyodide's start in a fresh worker (the wasm compiled, the standard library unpacked) plus the code's top level. */
const PYTHON_LOAD_LIMIT_MS = 60_000;

export interface PythonBundle {
  program: string;
  files: FrameFiles;
}

const DIR = 'pyodide/';
const TEXT = ['pyodide.js', 'pyodide.asm.mjs', 'pyodide-lock.json'];
const BYTES = ['pyodide.asm.wasm', 'python_stdlib.zip'];

/** Reads a response's body, telling how many bytes came so far. */
async function body(r: Response, onBytes: (n: number) => void): Promise<Uint8Array> {
  const reader = r.body?.getReader();
  if (!reader) return new Uint8Array(await r.arrayBuffer());
  const parts: Uint8Array[] = [];
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    parts.push(value);
    n += value.length;
    onBytes(n);
  }
  const out = new Uint8Array(n);
  let at = 0;
  for (const p of parts) out.set(p, (at += p.length) - p.length);
  return out;
}

/** The runtime as a classic script: the ES module's one export and import.meta taken out. */
export function classicRuntime(asm: string): string {
  return asm
    .replace(/import\.meta\.url/g, JSON.stringify(`${PYODIDE_BASE}pyodide.asm.mjs`))
    .replace(/export default _createPyodideModule;?/, '');
}
// Pyodide's loader refuses a classic worker (one where importScripts works); ours is one, but loads
// no script by importScripts: it is taken away, and the loader is given its runtime instead.
const PRELUDE = "self.importScripts = function () { throw new TypeError('the sandbox loads no scripts'); };\n";
const noSourceMap = (js: string) => js.replace(/\/\/# sourceMappingURL=\S+/g, '');

/** Each function's parameter kinds, as the Python harness reads them (ints stay ints). */
const kinds = (): Record<string, string[]> =>
  Object.fromEntries(Object.entries(PROTOCOL).map(([name, p]) => [name, p.params.map((q) => q.kind)]));

async function fetchBundle(base: string, onProgress: (fraction: number) => void): Promise<PythonBundle> {
  const names = [...TEXT, ...BYTES];
  const got = new Map<string, number>();
  const sizes = new Map<string, number>();
  const tell = () => {
    const total = [...sizes.values()].reduce((a, b) => a + b, 0);
    const done = [...got.values()].reduce((a, b) => a + b, 0);
    if (total > 0) onProgress(Math.min(1, done / total));
  };
  const all = await Promise.all(
    names.map(async (f) => {
      const r = await fetch(new URL(DIR + f, base).href);
      if (!r.ok) throw new Error(`${f} did not load (HTTP ${r.status})`);
      sizes.set(f, Number(r.headers.get('Content-Length')) || 0);
      return body(r, (n) => (got.set(f, n), tell()));
    }),
  );
  const file = (f: string) => all[names.indexOf(f)];
  const text = (f: string) => new TextDecoder().decode(file(f));
  const buffer = (f: string) => file(f).buffer as ArrayBuffer;
  const program =
    PRELUDE +
    noSourceMap(text('pyodide.js')) +
    '\n' +
    classicRuntime(text('pyodide.asm.mjs')) +
    '\n' +
    pythonGlue(kinds()) +
    '//# sourceURL=icg-python.js\n';
  return {
    program,
    files: {
      'pyodide-lock.json': text('pyodide-lock.json'),
      'pyodide.asm.wasm': buffer('pyodide.asm.wasm'),
      'python_stdlib.zip': buffer('python_stdlib.zip'),
    },
  };
}

let bundle: Promise<PythonBundle> | null = null;
const listeners = new Set<(fraction: number) => void>();

/** Pyodide's files, fetched once (a failed fetch is tried again next time); onProgress gets 0…1. */
export function loadPython(onProgress: (fraction: number) => void = () => {}, base = document.baseURI): Promise<PythonBundle> {
  listeners.add(onProgress);
  if (!bundle) {
    const mine = fetchBundle(base, (f) => listeners.forEach((l) => l(f)));
    bundle = mine;
    mine.catch(() => {
      if (bundle === mine) bundle = null;
    });
  }
  const p = bundle;
  void p.then(
    () => listeners.delete(onProgress),
    () => listeners.delete(onProgress),
  );
  return p;
}

/** A sandbox running the student's Python function `name` (the same frame, limits and answers as JavaScript's). */
function pythonSandbox(b: PythonBundle, code: string, name: string, o: { signal?: AbortSignal } = {}): Sandbox {
  const sb = workerSandbox(code, name, { ...o, loadMs: PYTHON_LOAD_LIMIT_MS, frame: () => sandboxFrame(b.program, document, b.files) });
  const proto = PROTOCOL[name as FunctionName];
  return {
    ...sb,
    // the Python function takes the harness's parameters (intensity's object spread into its values)
    call: (style, args, signal, limit) => sb.call(style, (proto?.flatten?.(args as Json[]) ?? args) as Json[], signal, limit),
  };
}

/** The sandbox for the chosen language: Python's files fetched first ("Loading Python… 40 %"); a sentence when they cannot be. */
export async function openSandbox(
  lang: 'js' | 'python',
  code: string,
  name: string,
  signal: AbortSignal,
  say: (text: string) => void,
): Promise<Sandbox | string> {
  if (lang === 'js') return workerSandbox(code, name, { signal });
  try {
    const before = 'Loading Python…';
    say(before);
    const b = await loadPython((f) => say(`${before} ${Math.round(f * 100)} %`));
    say('Starting Python in the sandbox…');
    return pythonSandbox(b, code, name, { signal });
  } catch (e) {
    return `Python could not be loaded (${e instanceof Error ? e.message : String(e)}). Try again, or reload the page.`;
  }
}
