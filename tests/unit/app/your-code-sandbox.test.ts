// The sandbox worker's script (src/app/your-code/sandbox-source.ts), run here in a vm context that
// stands in for the worker's global: it loads the student's code without eval, numbers their lines,
// takes the network and storage away before their code runs, and every answer is checked.
import { describe, it, expect } from 'vitest';
import vm from 'node:vm';
import {
  workerSource,
  readOutcome,
  readLoad,
  syntaxLine,
  stripExports,
  REMOVED_GLOBALS,
} from '../../../src/app/your-code/sandbox-source.ts';

/** Runs the worker script in a fresh context with a fake worker global; returns the load's answer and a call function. */
function boot(code: string, name: string) {
  const sent: { id: number; json: string }[] = [];
  let onMessage: ((e: { data: unknown }) => void) | null = null;
  const ctx = vm.createContext({
    fetch: () => 'network!',
    XMLHttpRequest: function XMLHttpRequest() {},
    indexedDB: {},
    importScripts: () => {},
    postMessage: (d: { id: number; json: string }) => sent.push(d),
    addEventListener: (type: string, fn: (e: { data: unknown }) => void) => {
      if (type === 'message') onMessage = fn;
    },
  });
  vm.runInContext('var self = globalThis;', ctx);
  // the browser names the script by its sourceURL comment; vm by its filename
  vm.runInContext(workerSource(code, name), ctx, { timeout: 1000, filename: 'your-code.js' });
  return {
    load: readLoad(sent[0]?.json),
    call(args: unknown[], style: 'value' | 'pixels' = 'value') {
      onMessage!({ data: { id: sent.length, style, args: JSON.stringify(args), limit: 1000 } });
      const last = sent[sent.length - 1];
      return readOutcome(last.json);
    },
  };
}

describe('the sandbox worker script', () => {
  it('loads the code (export optional) and answers calls, pixels and values', () => {
    const s = boot('export function line(x1, y1, x2, y2, setPixel) {\n  setPixel(x1, y1);\n  setPixel(x2, y2);\n}\n', 'line');
    expect(s.load).toEqual({ ok: true });
    expect(s.call([1, 2, 3, 4], 'pixels')).toEqual({
      kind: 'pixels',
      pixels: [
        [1, 2],
        [3, 4],
      ],
    });
    const v = boot('function solve(A, b) { return [b[0], NaN, null]; }', 'solve');
    expect(v.call([[], [7]])).toEqual({ kind: 'value', value: [7, { nonFinite: 'NaN' }, null] });
  });

  it('names the student’s own line of a thrown error, at the top level and in a call', () => {
    const s = boot('// one\nfunction f(x) {\n  if (x) throw new Error("bad " + x);\n  return 1;\n}\n', 'f');
    expect(s.call([5])).toEqual({ kind: 'error', message: 'Error: bad 5', line: 3 });
    const top = boot('const a = 1;\nnull.boom;\nfunction f() {}\n', 'f');
    expect(top.load).toMatchObject({ ok: false, line: 2 });
    expect(boot('function g() {}', 'f').load).toMatchObject({ ok: false, message: 'the code defines no function named f' });
  });

  it('takes the network, storage and the message port away before the code runs', () => {
    const probe = `var atTop = [typeof fetch, typeof XMLHttpRequest, typeof indexedDB, typeof importScripts];
function f() { return atTop.concat([typeof postMessage, typeof addEventListener, typeof fetch]); }`;
    const s = boot(probe, 'f');
    expect(s.call([])).toEqual({ kind: 'value', value: Array(7).fill('undefined') });
    expect(REMOVED_GLOBALS).toEqual(
      expect.arrayContaining(['fetch', 'XMLHttpRequest', 'WebSocket', 'indexedDB', 'caches', 'importScripts', 'Worker']),
    );
  });

  it('refuses a function name that is not a name (it is written into the script)', () => {
    expect(() => workerSource('', 'a; fetch(1)')).toThrow(/bad function name/);
  });

  it('strips export as the sandbox program does, keeping the lines', () => {
    const src = 'export default function f() {}\nexport const a = 1;\nexport { a };\n';
    expect(stripExports(src)).toBe('function f() {}\nconst a = 1;\n\n');
  });
});

describe('what the worker sends back is checked', () => {
  it('takes well-formed outcomes', () => {
    expect(readOutcome('{"kind":"pixels","pixels":[[1,2]]}')).toEqual({ kind: 'pixels', pixels: [[1, 2]] });
    expect(readOutcome('{"kind":"error","message":"Error: x","line":4}')).toEqual({ kind: 'error', message: 'Error: x', line: 4 });
    expect(readOutcome('{"kind":"output","limit":10}')).toEqual({ kind: 'output', limit: 10 });
  });
  it('turns anything else into a failing outcome that says what was wrong', () => {
    for (const bad of [
      42,
      '{',
      '[]',
      '{"kind":"value"}',
      '{"kind":"pixels","pixels":[[1]]}',
      '{"kind":"pixels","pixels":{}}',
      '{"kind":"what"}',
    ])
      expect(readOutcome(bad)).toMatchObject({ kind: 'error', message: expect.stringMatching(/^the sandbox sent back/) });
    expect(readOutcome('{"kind":"pixels","pixels":[[1,2],[3,4]]}', 1)).toMatchObject({ kind: 'error' });
    expect(readOutcome('{"kind":"error","message":"x","line":"7"}')).toEqual({ kind: 'error', message: 'x', line: null });
  });
  it('reads the load’s answer and a syntax error’s line', () => {
    expect(readLoad('{"ok":true}')).toEqual({ ok: true });
    expect(readLoad(undefined)).toMatchObject({ ok: false });
    expect(readLoad('{"ok":false,"message":"SyntaxError: x","line":null}')).toEqual({ ok: false, message: 'SyntaxError: x', line: null });
    expect(syntaxLine(4, 'a\nb\nc')).toBe(2); // the code starts on the script's line 3
    expect(syntaxLine(1, 'a\nb')).toBeNull();
    expect(syntaxLine(40, 'a\nb')).toBeNull();
  });
});
