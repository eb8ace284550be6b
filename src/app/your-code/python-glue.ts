// The Python side of the sandbox's worker: after Pyodide's loader and runtime (handed in as text,
// python-bundle.ts), this glue starts Pyodide from the bytes the frame posts first (the wasm and
// the standard library: the worker fetches nothing, its fetch answers only those), then answers
// the same requests as the JavaScript glue (sandbox-source.ts) with the same JSON: the student's
// Python function's answer as a JavaScript function's would be (lists, None as null, bools).
import { CONSOLE_CHARS, CONSOLE_LINES } from '../../check/sandbox-program.ts';

/** Where Pyodide believes its files are: a name that no request could reach (the fetch is ours). */
export const PYODIDE_BASE = 'https://pyodide.invalid/';

// Runs once in Python when Pyodide has started: _icg_load(code, name) and _icg_call(style, args,
// limit, kinds) answer as JSON text.
export const RUNNER = String.raw`
import json as _json, math as _math
class _IcgOver(BaseException):
    pass
_icg = {}
def _icg_where(e):
    line = None
    tb = e.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == "<your code>":
            line = tb.tb_lineno
        tb = tb.tb_next
    if line is None and isinstance(e, SyntaxError) and e.filename == "<your code>":
        line = e.lineno
    return line
def _icg_msg(e):
    m = "%s: %s" % (type(e).__name__, e)
    return m if len(m) <= 500 else m[:500] + "…"
def _icg_plain(v, d=0):
    if v is None or isinstance(v, bool):
        return v
    if isinstance(v, int):
        return v if abs(v) < 2 ** 53 else float(v)
    if isinstance(v, float):
        if _math.isfinite(v):
            return v
        return {"nonFinite": "NaN" if v != v else ("Infinity" if v > 0 else "-Infinity")}
    if isinstance(v, str):
        return v if len(v) <= 1000 else v[:1000] + "…"
    if d > 6:
        return {"tooDeep": True}
    if isinstance(v, (list, tuple)):
        if len(v) > 100000:
            return {"tooLong": len(v)}
        return [_icg_plain(x, d + 1) for x in v]
    if isinstance(v, dict):
        return {str(k): _icg_plain(x, d + 1) for k, x in list(v.items())[:100]}
    if callable(v):
        return {"function": True}
    r = repr(v)
    return r if len(r) <= 200 else r[:200] + "…"
def _icg_load(code, name):
    ns = {"__name__": "__main__"}
    try:
        exec(compile(code, "<your code>", "exec"), ns)
    except SyntaxError as e:
        return _json.dumps({"ok": False, "message": "%s: %s" % (type(e).__name__, e.msg), "line": e.lineno})
    except BaseException as e:
        return _json.dumps({"ok": False, "message": _icg_msg(e), "line": _icg_where(e)})
    f = ns.get(name)
    if not callable(f):
        return _json.dumps({"ok": False, "message": "the code defines no function named " + name, "line": None})
    _icg["f"] = f
    return _json.dumps({"ok": True})
def _icg_arg(v, kind):
    conv = int if kind in ("int", "ipoints2", "faces") else float
    def c(x):
        if isinstance(x, list):
            return [c(y) for y in x]
        if isinstance(x, (int, float)) and not isinstance(x, bool):
            return conv(x)
        return x
    return c(v)
def _icg_call(style, args_json, limit, kinds_json):
    f = _icg.get("f")
    if f is None:
        return _json.dumps({"kind": "error", "message": "no function loaded", "line": None})
    args = _json.loads(args_json)
    kinds = _json.loads(kinds_json)
    if len(kinds) == len(args):
        args = [_icg_arg(a, k) for a, k in zip(args, kinds)]
    pixels = []
    over = [False]
    def setPixel(x, y):
        if over[0] or len(pixels) >= limit:
            over[0] = True
            raise _IcgOver()
        pixels.append([_icg_plain(x, 1), _icg_plain(y, 1)])
    if style == "pixels":
        args.append(setPixel)
    try:
        r = f(*args)
    except BaseException as e:
        if over[0]:
            return _json.dumps({"kind": "output", "limit": limit})
        return _json.dumps({"kind": "error", "message": _icg_msg(e), "line": _icg_where(e)})
    if over[0]:
        return _json.dumps({"kind": "output", "limit": limit})
    if style == "pixels":
        return _json.dumps({"kind": "pixels", "pixels": pixels})
    try:
        return _json.dumps({"kind": "value", "value": _icg_plain(r)}, allow_nan=False)
    except BaseException as e:
        return _json.dumps({"kind": "error", "message": "the answer could not be read (" + _icg_msg(e) + ")", "line": None})
`;

