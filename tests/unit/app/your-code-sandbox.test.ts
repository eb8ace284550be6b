// The page's sandbox, piece by piece: the worker's script (src/app/your-code/sandbox-source.ts) run
// here in a vm context that stands in for the worker's global; the sandbox frame's file
// (public/sandbox.html: its CSP and its relay); workerSandbox over a frame of fake workers (the
// limits, the retry in a fresh worker, the console lines); and the checks on every answer.
import { describe, it, expect } from 'vitest';
import vm from 'node:vm';
import { readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { WORKER_SCRIPT, readOutcome, readLoad, readConsole, readReply, stripExports } from '../../../src/app/your-code/sandbox-source.ts';
import { workerSandbox } from '../../../src/app/your-code/sandbox-worker.ts';
import type { SandboxFrame } from '../../../src/app/your-code/sandbox-frame.ts';

/** Runs the worker script in a fresh context with a fake worker global; `send` posts a request and returns the answers so far. */
function worker() {
  const sent: string[] = [];
  const listeners: Record<string, ((e: unknown) => void)[]> = {};
  const timers = new Map<number, () => void>();
  let nextTimer = 1;
  const ctx = vm.createContext({
    postMessage: (d: string) => sent.push(d),
    addEventListener: (type: string, fn: (e: unknown) => void) => (listeners[type] ??= []).push(fn),
    setTimeout: (fn: () => void) => (timers.set(nextTimer, fn), nextTimer++),
    clearTimeout: (id: number) => timers.delete(id),
    setInterval: (fn: () => void) => (timers.set(nextTimer, fn), nextTimer++),
  });
  vm.runInContext('var self = globalThis;', ctx);
  vm.runInContext(WORKER_SCRIPT, ctx, { timeout: 1000 });
  const fire = (type: string, e: unknown) => (listeners[type] ?? []).forEach((fn) => fn(e));
  return {
    timers,
    /** Runs the pending timers as the event loop would, an uncaught throw going to the error event (at `lineno`, as the browser would say). */
    runTimers(lineno = 0) {
      for (const [id, fn] of [...timers]) {
        timers.delete(id);
        try {
          fn();
        } catch {
          fire('error', { lineno, preventDefault() {} });
        }
      }
    },
    send(req: object) {
      fire('message', { data: JSON.stringify(req) });
      return sent.map((s) => JSON.parse(s) as { id: number; json: string });
    },
  };
}

const load = (code: string, name: string) => ({ id: 0, op: 'load', code, name, body: stripExports(code) });
const call = (id: number, args: unknown[], style = 'value') => ({ id, op: 'call', style, args: JSON.stringify(args), limit: 1000 });

describe('the sandbox worker script', () => {
  it('holds no code of the student: their code comes in a message and is compiled by the sandbox program', () => {
    expect(WORKER_SCRIPT).not.toMatch(/__icgMake/);
    const w = worker();
    const [loaded] = w.send(
      load('export function line(x1, y1, x2, y2, setPixel) {\n  setPixel(x1, y1);\n  setPixel(x2, y2);\n}\n', 'line'),
    );
    expect(readLoad(loaded.json)).toEqual({ ok: true });
    const answers = w.send(call(1, [1, 2, 3, 4], 'pixels'));
    expect(answers[1].id).toBe(1);
    expect(readOutcome(answers[1].json)).toEqual({
      kind: 'pixels',
      pixels: [
        [1, 2],
        [3, 4],
      ],
    });
  });

  it('the text that closed the old wrapper is a syntax error, named with its line', () => {
    const w = worker();
    const escape = '// one\n}; function Object() {}\nvar __icgMake = function () {\nfunction line() {}\n';
    expect(w.send(load(escape, 'line'))).toEqual([]); // the answer waits for the line
    w.runTimers(4); // Chromium's error event: line 4 of the Function's text, the code's line 2
    const [answer] = w.send({ id: -1 });
    expect(readLoad(answer.json)).toMatchObject({ ok: false, message: expect.stringMatching(/^SyntaxError/), line: 2 });
  });

  it('Function at the top level is the ordinary Function (it used to re-enter the code)', () => {
    const w = worker();
    const [loaded] = w.send(load("const one = Function('return 1')();\nfunction f(x) { return x + one; }", 'f'));
    expect(readLoad(loaded.json)).toEqual({ ok: true });
    expect(readOutcome(w.send(call(1, [41]))[1].json)).toEqual({ kind: 'value', value: 42 });
  });

  it('an answer whose getter throws is "the answer could not be read", with what it threw', () => {
    const w = worker();
    w.send(load('function f() { return new Proxy([], { get() { throw new Error("no peeking"); } }); }', 'f'));
    expect(readOutcome(w.send(call(1, []))[1].json)).toEqual({
      kind: 'error',
      message: 'the answer could not be read (Error: no peeking)',
      line: null,
    });
  });

  it('clears the timers the code left after each answer', () => {
    const w = worker();
    w.send(load('function f() { setTimeout(function () {}, 0); setInterval(function () {}, 5); return 1; }', 'f'));
    w.send(call(1, []));
    expect(w.timers.size).toBe(0);
  });

  it('keeps the first console lines: the top level’s come with the first answer, the rest bounded', () => {
    const w = worker();
    w.send(load('console.log("top", 1);\nfunction f(x) { for (let i = 0; i < 30; i++) console.log("x", x, [i], { i }); return x; }', 'f'));
    const first = w.send(call(1, [7]))[1].json;
    const lines = readConsole(first);
    expect(lines[0]).toBe('top 1');
    expect(lines[1]).toBe('x 7 [0] {"i":0}');
    expect(lines).toHaveLength(21);
    expect(lines[20]).toBe('… and 11 more lines');
    expect(readOutcome(first)).toEqual({ kind: 'value', value: 7 });
    expect(readConsole(w.send(call(2, [8]))[2].json)[0]).toBe('x 8 [0] {"i":0}');
  });
});

describe('the sandbox frame (public/sandbox.html)', () => {
  const html = readFileSync(new URL('../../../public/sandbox.html', import.meta.url), 'utf8');
  const script = /<script>([\s\S]*?)<\/script>/.exec(html)![1];
  const csp = /http-equiv="Content-Security-Policy"\s+content="([^"]+)"/.exec(html)![1];

  it('has its own CSP: no network, no source but its own script, which is the one it runs; WebAssembly may compile (Pyodide)', () => {
    const hash = createHash('sha256').update(script).digest('base64');
    expect(csp).toBe(
      `default-src 'none'; script-src 'sha256-${hash}' 'unsafe-eval' 'wasm-unsafe-eval'; worker-src blob:; base-uri 'none'; form-action 'none'`,
    );
    expect(html.match(/<script/g)).toHaveLength(1);
  });

  it('the app’s own CSP is not weakened for it', () => {
    const index = readFileSync(new URL('../../../index.html', import.meta.url), 'utf8');
    expect(index).not.toMatch(/unsafe-eval/);
  });

  /** Runs the frame's script with a fake window; `origin` is what self.origin says. */
  function frame(origin: string) {
    const toParent: string[] = [];
    const made: { url: string; sent: unknown[]; terminated: boolean; onmessage?: (e: unknown) => void }[] = [];
    let onMessage: ((e: unknown) => void) | null = null;
    const parent = { postMessage: (d: string) => toParent.push(d) };
    const ctx = vm.createContext({
      origin,
      parent,
      addEventListener: (_: string, fn: (e: unknown) => void) => (onMessage = fn),
      Blob: class {
        constructor(readonly parts: string[]) {}
      },
      URL: { createObjectURL: () => 'blob:null/1' },
      Worker: class {
        sent: unknown[] = [];
        terminated = false;
        constructor(readonly url: string) {
          made.push(this as never);
        }
        postMessage(m: unknown) {
          this.sent.push(m);
        }
        terminate() {
          this.terminated = true;
        }
      },
    });
    vm.runInContext('var self = globalThis;', ctx);
    vm.runInContext(script, ctx);
    const fromParent = (o: object, source: unknown = parent) => onMessage?.({ source, data: JSON.stringify(o) });
    return { toParent, made, fromParent };
  }

  it('does nothing in the app’s own origin (framed without the sandbox attribute)', () => {
    const f = frame('http://127.0.0.1:5173');
    f.fromParent({ t: 'program', w: 0, src: 'x' });
    f.fromParent({ t: 'start', w: 1 });
    expect(f.toParent).toEqual([]);
    expect(f.made).toEqual([]);
  });

  it('in its opaque origin: starts workers from the program it is given, relays one answer per request, ends a worker that says more', () => {
    const f = frame('null');
    expect(f.toParent).toEqual(['{"t":"ready","w":0}']);
    f.fromParent({ t: 'program', w: 0, src: 'x' }, {}); // not from its parent: ignored
    f.fromParent({ t: 'start', w: 1 });
    expect(f.made).toEqual([]);
    f.fromParent({ t: 'program', w: 0, src: 'x' });
    f.fromParent({ t: 'start', w: 1 });
    const w = f.made[0];
    f.fromParent({ t: 'send', w: 1, m: 'question' });
    expect(w.sent).toEqual(['question']);
    w.onmessage!({ data: 'answer' });
    expect(f.toParent[1]).toBe('{"t":"msg","w":1,"m":"answer"}');
    w.onmessage!({ data: 'a message of its own' });
    expect(w.terminated).toBe(true);
    expect(JSON.parse(f.toParent[2])).toEqual({ t: 'gone', w: 1, why: 'the code sent a message of its own' });
  });
});

