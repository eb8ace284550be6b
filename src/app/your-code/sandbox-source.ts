// The text of the sandbox worker and the checks on what it sends back, kept apart from the Worker
// itself so that unit tests can read them. The page's Content-Security-Policy is inherited by a
// worker made from a Blob: it forbids eval and new Function there (and any fetch or import() from
// elsewhere, a welcome second wall). So the student's code is not evaluated by __icg.load: it is
// written into the worker's own script, inside a function that is only called by __icg.load
// (through a stand-in for `Function` while it loads), after the network and storage are gone.
import { SANDBOX_PROGRAM, OUTPUT_LIMIT } from '../../check/sandbox-program.ts';
import { stripExports } from '../../check/strip-exports.ts';
import type { Json, Outcome } from '../../check/types.ts';

/** What the worker may no longer reach once it starts: network, storage, other workers, messages out. */
export const REMOVED_GLOBALS = [
  'fetch',
  'XMLHttpRequest',
  'WebSocket',
  'WebSocketStream',
  'WebTransport',
  'EventSource',
  'indexedDB',
  'caches',
  'cookieStore',
  'importScripts',
  'Worker',
  'SharedWorker',
  'BroadcastChannel',
  'navigator',
  'storageFoundation',
  'FileSystemHandle',
  'requestFileSystem',
  'webkitRequestFileSystem',
] as const;

/** The sandbox program numbers the student's lines from the script's line 3 (its `lineOffset` of 2). */
export const CODE_FIRST_LINE = 3;

/** "export" is optional in the student's file: the rules the sandbox program's strip() applies too. */
export { stripExports };

const NAME = /^[A-Za-z_$][\w$]*$/;

/**
 * The worker's script: line 1 takes the network and storage away, lines 2… hold the student's code
 * inside a function (not run yet), then the sandbox program and the message glue, which loads the
 * code and answers `{ id, style, args, limit }` with `{ id, json }` (id 0: the load's answer).
 */
export function workerSource(code: string, name: string): string {
  if (!NAME.test(name)) throw new Error(`bad function name ${name}`);
  const removed = JSON.stringify(REMOVED_GLOBALS);
  const line1 =
    `(function(g){var n=${removed};for(var i=0;i<n.length;i++){try{Object.defineProperty(g,n[i],{value:undefined,writable:false,configurable:false});}catch(e){}}})(self);` +
    `var __icgMake = function () {`;
  const glue = String.raw`
(function (g) {
  'use strict';
  var post = g.postMessage.bind(g);
  var listen = g.addEventListener.bind(g);
  var RealFunction = g.Function;
  var make = __icgMake;
  var loaded;
  g.Function = function () { return make; };
  try { loaded = g.__icg.load('', ${JSON.stringify(name)}); } finally { g.Function = RealFunction; }
  ['postMessage', 'onmessage', 'addEventListener', 'removeEventListener'].forEach(function (k) {
    try { Object.defineProperty(g, k, { value: undefined, writable: false, configurable: false }); } catch (e) { /* kept */ }
  });
  listen('message', function (e) {
    var d = e.data;
    if (!d || typeof d.id !== 'number' || typeof d.args !== 'string') return;
    post({ id: d.id, json: g.__icg.call(d.style === 'pixels' ? 'pixels' : 'value', d.args, d.limit) });
  });
  post({ id: 0, json: loaded });
})(self);
`;
  return (
    line1 +
    '\n// your code, from the next line\n' +
    stripExports(code) +
    `\n;return typeof ${name} === 'function' ? ${name} : undefined;\n};\n` +
    SANDBOX_PROGRAM +
    glue +
    '//# sourceURL=your-code.js\n'
  );
}

/** Largest answer taken from the worker (a million pixels as JSON, with room to spare). */
export const MAX_ANSWER_CHARS = 40_000_000;
export { OUTPUT_LIMIT };

const bad = (what: string): Outcome => ({ kind: 'error', message: `the sandbox sent back ${what}`, line: null });

/** The load's answer (message id 0): ok, or the student's error. */
export function readLoad(json: unknown): { ok: true } | { ok: false; message: string; line: number | null } {
  if (typeof json !== 'string' || json.length > 100_000) return { ok: false, message: 'the sandbox did not start', line: null };
  let o: unknown;
  try {
    o = JSON.parse(json);
  } catch {
    return { ok: false, message: 'the sandbox did not start', line: null };
  }
  if (!o || typeof o !== 'object') return { ok: false, message: 'the sandbox did not start', line: null };
  const r = o as Record<string, unknown>;
  if (r.ok === true) return { ok: true };
  return { ok: false, message: typeof r.message === 'string' ? r.message.slice(0, 600) : 'the code does not load', line: lineOf(r.line) };
}

const lineOf = (v: unknown): number | null => (typeof v === 'number' && Number.isInteger(v) && v > 0 && v < 1e7 ? v : null);

/** Checks one answer of the worker (its shape and size) and gives the outcome it stands for. */
export function readOutcome(json: unknown, limit = OUTPUT_LIMIT): Outcome {
  if (typeof json !== 'string') return bad('something that is not text');
  if (json.length > MAX_ANSWER_CHARS) return bad('an answer too large to read');
  let o: unknown;
  try {
    o = JSON.parse(json);
  } catch {
    return bad('an answer that is not JSON');
  }
  if (!o || typeof o !== 'object' || Array.isArray(o)) return bad('an answer of the wrong shape');
  const r = o as Record<string, unknown>;
  switch (r.kind) {
    case 'value':
      return 'value' in r ? { kind: 'value', value: r.value as Json } : bad('a value answer without its value');
    case 'pixels': {
      const px = r.pixels;
      if (!Array.isArray(px) || px.length > limit) return bad('a pixel list of the wrong shape');
      for (const p of px) if (!Array.isArray(p) || p.length !== 2) return bad('a pixel that is not a pair');
      return { kind: 'pixels', pixels: px as Json[] };
    }
    case 'error':
      return {
        kind: 'error',
        message: typeof r.message === 'string' ? r.message.slice(0, 600) : 'an error without a message',
        line: lineOf(r.line),
      };
    case 'output':
      return { kind: 'output', limit: typeof r.limit === 'number' ? r.limit : limit };
    default:
      return bad('an answer of an unknown kind');
  }
}

/** A syntax error reported by the worker's `error` event: the student's line, when it is in their code. */
export function syntaxLine(lineno: unknown, code: string): number | null {
  if (typeof lineno !== 'number') return null;
  const line = lineno - (CODE_FIRST_LINE - 1);
  return line >= 1 && line <= code.split('\n').length ? line : null;
}
