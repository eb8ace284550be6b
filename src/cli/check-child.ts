// The program of `icg check`'s child process (./check-sandbox.ts tells the design): it holds the
// fresh vm context with the sandbox program and the student's code, and answers the CLI's requests.
import { exportRulesSource } from '../check/strip-exports.ts';

// The child's program: plain CommonJS (node -e), so it needs no TypeScript loader. Every answer to
// this side is a string made inside the context, or a flag set here.
export const CHILD_SOURCE = String.raw`
'use strict';
const vm = require('node:vm');
let program = null;
// A promise the student's code rejects and leaves must not end the child; its reason is not touched.
process.on('unhandledRejection', () => {});
// The CLI gone (killed, crashed): nothing is left to answer.
process.on('disconnect', () => process.exit(0));
let ctx = null;
let denied = null;
// The line of a syntax error, in the student's file: new Function's SyntaxError has none, so the
// code (its exports taken away, as the program does) is compiled here as a script, and never run.
function syntaxLine(code) {
  const text = String(code)${exportRulesSource()};
  try {
    new vm.Script('(function () {\n' + text + '\n})', { filename: 'your-code.js' });
  } catch (e) {
    const m = /^your-code\.js:(\d+)/.exec(String(e && e.stack));
    if (m) return Math.min(Math.max(1, Number(m[1]) - 1), text.replace(/\n$/, '').split('\n').length);
  }
  return null;
}
function deny() { throw denied(); }
function run(src, timeout) {
  const script = new vm.Script(src, { filename: 'icg-sandbox.js', importModuleDynamically: deny });
  const r = script.runInContext(ctx, timeout > 0 ? { timeout } : {});
  return typeof r === 'string' ? r : null;
}
function fresh() {
  ctx = vm.createContext(Object.create(null), { microtaskMode: 'afterEvaluate', codeGeneration: { strings: true, wasm: false } });
  run(program, 0);
  // An error of the context's own realm, for import(): its constructor leads nowhere outside. Made
  // with the context's TypeError as it is now, before the student's code could replace it.
  const make = '(function (E) { return function () { return new E("import() is not available in the check"); }; })(TypeError)';
  denied = vm.runInContext(make, ctx);
}
// Calls __icg inside the context; whatever the student's code throws is caught there, so only
// vm's time-out reaches this side.
const guarded = (expr, failure) =>
  '(function () { try { return ' + expr + '; } catch (e) { return ' + JSON.stringify(failure) + '; } })()';
process.on('message', (m) => {
  if (m.type === 'program') {
    program = String(m.program);
    return;
  }
  let json = null;
  let timedOut = false;
  try {
    if (m.type === 'load') {
      fresh();
      const expr = '__icg.load(' + JSON.stringify(m.code) + ', ' + JSON.stringify(m.name) + ')';
      json = run(guarded(expr, JSON.stringify({ ok: false, message: 'the code could not be loaded', line: null })), m.timeout);
      const r = json === null ? null : JSON.parse(json);
      if (r && r.ok === false && r.line === null && /^SyntaxError\b/.test(String(r.message))) {
        r.line = syntaxLine(m.code);
        json = JSON.stringify(r);
      }
    } else {
      const expr = '__icg.call(' + JSON.stringify(m.style) + ', ' + JSON.stringify(m.args) + ', ' + Number(m.limit) + ')';
      json = run(guarded(expr, JSON.stringify({ kind: 'error', message: 'the answer could not be read', line: null })), m.timeout);
    }
  } catch {
    // Only vm's time-out gets past the guard (its error is made in the context: it is not touched).
    timedOut = true;
  }
  process.send({ id: m.id, json, timedOut });
});
`;
