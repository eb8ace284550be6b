// The program that runs inside the sandbox, beside the student's code: in the page's Web Worker
// (src/app/your-code/sandbox-worker.ts) and in the CLI's vm context (src/cli/check-sandbox.ts).
// It is plain JavaScript kept as a string, so that both run exactly the same lines. Nothing but
// strings crosses the wall: the arguments come in as JSON and every answer leaves as JSON made by
// plain(), so no object of the host realm is ever reachable from the student's code.
//
// It defines one global, __icg, with
//   load(code, name)            -> JSON {ok: true} | {ok: false, message, line, console?}
//   call(style, argsJson, limit) -> JSON Outcome (src/check/types.ts), without 'timeout', with
//                                   console?: the lines the code printed since the last answer
// A runaway call is stopped from outside (the worker is terminated, or vm's timeout). console.log
// and its kin are kept (the first CONSOLE_LINES lines, CONSOLE_CHARS characters of each answer):
// lines printed by the top level of a loaded code come with the first call's answer.
import { exportRulesSource } from './strip-exports.ts';

/** The most console lines and characters kept of one answer. */
export const CONSOLE_LINES = 20;
export const CONSOLE_CHARS = 2000;

export const SANDBOX_PROGRAM = String.raw`
(function (global) {
  'use strict';
  var fn = null;
  var OVER = { over: true };
  var MAX_ITEMS = 100000;
  var lineOffset = (function () {
    try { new Function('throw new Error("probe")\n//# sourceURL=icg-probe.js')(); } catch (e) {
      var m = /icg-probe\.js:(\d+)/.exec(String(e && e.stack));
      if (m) return Number(m[1]) - 1;
    }
    return 2;
  })();
  function plain(v, depth) {
    if (typeof v === 'number') return isFinite(v) ? v : { nonFinite: String(v) };
    if (v === null || typeof v === 'boolean') return v;
    if (typeof v === 'string') return v.length > 1000 ? v.slice(0, 1000) + '…' : v;
    if (v === undefined) return { undefined: true };
    if (typeof v === 'function') return { function: true };
    if (typeof v === 'bigint') return { bigint: String(v) };
    if (typeof v === 'symbol') return { symbol: true };
    if (depth > 6) return { tooDeep: true };
    if (ArrayBuffer.isView(v) && typeof v.length === 'number') v = Array.prototype.slice.call(v);
    if (Array.isArray(v)) {
      if (v.length > MAX_ITEMS) return { tooLong: v.length };
      var out = [];
      for (var i = 0; i < v.length; i++) out.push(plain(v[i], depth + 1));
      return out;
    }
    if (typeof v.then === 'function') return { promise: true };
    var o = {};
    var keys = Object.keys(v).slice(0, 100);
    for (var k = 0; k < keys.length; k++) o[keys[k]] = plain(v[keys[k]], depth + 1);
    return o;
  }
  function errorOf(e) {
    var message;
    try { message = e && typeof e === 'object' && 'message' in e ? String(e.name || 'Error') + ': ' + String(e.message) : 'threw ' + String(e); }
    catch (_) { message = 'threw a value that cannot be shown'; }
    var line = null;
    try {
      var m = /your-code\.js:(\d+)/.exec(String(e && e.stack));
      if (m) line = Number(m[1]) - lineOffset;
    } catch (_) { /* no stack */ }
    return { message: message.length > 500 ? message.slice(0, 500) + '…' : message, line: line };
  }
  function strip(code) {
    // "export" is optional in the student's file: the rules of src/check/strip-exports.ts
    return code${exportRulesSource()};
  }
  var printed = [];
  var printedChars = 0;
  var unprinted = 0;
  function shown(v) {
    if (typeof v === 'string') return v;
    if (typeof v === 'object' && v !== null && v instanceof Error) return String(v.name) + ': ' + String(v.message);
    var p = plain(v, 0);
    if (p && typeof p === 'object' && !Array.isArray(p) && (p.undefined || p.nonFinite || p.bigint || p.function || p.symbol))
      return typeof v === 'function' ? '[function]' : typeof v === 'symbol' ? 'Symbol()' : String(v);
    return JSON.stringify(p);
  }
  function print() {
    if (printed.length >= ${CONSOLE_LINES} || printedChars >= ${CONSOLE_CHARS}) return void unprinted++;
    var line;
    try { line = Array.prototype.map.call(arguments, shown).join(' '); } catch (_) { line = '(a value that cannot be shown)'; }
    if (line.length > ${CONSOLE_CHARS} - printedChars) line = line.slice(0, ${CONSOLE_CHARS} - printedChars) + '…';
    printed.push(line);
    printedChars += line.length;
  }
  /** The answer as JSON, with the lines printed since the last answer. */
  function answer(o) {
    if (unprinted) printed.push('… and ' + unprinted + ' more line' + (unprinted === 1 ? '' : 's'));
    if (printed.length) o.console = printed;
    printed = [];
    printedChars = 0;
    unprinted = 0;
    return JSON.stringify(o);
  }
  function load(code, name) {
    printed = [];
    printedChars = 0;
    unprinted = 0;
    if (!/^[A-Za-z_$][\w$]*$/.test(name)) return JSON.stringify({ ok: false, message: 'bad function name', line: null });
    var make;
    try {
      make = new Function(strip(String(code)) + '\n;return typeof ' + name + " === 'function' ? " + name + ' : undefined;\n//# sourceURL=your-code.js');
    } catch (e) {
      return JSON.stringify({ ok: false, message: errorOf(e).message, line: null });
    }
    try { fn = make(); } catch (e) {
      var err = errorOf(e);
      return answer({ ok: false, message: err.message, line: err.line });
    }
    if (typeof fn !== 'function') return JSON.stringify({ ok: false, message: 'the code defines no function named ' + name, line: null });
    return JSON.stringify({ ok: true });
  }
  function call(style, argsJson, limit) {
    if (!fn) return JSON.stringify({ kind: 'error', message: 'no function loaded', line: null });
    var args = JSON.parse(argsJson);
    var pixels = [];
    var over = false;
    if (style === 'pixels') {
      args.push(function setPixel(x, y) {
        if (over || pixels.length >= limit) { over = true; throw OVER; }
        pixels.push([plain(x, 1), plain(y, 1)]);
      });
    }
    var r;
    try { r = fn.apply(undefined, args); } catch (e) {
      if (over) return answer({ kind: 'output', limit: limit });
      var err = errorOf(e);
      return answer({ kind: 'error', message: err.message, line: err.line });
    }
    if (over) return answer({ kind: 'output', limit: limit });
    // reading the answer runs the code's getters (a Proxy's): what they throw is an answer too
    try {
      if (r && typeof r.then === 'function') return answer({ kind: 'error', message: 'the function returned a Promise: return the answer itself (no async)', line: null });
      if (style === 'pixels') return answer({ kind: 'pixels', pixels: pixels });
      return answer({ kind: 'value', value: plain(r, 0) });
    } catch (e) {
      return answer({ kind: 'error', message: 'the answer could not be read (' + errorOf(e).message + ')', line: null });
    }
  }
  var keep = function () { print.apply(undefined, arguments); };
  global.console = { log: keep, info: keep, warn: keep, error: keep, debug: keep, trace: keep };
  Object.defineProperty(global, '__icg', { value: Object.freeze({ load: load, call: call }) });
})(typeof globalThis !== 'undefined' ? globalThis : this);
`;

/**
 * The host's side of console.log: the first lines over a whole run or check, bounded as one answer
 * is. add() takes an answer's `console` (anything else is ignored); all() gives them, the last line
 * saying how many more there were.
 */
export function consoleLines(): { add(from: unknown): void; all(): string[] } {
  const lines: string[] = [];
  let chars = 0;
  let more = 0;
  return {
    add(from) {
      if (!Array.isArray(from)) return;
      for (const l of from.slice(0, CONSOLE_LINES + 1)) {
        if (typeof l !== 'string') continue;
        const count = /^… and (\d+) more lines?$/.exec(l);
        if (count) more += Number(count[1]);
        else if (lines.length >= CONSOLE_LINES || chars >= CONSOLE_CHARS) more++;
        else {
          const cut = l.slice(0, CONSOLE_CHARS - chars);
          lines.push(cut.length < l.length ? cut + '…' : cut);
          chars += cut.length;
        }
      }
    },
    all: () => (more ? [...lines, `… and ${more} more line${more === 1 ? '' : 's'}`] : [...lines]),
  };
}

/** Largest number of setPixel calls one case may make (a line has at most a few thousand pixels). */
export const OUTPUT_LIMIT = 1_000_000;
