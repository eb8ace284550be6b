// One run of the student's program for `icg check --exec` (./exec-caller.ts): spawned through the
// shell in a process group of its own, its stdout read as lines, its stderr's end kept, and the
// group killed at the end; every live group is killed when icg exits, however it exits.
import { spawn, type ChildProcess } from 'node:child_process';
import { constants } from 'node:os';

/** The longest answer line read; a longer one is what cannot be read. */
export const MAX_LINE = 1 << 20;
/** What is kept of the program's stderr, and shown of it in a failure. */
const STDERR_KEEP = 8192;
const STDERR_LINES = 5;
const STDERR_CHARS = 600;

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
export class Program {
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
