// The sandbox of `icg check`: the student's code runs in a child Node process of its own, inside a
// fresh vm context (an empty global object) that holds only the sandbox program
// (src/check/sandbox-program.ts) and the student's code. Nothing but strings crosses into the
// context, so no object of Node's realm (process, require, a host function whose constructor would
// compile code there) is reachable from it.
//
// - import(): without a callback, vm rejects import() with an error made in Node's realm, and that
//   error's constructor.constructor is Node's Function (a way out). So every script run in the
//   context gets an importModuleDynamically that throws an error made inside the context; the
//   child runs with --experimental-vm-modules, which Node needs to call that callback at all.
//   Should a host object leak anyway, the child's own realm cannot compile code from strings
//   (--disallow-code-generation-from-strings; vm contexts are not affected by it), it has no
//   environment variables, and its stdout and stdin are closed.
// - Time: vm's `timeout` stops a synchronous runaway case (and its microtasks: the context runs them
//   itself); a watchdog on this side (the limit + WATCHDOG_MS) kills a child that does not answer
//   (Atomics.wait, …) and the next case starts a fresh one, with the code loaded again. Either way
//   the outcome is a time-out.
// - Memory: the child's heap is capped (--max-old-space-size). A worker_thread with resourceLimits
//   was tried first: one large allocation near its limit (new Array(1e7).fill(1.5) in a loop) is a
//   fatal V8 error that ends the whole process, the CLI with it. A child that runs out of memory
//   dies alone and the case fails with "the code ran out of memory".
import { spawn, type ChildProcess } from 'node:child_process';
import { OUTPUT_LIMIT, SANDBOX_PROGRAM } from '../check/sandbox-program.ts';
import type { Caller, CallStyle, Json, Outcome } from '../check/types.ts';

/** The time the child has on top of the case's limit to answer before it is killed. */
export const WATCHDOG_MS = 500;
/** The time a fresh child has to start, on top of the watchdog of loading the code. */
export const STARTUP_MS = 15_000;
/** The child's heap (MB): a memory bomb dies well before it troubles the machine. */
export const HEAP_MB = 256;

/** What loading the student's code gave: ok, or the message (and line) of what went wrong. */
export type LoadResult = { ok: true } | { ok: false; message: string; line: number | null };

/** A Caller that can be ended: dispose() kills the child, so the process can exit. */
export interface SandboxCaller extends Caller {
  dispose(): Promise<void>;
}

