// The Caller of `icg check NAME --exec "CMD"`: the student's own program (any language), run once
// through the shell in the current folder and kept alive across cases, spoken to in the line
// protocol of src/check/harness/protocol.ts. A case that crashes it (a signal, an exit), that it
// answers with what cannot be read, or that runs past the time limit fails with the reason in
// words and the last lines of its stderr; its process group is killed (the shell and all it
// started) and the program is started again for the next case. Nothing is left running when icg
// exits: dispose() kills the group, and so do the process's exit and Ctrl+C.
import { decodeAnswer, encodeCase, quote } from '../check/harness/protocol.ts';
import { OUTPUT_LIMIT } from '../check/sandbox-program.ts';
import type { Caller, CallStyle, FunctionName, Json, Outcome } from '../check/types.ts';
import { MAX_LINE, Program } from './exec-program.ts';

export { deathWords } from './exec-program.ts';

/** The time the program has to print `ready` (a JVM's start-up is not the first case's time). */
const READY_MS = 10_000;
/** The lines of a value answer read at most (a pixel answer has OUTPUT_LIMIT). */
const MAX_LINES = 100_000;
/** What ends the wait for one answer. */
type Got = { lines: string[] } | { garbage: string } | { over: true } | { died: string } | { timeout: true } | { aborted: true };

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
