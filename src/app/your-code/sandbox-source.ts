// The text of the sandbox's worker and the checks on what it sends back, kept apart from the
// frame and the worker so that unit tests can read them. The worker runs in the opaque origin of
// the sandbox frame (public/sandbox.html), whose own CSP lets it compile code: the student's code
// is not part of this text, it comes in a message and the sandbox program's load() compiles it
// with new Function, so nothing it holds can close or reopen anything of ours around it.
import { SANDBOX_PROGRAM, OUTPUT_LIMIT, CONSOLE_LINES, CONSOLE_CHARS } from '../../check/sandbox-program.ts';
import { stripExports } from '../../check/strip-exports.ts';
import type { Json, Outcome } from '../../check/types.ts';

/** "export" is optional in the student's file: the rules the sandbox program's strip() applies too. */
export { stripExports };

/** V8 puts a Function's body on its line 3: a syntax error's line there is the student's line + 2. */
const BODY_FIRST_LINE = 3;

// The glue: answers each request (a JSON string) with {id, json}, json being the sandbox program's
// answer. Whatever the code does to the globals it shares with the glue only spoils its own answers:
// they are judged outside, and the frame takes one message for each request, no more.
const GLUE = String.raw`
(function (g) {
  'use strict';
  var icg = g.__icg, post = g.postMessage.bind(g), listen = g.addEventListener.bind(g);
  var parse = JSON.parse, stringify = JSON.stringify, Compile = g.Function;
  var later = g.setTimeout.bind(g), cancel = g.clearTimeout.bind(g);
  var timers = [];
  // The code's timers end with its answer: none of them runs into the next case. (Work left
  // behind some other way makes the next case late; the page then retries it in a fresh worker.)
  ['setTimeout', 'setInterval', 'requestAnimationFrame'].forEach(function (k) {
    var make = g[k];
    if (typeof make !== 'function') return;
    g[k] = function () { var id = make.apply(g, arguments); timers.push([k, id]); return id; };
  });
  function clearTimers() {
    for (var i = 0; i < timers.length; i++) {
      if (timers[i][0] === 'requestAnimationFrame') g.cancelAnimationFrame(timers[i][1]);
      else cancel(timers[i][1]);
    }
    timers = [];
  }
  function answer(id, json) { clearTimers(); post(stringify({ id: id, json: json })); }
  var probe = null; // a syntax error's load answer, waiting for the line V8 gives only to the error event
  listen('error', function (e) {
    e.preventDefault(); // a timer's throw: no case waits for it
    if (probe) { var p = probe; probe = null; p(e.lineno); }
  });
  listen('message', function (e) {
    var d;
    try { d = parse(String(e.data)); } catch (_) { return; }
    if (!d || typeof d.id !== 'number') return;
    if (d.op !== 'load') {
      var json;
      try { json = icg.call(d.style === 'pixels' ? 'pixels' : 'value', String(d.args), Number(d.limit)); }
      catch (_) { json = stringify({ kind: 'error', message: 'the answer could not be read', line: null }); }
      return answer(d.id, json);
    }
    var loaded = icg.load(String(d.code), String(d.name));
    var r = parse(loaded);
    if (r.ok || r.line !== null || !/^SyntaxError/.test(r.message)) return answer(d.id, loaded);
    probe = function (lineno) {
      var line = typeof lineno === 'number' ? lineno - ${BODY_FIRST_LINE - 1} : 0;
      if (line > 0) r.line = line;
      answer(d.id, stringify(r));
    };
    later(function () {
      new Compile(String(d.body)); // throws the same syntax error, uncaught: the error event has its line
      if (probe) probe(null);
    }, 0);
  });
})(self);
`;

/** The worker's whole script: the sandbox program and the glue, the same text for every run. */
export const WORKER_SCRIPT = SANDBOX_PROGRAM + GLUE + '//# sourceURL=icg-sandbox.js\n';

/** Largest answer taken from the worker (a million pixels as JSON, with room to spare). */
export const MAX_ANSWER_CHARS = 40_000_000;
export { OUTPUT_LIMIT };

const bad = (what: string): Outcome => ({ kind: 'error', message: `the sandbox sent back ${what}`, line: null });

const lineOf = (v: unknown): number | null => (typeof v === 'number' && Number.isInteger(v) && v > 0 && v < 1e7 ? v : null);

/** The worker's message {id, json}, or null when it is not one. */
export function readReply(text: unknown): { id: number; json: unknown } | null {
  if (typeof text !== 'string' || text.length > MAX_ANSWER_CHARS + 100) return null;
  try {
    const d: unknown = JSON.parse(text);
    if (!d || typeof d !== 'object') return null;
    const r = d as Record<string, unknown>;
    return typeof r.id === 'number' && Number.isInteger(r.id) ? { id: r.id, json: r.json } : null;
  } catch {
    return null;
  }
}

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

/** The console lines an answer (of a load or a call) carries: strings, bounded as the program bounds them. */
export function readConsole(json: unknown): string[] {
  if (typeof json !== 'string' || !json.includes('"console"')) return [];
  try {
    const c = (JSON.parse(json) as { console?: unknown } | null)?.console;
    if (!Array.isArray(c)) return [];
    return c
      .slice(0, CONSOLE_LINES + 1)
      .filter((l): l is string => typeof l === 'string')
      .map((l) => l.slice(0, CONSOLE_CHARS + 1));
  } catch {
    return [];
  }
}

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