// The child's program: plain CommonJS (node -e), so it needs no TypeScript loader. Every answer to
// this side is a string made inside the context, or a flag set here.
const CHILD_SOURCE = String.raw`
'use strict';
const vm = require('node:vm');
let program = null;
// A promise the student's code rejects and leaves must not end the child; its reason is not touched.
process.on('unhandledRejection', () => {});
// The CLI gone (killed, crashed): nothing is left to answer.
process.on('disconnect', () => process.exit(0));
let ctx = null;
let denied = null;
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

interface Reply {
  id: number;
  json: string | null;
  timedOut: boolean;
}

/** How a request ended: the child's reply, its death (out of memory, …) or the watchdog. */
type Ending = { reply: Reply } | { died: string } | { silent: true };

/** The last of the child's stderr that is kept (to tell "out of memory" from other deaths). */
const STDERR_KEEP = 4096;

class ChildSandbox implements SandboxCaller {
  private child: ChildProcess | null = null;
  private stderr = '';
  private nextId = 1;
  private disposed = false;

  constructor(
    private readonly code: string,
    private readonly name: string,
    private readonly timeoutMs: number,
  ) {}

  /** Starts a fresh child and loads the code in it. */
  async load(): Promise<LoadResult> {
    this.stop();
    const child = spawn(
      process.execPath,
      [`--max-old-space-size=${HEAP_MB}`, '--experimental-vm-modules', '--disallow-code-generation-from-strings', '-e', CHILD_SOURCE],
      { stdio: ['ignore', 'ignore', 'pipe', 'ipc'], env: {}, serialization: 'json', windowsHide: true },
    );
    this.child = child;
    this.stderr = '';
    child.stderr!.setEncoding('utf8');
    child.stderr!.on('data', (t: string) => {
      if (this.child === child) this.stderr = (this.stderr + t).slice(-STDERR_KEEP);
    });
    child.on('error', () => {}); // a failed spawn also closes: request() sees it there
    child.send({ type: 'program', program: SANDBOX_PROGRAM });
    const end = await this.request({ type: 'load', code: this.code, name: this.name, timeout: this.timeoutMs }, STARTUP_MS);
    if ('silent' in end || ('reply' in end && end.reply.timedOut)) {
      this.stop();
      return { ok: false, message: `the code did not finish loading within ${this.timeoutMs} ms`, line: null };
    }
    if ('died' in end) return { ok: false, message: end.died, line: null };
    const r = parse(end.reply.json);
    if (!r || typeof r.ok !== 'boolean') return { ok: false, message: 'the code could not be loaded', line: null };
    return r.ok ? { ok: true } : { ok: false, message: String(r.message), line: typeof r.line === 'number' ? r.line : null };
  }

  async call(style: CallStyle, args: Json[]): Promise<Outcome> {
    if (this.disposed) return { kind: 'error', message: 'the check has ended', line: null };
    if (!this.child) {
      const again = await this.load();
      if (!again.ok) return { kind: 'error', message: again.message, line: again.line };
    }
    const end = await this.request({ type: 'call', style, args: JSON.stringify(args), limit: OUTPUT_LIMIT, timeout: this.timeoutMs });
    if ('silent' in end) {
      this.stop(); // the next case gets a fresh child
      return { kind: 'timeout', ms: this.timeoutMs };
    }
    if ('died' in end) return { kind: 'error', message: end.died, line: null };
    if (end.reply.timedOut) return { kind: 'timeout', ms: this.timeoutMs };
    const o = parse(end.reply.json);
    return isOutcome(o) ? o : { kind: 'error', message: 'the answer could not be read', line: null };
  }

  async dispose(): Promise<void> {
    this.disposed = true;
    this.stop();
  }

  private stop(): void {
    const c = this.child;
    this.child = null;
    if (c && c.exitCode === null && c.signalCode === null) c.kill('SIGKILL');
  }

  /** Sends one request and waits for its answer, the child's death or the watchdog. */
  private request(message: Record<string, unknown>, slackMs = 0): Promise<Ending> {
    const c = this.child!;
    const id = this.nextId++;
    return new Promise<Ending>((resolve) => {
      const done = (e: Ending) => {
        clearTimeout(timer);
        c.off('message', onMessage);
        c.off('close', onClose);
        resolve(e);
      };
      const onMessage = (r: Reply) => {
        if (r && r.id === id) done({ reply: r });
      };
      // 'close' comes after the child's stderr is read to its end.
      const onClose = () => {
        const memory = /heap out of memory|allocation failed/i.test(this.stderr);
        if (this.child === c) this.child = null;
        done({ died: memory ? 'the code ran out of memory' : 'the sandbox stopped unexpectedly' });
      };
      const timer = setTimeout(() => done({ silent: true }), this.timeoutMs + WATCHDOG_MS + slackMs);
      c.on('message', onMessage);
      c.on('close', onClose);
      if (!c.connected) onClose();
      else c.send({ ...message, id }, (err) => err && onClose());
    });
  }
}

function parse(json: string | null): any {
  if (typeof json !== 'string') return null;
  try {
    return JSON.parse(json);
  } catch {
    return null;
  }
}

function isOutcome(o: any): o is Outcome {
  if (!o || typeof o !== 'object') return false;
  switch (o.kind) {
    case 'value':
      return 'value' in o;
    case 'pixels':
      return Array.isArray(o.pixels);
    case 'error':
      return typeof o.message === 'string';
    case 'output':
      return typeof o.limit === 'number';
    default:
      return false;
  }
}

/**
 * Loads `code` (the student's file) in a fresh sandbox and returns a Caller of its function `name`,
 * each case limited to `timeoutMs`; or, when the code does not load (a syntax error, a throw at the
 * top level, no function of that name), what went wrong. Call dispose() at the end.
 */
export async function startSandbox(
  code: string,
  name: string,
  timeoutMs: number,
): Promise<{ ok: true; caller: SandboxCaller } | (LoadResult & { ok: false })> {
  const sandbox = new ChildSandbox(code, name, timeoutMs);
  const loaded = await sandbox.load();
  if (!loaded.ok) {
    await sandbox.dispose();
    return loaded;
  }
  return { ok: true, caller: sandbox };
}