/** A frame of fake workers: each runs `behave` on the requests it gets. */
function fakeFrame(behave: (req: { id: number; op: string }, reply: (json: string) => void, n: number) => void) {
  let made = 0;
  const frame: SandboxFrame & { made(): number } = {
    made: () => made,
    start(onMessage) {
      const n = made++;
      let alive = true;
      return {
        send(m) {
          const req = JSON.parse(m) as { id: number; op: string };
          behave(req, (json) => alive && onMessage(JSON.stringify({ id: req.id, json })), n);
        },
        stop: () => (alive = false),
      };
    },
    dispose() {},
  };
  return frame;
}

describe('workerSandbox', () => {
  it('a case late in a worker that had answered is tried again in a fresh one, which then goes on', async () => {
    // worker 0 answers its first call, then hangs (as if an earlier case left work behind); later workers answer
    const frame = fakeFrame((req, reply, n) => {
      if (req.op === 'load') return reply('{"ok":true}');
      if (n === 0 && req.id > 1) return;
      reply('{"kind":"value","value":1,"console":["case ' + req.id + '"]}');
    });
    const s = workerSandbox('', 'f', { caseMs: 50, frame: () => frame });
    expect(await s.call('value', [])).toEqual({ kind: 'value', value: 1 });
    expect(await s.call('value', [])).toEqual({ kind: 'value', value: 1 }); // retried in worker 1
    expect(await s.call('value', [])).toEqual({ kind: 'value', value: 1 });
    expect(frame.made()).toBe(2);
    expect(s.printed()).toEqual(['case 1', 'case 3', 'case 4']);
    s.dispose();
  });

  it('a case late in a fresh worker is a time-out; a late load too', async () => {
    const frame = fakeFrame((req, reply) => req.op === 'load' && reply('{"ok":true}'));
    const s = workerSandbox('', 'f', { caseMs: 30, frame: () => frame });
    expect(await s.call('value', [])).toEqual({ kind: 'timeout', ms: 30 });
    expect(frame.made()).toBe(1);
    s.dispose();
  });

  it('code that does not load gives its error to every case, its console lines kept', async () => {
    const frame = fakeFrame((_, reply) => reply('{"ok":false,"message":"SyntaxError: x","line":2,"console":["before"]}'));
    const s = workerSandbox('', 'f', { caseMs: 30, frame: () => frame });
    expect(await s.call('value', [])).toEqual({ kind: 'error', message: 'SyntaxError: x', line: 2 });
    expect(await s.call('value', [])).toEqual({ kind: 'error', message: 'SyntaxError: x', line: 2 });
    expect(frame.made()).toBe(1);
    expect(s.printed()).toEqual(['before']);
  });

  it('Stop (dispose) while a worker is still loading answers the waiting case at once, not at the load limit', async () => {
    const frame = fakeFrame(() => {}); // never loads
    const s = workerSandbox('', 'f', { caseMs: 30, loadMs: 60_000, frame: () => frame });
    let answer: unknown = null;
    void s.call('value', []).then((o) => (answer = o));
    await new Promise((r) => setTimeout(r, 5));
    s.dispose();
    await new Promise((r) => setTimeout(r, 5)); // a few ms, where the load limit is a minute
    expect(answer).toEqual({ kind: 'error', message: 'stopped', line: null });
  });

  it('an answer to another question fails the case', async () => {
    const frame = fakeFrame((req, reply) => (req.op === 'load' ? reply('{"ok":true}') : reply('{"kind":"value","value":1}')));
    const lying = {
      ...frame,
      start: (m: (t: string) => void, g: (w: string) => void) => frame.start((t) => m(t.replace('"id":1', '"id":7')), g),
    };
    const s = workerSandbox('', 'f', { caseMs: 30, frame: () => lying });
    expect(await s.call('value', [])).toMatchObject({ kind: 'error', message: 'the sandbox sent back an answer to another question' });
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
  it('reads the load’s answer, a reply and console lines', () => {
    expect(readLoad('{"ok":true}')).toEqual({ ok: true });
    expect(readLoad(undefined)).toMatchObject({ ok: false });
    expect(readLoad('{"ok":false,"message":"SyntaxError: x","line":null}')).toEqual({ ok: false, message: 'SyntaxError: x', line: null });
    expect(readReply('{"id":3,"json":"{}"}')).toEqual({ id: 3, json: '{}' });
    expect(readReply('{"id":"3"}')).toBeNull();
    expect(readReply({ id: 3 })).toBeNull();
    expect(readConsole('{"kind":"value","value":1,"console":["a",2,"b"]}')).toEqual(['a', 'b']);
    expect(readConsole('{"kind":"value","value":1}')).toEqual([]);
  });
  it('strips export as the sandbox program does, keeping the lines', () => {
    const src = 'export default function f() {}\nexport const a = 1;\nexport { a };\n';
    expect(stripExports(src)).toBe('function f() {}\nconst a = 1;\n\n');
  });
});