/** The glue's text; `kinds` is each function's parameter kinds (the harness protocol's). */
export function pythonGlue(kinds: Record<string, string[]>): string {
  return String.raw`
(function (g) {
  'use strict';
  var post = g.postMessage.bind(g), listen = g.addEventListener.bind(g);
  var parse = JSON.parse, stringify = JSON.stringify, loader = g.loadPyodide, make = g._createPyodideModule;
  var KINDS = ${JSON.stringify(kinds)}, RUNNER = ${JSON.stringify(RUNNER)}, BASE = ${JSON.stringify(PYODIDE_BASE)};
  var files = null, gotFiles = null, haveFiles = new Promise(function (res) { gotFiles = res; });
  var py = null, boot = null, queue = Promise.resolve(), name = '', printed = [];
  // the only fetch there is: Pyodide's own files from the bytes the frame gave (the CSP blocks any other)
  g.fetch = function (url) {
    var file = String(url && url.url ? url.url : url).split('/').pop();
    var types = { 'pyodide.asm.wasm': 'application/wasm', 'python_stdlib.zip': 'application/zip' };
    if (files && types[file] && files[file]) return Promise.resolve(new Response(files[file], { headers: { 'Content-Type': types[file] } }));
    return Promise.reject(new TypeError('the sandbox fetches nothing'));
  };
  function keep(line) {
    if (printed.length > ${CONSOLE_LINES}) return;
    line = String(line);
    printed.push(line.length > ${CONSOLE_CHARS} ? line.slice(0, ${CONSOLE_CHARS}) + '…' : line);
  }
  function answer(id, json) {
    if (printed.length) {
      try { var o = parse(json); o.console = printed; json = stringify(o); } catch (_) {}
      printed = [];
    }
    post(stringify({ id: id, json: json }));
  }
  function start() {
    return haveFiles.then(function () {
      return loader({
        indexURL: BASE,
        createPyodideModule: make,
        lockFileContents: parse(String(files['pyodide-lock.json'])),
        stdout: keep,
        stderr: keep,
      });
    }).then(function (p) {
      py = p;
      py.runPython(RUNNER);
    });
  }
  listen('message', function (e) {
    if (e.data && typeof e.data === 'object' && e.data.files && !files) { files = e.data.files; gotFiles(); return; }
    var d;
    try { d = parse(String(e.data)); } catch (_) { return; }
    if (!d || typeof d.id !== 'number') return;
    queue = queue.then(function () {
      if (d.op === 'load') {
        name = String(d.name);
        boot = boot || start();
        return boot.then(function () {
          answer(d.id, py.globals.get('_icg_load')(String(d.code), name));
        }, function (err) {
          answer(d.id, stringify({ ok: false, message: 'Python did not start in the sandbox: ' + String(err && err.message || err).slice(0, 300), line: null }));
        });
      }
      var json;
      try { json = py.globals.get('_icg_call')(d.style === 'pixels' ? 'pixels' : 'value', String(d.args), Number(d.limit), stringify(KINDS[name] || [])); }
      catch (err) { json = stringify({ kind: 'error', message: 'the answer could not be read', line: null }); }
      answer(d.id, json);
    });
  });
})(self);
`;
}
