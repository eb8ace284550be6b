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
//   the outcome is a time-out. Loading has its own limit (LOAD_LIMIT_MS, as the page's), so a short
//   --timeout does not fail the top level. An aborted call (the whole check's time is up) kills the
//   child at once.
// - Memory: the child's heap is capped (--max-old-space-size) and its whole resident memory too
//   (./check-memory.ts: buffers live outside the heap). A worker_thread with resourceLimits was tried
//   first: one large allocation near its limit (new Array(1e7).fill(1.5) in a loop) is a fatal V8
//   error that ends the whole process, the CLI with it. A child that runs out of memory dies alone
//   and the case's outcome is 'memory'; so is a failed buffer allocation. A bomb often meets the
//   time limit first (on a busy machine it fills little in 1 s): a case whose memory is growing at
//   its limit (GROWING_MB) gets GRACE_MS more to reach the cap, and is out of memory when it does
//   or has grown by GROWTH_MB by then; a case that is not growing is killed at its limit.
import { spawn, type ChildProcess } from 'node:child_process';
import { OUTPUT_LIMIT, SANDBOX_PROGRAM } from '../check/sandbox-program.ts';
import type { Caller, CallStyle, Json, Outcome } from '../check/types.ts';
import { CHILD_SOURCE } from './check-child.ts';
import { MEMORY_MB, watchMemory } from './check-memory.ts';

/** The time the child has on top of the case's limit to answer before it is killed. */
const WATCHDOG_MS = 500;
/** The time a fresh child has to start, on top of the watchdog of loading the code. */
const STARTUP_MS = 15_000;
/** The child's heap (MB): a memory bomb dies well before it troubles the machine. */
const HEAP_MB = 256;
/** The time the code's top level has to load (ms), whatever the case's limit (the page's LOAD_LIMIT_MS). */
const LOAD_LIMIT_MS = 10_000;

/** What loading the student's code gave: ok, or the message (and line) of what went wrong. */
export type LoadResult = { ok: true } | { ok: false; message: string; line: number | null };

/** A Caller that can be ended: dispose() kills the child, so the process can exit. */
export interface SandboxCaller extends Caller {
  dispose(): Promise<void>;
}

interface Reply {
  id: number;
  json: string | null;
  timedOut: boolean;
}

/**
 * How a request ended: the child's reply (late: after the limit, in the grace), its death, the
 * watchdog or the caller's abort; and whether the child's memory grew by more than GROWTH_MB meanwhile.
 */
type Ending = ({ reply: Reply; late: boolean } | { died: 'memory' | 'other' } | { silent: true } | { aborted: true }) & { full: boolean };

/**
 * A case stopped at its time limit while the child's resident memory had grown by more than this
 * (MB) was filling memory without end: it is said to have run out of memory (a bomb that writes
 * what it allocates meets the time limit first). A lab function needs a few MB.
 */
