// The Caller of `icg check NAME --exec "CMD"`: the student's own program (any language), run once
// through the shell in the current folder and kept alive across cases, spoken to in the line
// protocol of src/check/harness/protocol.ts. A case that crashes it (a signal, an exit), that it
// answers with what cannot be read, or that runs past the time limit fails with the reason in
// words and the last lines of its stderr; its process group is killed (the shell and all it
// started) and the program is started again for the next case. Nothing is left running when icg
// exits: dispose() kills the group, and so do the process's exit and Ctrl+C.
import { spawn, type ChildProcess } from 'node:child_process';
import { constants } from 'node:os';
import { decodeAnswer, encodeCase, quote } from '../check/harness/protocol.ts';
import { OUTPUT_LIMIT } from '../check/sandbox-program.ts';
import type { Caller, CallStyle, FunctionName, Json, Outcome } from '../check/types.ts';

/** The time the program has to print `ready` (a JVM's start-up is not the first case's time). */
export const READY_MS = 10_000;
/** The longest answer line read; a longer one is what cannot be read. */
export const MAX_LINE = 1 << 20;
/** The lines of a value answer read at most (a pixel answer has OUTPUT_LIMIT). */
export const MAX_LINES = 100_000;
/** What is kept of the program's stderr, and shown of it in a failure. */
const STDERR_KEEP = 8192;
const STDERR_LINES = 5;
const STDERR_CHARS = 600;

/** What ends the wait for one answer. */
type Got = { lines: string[] } | { garbage: string } | { over: true } | { died: string } | { timeout: true } | { aborted: true };

/** Why a signal ends a program, in words. */
const SIGNAL_WORDS: Record<string, string> = {
  SIGSEGV: 'segmentation fault: a bad memory access',
  SIGFPE: 'arithmetic error',
  SIGABRT: 'aborted: a failed assert or an uncaught exception',
  SIGBUS: 'bus error: a bad memory access',
  SIGILL: 'illegal instruction',
  SIGKILL: 'killed',
  SIGTERM: 'terminated',
  SIGPIPE: 'its output was closed',
  SIGXCPU: 'CPU time limit',
};

/** "died with SIGFPE (arithmetic error)" or "exited with code 1"; a shell's 128 + n is signal n. */
export function deathWords(code: number | null, signal: string | null): string {
  let sig = signal;
  if (!sig && code !== null && code > 128) sig = Object.entries(constants.signals).find(([, n]) => n === code - 128)?.[0] ?? null;
  if (sig) return `died with ${sig}${SIGNAL_WORDS[sig] ? ` (${SIGNAL_WORDS[sig]})` : ''}`;
  return `exited with code ${code ?? '?'}`;
}

/** The live process groups, killed when icg exits however it exits. */
const groups = new Set<number>();
const killGroup = (pid: number) => {
  try {
    process.kill(-pid, 'SIGKILL');
  } catch {
    // already gone
  }
  groups.delete(pid);
};
const killAll = () => [...groups].forEach(killGroup);
const onSignal = (sig: NodeJS.Signals) => {
  killAll();
  process.exit(128 + (constants.signals[sig] ?? 2));
};
function track(pid: number) {
  if (groups.size === 0) {
    process.on('exit', killAll);
    process.on('SIGINT', onSignal);
    process.on('SIGTERM', onSignal);
  }
  groups.add(pid);
}
function untrack(pid: number) {
  killGroup(pid);
  if (groups.size === 0) {
    process.off('exit', killAll);
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
  }
}

/** One running CMD: its output read as lines, handed to whoever waits for them. */
class Program {
  readonly child: ChildProcess;
  stderr = '';
  private rest = '';
  private queue: string[] = [];
  private head = 0;
  private longLine = false;
  /** Set when the program has ended: how, in words. */
  ended: string | null = null;
  private wake: (() => void) | null = null;

