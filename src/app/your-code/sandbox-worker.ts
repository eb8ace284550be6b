// The browser's sandbox for a student's function: a worker in the opaque origin of a sandbox frame
// made for the run (sandbox-frame.ts), never the page's thread nor the app's origin. The code is
// loaded once per worker and the worker answers case after case, its timers cleared after each.
// Each case has a time limit: a case that does not answer in time gets its worker terminated and
// the outcome 'timeout'. A time-out in a worker that had answered before may be work an earlier
// case left behind (a promise that keeps it busy): the case is tried again in a fresh worker, whose
// time-out is the case's own. Every answer is checked before use.
import type { Caller, CallStyle, Json, Outcome } from '../../check/types.ts';
import { consoleLines } from '../../check/sandbox-program.ts';
import { WORKER_SCRIPT, readConsole, readLoad, readOutcome, readReply, stripExports, OUTPUT_LIMIT } from './sandbox-source.ts';
import { sandboxFrame, type FrameWorker, type SandboxFrame } from './sandbox-frame.ts';

const CASE_LIMIT_MS = 1000;
/** The frame's and a fresh worker's start plus the code's top level (a loop there is stopped after this). */
const LOAD_LIMIT_MS = 10_000;

export interface Sandbox extends Caller {
  /** Ends the frame and its workers; a call still waiting is answered as stopped. Later calls start none. */
  dispose(): void;
  /** The first lines the code printed with console.log so far (at most CONSOLE_LINES + 1, the last saying how many more). */
  printed(): string[];
}

type Load = { ok: true } | { ok: false; message: string; line: number | null };

interface Live {
  w: FrameWorker;
  ready: Promise<Load>;
  /** Calls this worker answered. */
  answered: number;
  waiting: { id: number; done: (o: Outcome) => void } | null;
}

const stopped: Outcome = { kind: 'error', message: 'stopped', line: null };

export function workerSandbox(
  code: string,
  name: string,
  o: { caseMs?: number; loadMs?: number; signal?: AbortSignal; frame?: () => SandboxFrame } = {},
): Sandbox {
  const caseMs = o.caseMs ?? CASE_LIMIT_MS;
  const loadMs = Math.max(caseMs, o.loadMs ?? LOAD_LIMIT_MS);
  const frame = (o.frame ?? (() => sandboxFrame(WORKER_SCRIPT)))();
  const printed = consoleLines();
  let live: Live | null = null;
  let loadError: Load | null = null; // the code does not load: every case gets this error, no new worker
  let disposed = false;
  let nextId = 1;
  let queue: Promise<unknown> = Promise.resolve(); // one call at a time
  let onDispose = () => {};
  const whenDisposed = new Promise<null>((res) => (onDispose = () => res(null))); // Stop ends a wait for a load too

  const start = (): Live => startLive(frame, printed, { code, name }, end);
  const end = (l: Live) => {
    l.w.stop();
    if (live === l) live = null;
  };
  const dispose = () => {
    if (disposed) return;
    disposed = true;
    const l = live;
    live = null;
    if (l?.waiting) l.waiting.done(stopped);
    onDispose();
    frame.dispose();
  };
  o.signal?.addEventListener('abort', dispose, { once: true });

  /** One call on worker `l`: its load first (the load's own, longer limit), then the case's limit. */
  async function callOn(l: Live, style: CallStyle, args: Json[], limit: number): Promise<Outcome> {
    const loaded = await timed(Promise.race([l.ready, whenDisposed]), loadMs, (): Load | null => null);
    if (disposed) return stopped;
    if (loaded === null) {
      end(l);
      return { kind: 'timeout', ms: loadMs };
    }
    if (!loaded.ok) {
      loadError = loaded;
      end(l);
      return { kind: 'error', message: loaded.message, line: loaded.line };
    }
    const id = nextId++;
    return timed(
      new Promise<Outcome>((res) => {
        l.waiting = { id, done: res };
        l.w.send(JSON.stringify({ id, op: 'call', style, args: JSON.stringify(args), limit }));
      }),
      caseMs,
      () => {
        l.waiting = null;
        end(l);
        return { kind: 'timeout', ms: caseMs };
      },
    );
  }

  async function call(style: CallStyle, args: Json[], limit: number): Promise<Outcome> {
    if (disposed) return stopped;
    if (loadError && !loadError.ok) return { kind: 'error', message: loadError.message, line: loadError.line };
    const l = (live ??= start());
    const outcome = await callOn(l, style, args, limit);
    // late in a worker that had answered before: this case's fault, or what an earlier one left?
    if (outcome.kind === 'timeout' && l.answered > 0 && !disposed) return callOn((live = start()), style, args, limit);
    return outcome;
  }

  return {
    dispose,
    printed: () => printed.all(),
    call(style, args, _signal, limit = OUTPUT_LIMIT) {
      const next = queue.then(() => call(style, args, limit));
      queue = next.catch(() => {});
      return next;
    },
  };
}

/** `p`, or onTime() when it has not settled within `ms`. */
function timed<T>(p: Promise<T>, ms: number, onTime: () => T): Promise<T> {
  return new Promise<T>((res) => {
    const t = setTimeout(() => res(onTime()), ms);
    void p.then((v) => (clearTimeout(t), res(v)));
  });
}

/** A worker on the frame with the student's code loading in it; `end` stops it (after a failure too). */
function startLive(
  frame: SandboxFrame,
  printed: ReturnType<typeof consoleLines>,
  { code, name }: { code: string; name: string },
  end: (l: Live) => void,
): Live {
  let settle: (l: Load) => void = () => {};
  const ready = new Promise<Load>((res) => (settle = res));
  let loaded = false;
  const l: Live = { w: null as unknown as FrameWorker, ready, answered: 0, waiting: null };
  const fail = (message: string) => {
    if (!loaded) settle({ ok: false, message, line: null });
    const waiting = l.waiting;
    l.waiting = null;
    waiting?.done({ kind: 'error', message, line: null });
    end(l);
  };
  l.w = frame.start(
    (text) => {
      const reply = readReply(text);
      if (!reply) return fail('the sandbox sent back a message that is not an answer');
      if (!loaded && reply.id === 0) {
        loaded = true;
        const r = readLoad(reply.json);
        if (!r.ok) printed.add(readConsole(reply.json));
        return settle(r);
      }
      const waiting = l.waiting;
      if (!waiting || reply.id !== waiting.id) return fail('the sandbox sent back an answer to another question');
      l.waiting = null;
      l.answered++;
      printed.add(readConsole(reply.json));
      waiting.done(readOutcome(reply.json));
    },
    (why) => fail(why),
  );
  l.w.send(JSON.stringify({ id: 0, op: 'load', code, name, body: stripExports(code) }));
  return l;
}