const GROWTH_MB = 64;
/** A case whose memory has grown by more than this (MB) at its time limit is filling it: it gets GRACE_MS more. */
const GROWING_MB = 16;
/** The time a growing case has past its limit to reach the memory cap (ms). */
const GRACE_MS = 3000;
type DistributiveOmit<T, K extends PropertyKey> = T extends unknown ? Omit<T, K> : never;
const MEMORY: Outcome = { kind: 'memory', mb: MEMORY_MB };
const DIED = 'the sandbox stopped unexpectedly';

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
    private readonly loadMs: number,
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
    const end = await this.request({ type: 'load', code: this.code, name: this.name, timeout: this.loadMs }, this.loadMs, {
      slackMs: STARTUP_MS,
    });
    const stopped = 'silent' in end || ('reply' in end && end.reply.timedOut);
    if ((stopped && end.full) || ('died' in end && end.died === 'memory')) {
      this.stop();
      return { ok: false, message: 'the code ran out of memory', line: null };
    }
    if (stopped) {
      this.stop();
      return { ok: false, message: `the code did not finish loading within ${this.loadMs} ms`, line: null };
    }
    if (!('reply' in end)) return { ok: false, message: DIED, line: null };
    const r = parse(end.reply.json);
    if (!r || typeof r.ok !== 'boolean') return { ok: false, message: 'the code could not be loaded', line: null };
    return r.ok ? { ok: true } : { ok: false, message: String(r.message), line: typeof r.line === 'number' ? r.line : null };
  }

  async call(style: CallStyle, args: Json[], signal?: AbortSignal, limit = OUTPUT_LIMIT): Promise<Outcome> {
    if (this.disposed) return { kind: 'error', message: 'the check has ended', line: null };
    if (!this.child) {
      const again = await this.load();
      if (!again.ok)
        return again.message === 'the code ran out of memory' ? MEMORY : { kind: 'error', message: again.message, line: again.line };
    }
    // vm's own limit in the child is the grace's end: up to the case's limit this side decides
    const message = { type: 'call', style, args: JSON.stringify(args), limit, timeout: this.timeoutMs + GRACE_MS };
    const end = await this.request(message, this.timeoutMs, { graceMs: GRACE_MS, signal });
    if ('aborted' in end) return { kind: 'error', message: 'stopped', line: null };
    const outOfTime = 'silent' in end || ('reply' in end && (end.reply.timedOut || end.late));
    if (outOfTime || end.full) this.stop(); // a fresh child for the next case
    if (outOfTime) return end.full ? MEMORY : { kind: 'timeout', ms: this.timeoutMs };
    if ('died' in end) return end.died === 'memory' ? MEMORY : { kind: 'error', message: DIED, line: null };
    const o = parse(end.reply.json);
    if (!isOutcome(o)) return { kind: 'error', message: 'the answer could not be read', line: null };
    // V8 could not get the memory for a buffer: the same cap, met by one allocation.
    return o.kind === 'error' && /^RangeError: Array buffer allocation failed/.test(o.message) ? MEMORY : o;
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

  /**
   * Sends one request and waits for its answer, the child's death or the watchdog; the child's
   * memory is watched meanwhile, and `signal` kills it. The watchdog: with `graceMs`, at `limitMs`
   * unless the memory is growing, else `graceMs` + WATCHDOG_MS later; without, at `limitMs` +
   * WATCHDOG_MS + `slackMs` (the child's vm limit stops it first).
   */
  private request(
    message: Record<string, unknown>,
    limitMs: number,
    o: { slackMs?: number; graceMs?: number; signal?: AbortSignal } = {},
  ): Promise<Ending> {
    const { signal, graceMs = 0 } = o;
    const c = this.child!;
    const id = this.nextId++;
    const started = Date.now();
    let overCap = false;
    const watch = c.pid === undefined ? null : watchMemory(c.pid, MEMORY_MB, () => ((overCap = true), this.stop()));
    return new Promise<Ending>((resolve) => {
      const done = (e: DistributiveOmit<Ending, 'full'>) => {
        clearTimeout(timer);
        watch?.stop();
        signal?.removeEventListener('abort', onAbort);
        c.off('message', onMessage);
        c.off('close', onClose);
        resolve({ ...e, full: (watch?.grownMb() ?? 0) > GROWTH_MB } as Ending);
      };
      const onMessage = (r: Reply) => {
        if (r && r.id === id) done({ reply: r, late: Date.now() - started > limitMs });
      };
      // 'close' comes after the child's stderr is read to its end.
      const onClose = () => {
        const memory = overCap || /out of memory|allocation failed/i.test(this.stderr);
        if (this.child === c) this.child = null;
        done({ died: memory ? 'memory' : 'other' });
      };
      const onAbort = () => {
        this.stop();
        done({ aborted: true });
      };
      let timer = setTimeout(
        () => {
          if (graceMs > 0 && (watch?.grownMb() ?? 0) > GROWING_MB) timer = setTimeout(() => done({ silent: true }), graceMs + WATCHDOG_MS);
          else done({ silent: true });
        },
        limitMs + (graceMs > 0 ? 0 : WATCHDOG_MS + (o.slackMs ?? 0)),
      );
      c.on('message', onMessage);
      c.on('close', onClose);
      if (signal?.aborted) return onAbort();
      signal?.addEventListener('abort', onAbort, { once: true });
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
 * each case limited to `timeoutMs` (loading to `loadMs`, default LOAD_LIMIT_MS, or the case's limit if longer); or, when the code does not load (a syntax error, a throw at the
 * top level, no function of that name), what went wrong. Call dispose() at the end.
 */
export async function startSandbox(
  code: string,
  name: string,
  timeoutMs: number,
  o: { loadMs?: number } = {},
): Promise<{ ok: true; caller: SandboxCaller } | (LoadResult & { ok: false })> {
  const sandbox = new ChildSandbox(code, name, timeoutMs, Math.max(timeoutMs, o.loadMs ?? LOAD_LIMIT_MS));
  const loaded = await sandbox.load();
  if (!loaded.ok) {
    await sandbox.dispose();
    return loaded;
  }
  return { ok: true, caller: sandbox };
}