  constructor(cmd: string) {
    this.child = spawn(cmd, { shell: true, detached: true, stdio: ['pipe', 'pipe', 'pipe'], cwd: process.cwd(), windowsHide: true });
    if (this.child.pid !== undefined) track(this.child.pid);
    this.child.stdout!.setEncoding('utf8');
    this.child.stderr!.setEncoding('utf8');
    this.child.stdout!.on('data', (t: string) => this.data(t));
    this.child.stderr!.on('data', (t: string) => (this.stderr = (this.stderr + t).slice(-STDERR_KEEP)));
    this.child.stdin!.on('error', () => {}); // EPIPE: the program has ended; 'exit' says how
    this.child.on('error', (e) => this.end(`could not be started (${e.message})`));
    this.child.on('exit', (code, signal) => {
      // the last output may still be on its way: read it first (a group member may hold the pipe: not for long)
      if (this.child.stdout!.readableEnded) return this.end(deathWords(code, signal));
      const t = setTimeout(() => this.end(deathWords(code, signal)), 100);
      this.child.stdout!.once('end', () => (clearTimeout(t), this.end(deathWords(code, signal))));
    });
  }

  private data(t: string) {
    const parts = (this.rest + t).split('\n');
    this.rest = parts.pop()!;
    if (this.rest.length > MAX_LINE) this.longLine = true;
    for (const p of parts) this.queue.push(p.endsWith('\r') ? p.slice(0, -1) : p);
    this.wake?.();
  }

  private end(how: string) {
    this.ended ??= how;
    this.wake?.();
  }

  /** The next line, or why there is none (null: wait). */
  take(): string | { long: true } | { ended: string } | null {
    if (this.head < this.queue.length) {
      const line = this.queue[this.head++];
      if (this.head === this.queue.length) {
        this.queue = [];
        this.head = 0;
      }
      return line;
    }
    if (this.longLine) return { long: true };
    if (this.ended !== null) return { ended: this.ended };
    return null;
  }

  /** Resolves when there is something to take(). */
  waitForMore(): Promise<void> {
    return new Promise((resolve) => (this.wake = () => ((this.wake = null), resolve())));
  }

  send(line: string) {
    if (this.ended === null) this.child.stdin!.write(`${line}\n`);
  }

  kill() {
    if (this.child.pid !== undefined) untrack(this.child.pid);
    this.ended ??= 'killed';
    this.wake?.();
  }

  /** Resolves when the shell has exited and been reaped (or after a second). */
  gone(): Promise<void> {
    const c = this.child;
    if (c.exitCode !== null || c.signalCode !== null || c.pid === undefined) return Promise.resolve();
    return new Promise((resolve) => {
      const t = setTimeout(resolve, 1000);
      c.once('exit', () => (clearTimeout(t), resolve()));
    });
  }

  /** The last lines of its stderr, bounded, for a failure's words. */
  stderrTail(): string {
    const lines = this.stderr.trimEnd().split('\n').slice(-STDERR_LINES).join('\n');
    if (!lines.trim()) return '';
    const t = lines.length > STDERR_CHARS ? `…${lines.slice(-STDERR_CHARS)}` : lines;
    return `; its stderr ended with: ${t.replace(/\n/g, ' | ')}`;
  }
}

/** A Caller that can be ended: dispose() kills the program's process group. */
export interface ExecCaller extends Caller {
  dispose(): Promise<void>;
}

class ExecProgramCaller implements ExecCaller {
  private program: Program | null = null;
  private disposed = false;
  /** The programs killed so far: dispose() waits until each is reaped. */
  private killed: Program[] = [];

  constructor(
    private readonly cmd: string,
    private readonly name: FunctionName,
    private readonly timeoutMs: number,
    private readonly readyMs: number,
  ) {}

  /** Starts the program and waits for its `ready`; null when it is, else why not. */
  async start(): Promise<string | null> {
    this.stop();
    const p = new Program(this.cmd);
    this.program = p;
    const first = await this.collect(p, this.readyMs, undefined, 'ready');
    if ('lines' in first) return null;
    this.stop();
    if ('timeout' in first) return `the program did not print "ready" within ${this.readyMs / 1000} s${p.stderrTail()}`;
    if ('died' in first) return `the program ${first.died} before it printed "ready"${p.stderrTail()}`;
    if ('garbage' in first) return `the program's first line was ${first.garbage}, not "ready"${p.stderrTail()}`;
    return 'the program was stopped before it was ready';
  }

  /** `limit`: the most setPixel calls (pixel lines) the case may make. */
  async call(style: CallStyle, args: Json[], signal?: AbortSignal, limit = OUTPUT_LIMIT): Promise<Outcome> {
    if (this.disposed) return { kind: 'error', message: 'the check has ended', line: null };
    const on = `${this.name}(${args.map((a) => JSON.stringify(a)).join(', ')})`;
    const shownOn = on.length > 200 ? `${on.slice(0, 200)}…)` : on;
    const crash = (words: string, tail = ''): Outcome => ({
      kind: 'error',
      message: `the program ${words} on ${shownOn}${tail}`,
      line: null,
      crash: true,
    });
    if (!this.program) {
      const why = await this.start();
      if (why) return { kind: 'error', message: why, line: null, crash: true };
    }
    const p = this.program!;
    p.send(encodeCase(this.name, args));
    const got = await this.collect(p, this.timeoutMs, signal, style === 'pixels' ? 'pixels' : 'value', limit);
    if ('lines' in got) {
      const d = decodeAnswer(this.name, got.lines);
      if (d.ok) return d.outcome.kind === 'output' ? { kind: 'output', limit } : d.outcome;
      this.stop(); // out of step with the protocol: a fresh start for the next case
      return crash(`printed what cannot be read: ${d.why}`);
    }
    const tail = 'died' in got ? p.stderrTail() : '';
    this.stop();
    if ('timeout' in got) return { kind: 'timeout', ms: this.timeoutMs };
    if ('over' in got) return { kind: 'output', limit };
    if ('aborted' in got) return { kind: 'error', message: 'stopped', line: null };
    if ('garbage' in got) return crash(`printed what cannot be read: ${got.garbage}`);
    return crash(got.died, tail);
  }

  /** Kills the program's group and waits (at most a second) until its shell is reaped. */
  async dispose(): Promise<void> {
    this.disposed = true;
    this.stop();
    await Promise.all(this.killed.map((p) => p.gone()));
    this.killed = [];
  }

  private stop() {
    if (this.program) {
      this.program.kill();
      this.killed.push(this.program);
    }
    this.program = null;
  }

  /** The lines up to `end` (or, at start, the `ready` line), or what came instead, within `ms`. */
  private async collect(
    p: Program,
    ms: number,
    signal: AbortSignal | undefined,
    what: 'ready' | CallStyle,
    cap = OUTPUT_LIMIT,
  ): Promise<Got> {
    let result: Got | null = null;
    const timer = setTimeout(() => ((result ??= { timeout: true }), p.kill()), ms);
    const onAbort = () => ((result ??= { aborted: true }), p.kill());
    signal?.addEventListener('abort', onAbort, { once: true });
    if (signal?.aborted) onAbort();
    const lines: string[] = [];
    const ready = what === 'ready';
    const limit = what === 'pixels' ? cap : MAX_LINES;
    try {
      for (;;) {
        const next = p.take();
        if (result) return result;
        if (next === null) {
          await p.waitForMore();
          continue;
        }
        if (typeof next === 'string') {
          if (ready) return next.trim() === 'ready' ? { lines: [] } : { garbage: quote(next) };
          if (next.trim() === 'end') return { lines };
          lines.push(next);
          if (lines.length > limit) return what === 'pixels' ? { over: true } : { garbage: `more than ${limit} lines` };
          continue;
        }
        if ('long' in next) return { garbage: `a line longer than ${MAX_LINE} characters` };
        return { died: next.ended };
      }
    } finally {
      clearTimeout(timer);
      signal?.removeEventListener('abort', onAbort);
    }
  }
}

/**
 * Starts `cmd` (through the shell, in the current folder) for function `name`, each case limited to
 * `timeoutMs`, and waits for its `ready`; or says why it could not (it exited first, printed
 * something else, took longer than READY_MS). Call dispose() at the end.
 */
export async function startExec(
  cmd: string,
  name: FunctionName,
  timeoutMs: number,
  o: { readyMs?: number } = {},
): Promise<{ ok: true; caller: ExecCaller } | { ok: false; message: string }> {
  const caller = new ExecProgramCaller(cmd, name, timeoutMs, o.readyMs ?? READY_MS);
  const why = await caller.start();
  if (why) {
    await caller.dispose();
    return { ok: false, message: why };
  }
  return { ok: true, caller };
}
