// The browser's sandbox for a student's function: a dedicated Web Worker made from a Blob for the
// run (its script: src/app/your-code/sandbox-source.ts), never the page's thread. Each case has a
// time limit: a case that does not answer in time gets its worker terminated, the outcome
// 'timeout', and the next case a fresh worker. Every answer is checked before use. The Blob URL is
// revoked and the worker terminated at the end, and when the page is left.
import type { Caller, CallStyle, Json, Outcome } from '../../check/types.ts';
import { workerSource, readLoad, readOutcome, syntaxLine, OUTPUT_LIMIT } from './sandbox-source.ts';

export const CASE_LIMIT_MS = 1000;
/** A fresh worker's start plus the code's top level (a loop there is stopped after this). */
export const LOAD_LIMIT_MS = 10_000;

export interface Sandbox extends Caller {
  /** Terminates the worker; a call still waiting is answered as stopped. Later calls start none. */
  dispose(): void;
}

type Load = { ok: true } | { ok: false; message: string; line: number | null };

interface Live {
  w: Worker;
  ready: Promise<Load>;
  waiting: Map<number, (o: Outcome) => void>;
}

export function workerSandbox(code: string, name: string, o: { caseMs?: number; signal?: AbortSignal } = {}): Sandbox {
  const caseMs = o.caseMs ?? CASE_LIMIT_MS;
  const url = URL.createObjectURL(new Blob([workerSource(code, name)], { type: 'text/javascript' }));
  let live: Live | null = null;
  let loadError: Load | null = null; // the code does not load: every case gets this error, no new worker
  let disposed = false;
  let nextId = 1;

  const start = (): Live => {
    const w = new Worker(url, { name: 'your code' });
    const waiting = new Map<number, (o: Outcome) => void>();
    let settle: (l: Load) => void = () => {};
    const ready = new Promise<Load>((res) => (settle = res));
    w.addEventListener('message', (e: MessageEvent<unknown>) => {
      const d = e.data as { id?: unknown; json?: unknown } | null;
      if (!d || typeof d !== 'object' || typeof d.id !== 'number') return;
      if (d.id === 0) return settle(readLoad(d.json));
      const done = waiting.get(d.id);
      if (!done) return;
      waiting.delete(d.id);
      done(readOutcome(d.json));
    });
    w.addEventListener('error', (e: ErrorEvent) => {
      e.preventDefault();
      // before the load's answer: the code does not parse (or the script failed); later: an error
      // thrown outside the function's call (a timer), which no case waits for
      settle({
        ok: false,
        message: String(e.message || 'the code does not load').replace(/^Uncaught /, ''),
        line: syntaxLine(e.lineno, code),
      });
    });
    return { w, ready, waiting };
  };
  const stop = (answer: Outcome) => {
    if (!live) return;
    live.w.terminate();
    for (const done of live.waiting.values()) done(answer);
    live = null;
  };
  const dispose = () => {
    if (disposed) return;
    disposed = true;
    stop({ kind: 'error', message: 'stopped', line: null });
    URL.revokeObjectURL(url);
  };
  o.signal?.addEventListener('abort', dispose, { once: true });

  /** `p`, or onTime() when it has not settled within `ms`. */
  const timed = <T>(p: Promise<T>, ms: number, onTime: () => T): Promise<T> =>
    new Promise<T>((res) => {
      const t = setTimeout(() => res(onTime()), ms);
      void p.then((v) => (clearTimeout(t), res(v)));
    });

  return {
    dispose,
    async call(style: CallStyle, args: Json[]): Promise<Outcome> {
      if (disposed) return { kind: 'error', message: 'stopped', line: null };
      if (loadError && !loadError.ok) return { kind: 'error', message: loadError.message, line: loadError.line };
      const timeout: Outcome = { kind: 'timeout', ms: caseMs };
      live ??= start();
      const l = live;
      const id = nextId++;
      // A fresh worker's start and the code's top level get their own, longer limit (a busy
      // machine can take a second just to start a worker); the call then gets the case's limit.
      const loadMs = Math.max(caseMs, LOAD_LIMIT_MS);
      const loaded = await timed(l.ready, loadMs, (): Load | null => null);
      if (loaded === null) {
        if (live === l) stop({ kind: 'timeout', ms: loadMs });
        return { kind: 'timeout', ms: loadMs };
      }
      if (!loaded.ok) {
        loadError = loaded;
        stop(timeout);
        return { kind: 'error', message: loaded.message, line: loaded.line };
      }
      if (live !== l) return { kind: 'error', message: 'stopped', line: null };
      return timed(
        new Promise<Outcome>((res) => {
          l.waiting.set(id, res);
          l.w.postMessage({ id, style, args: JSON.stringify(args), limit: OUTPUT_LIMIT });
        }),
        caseMs,
        () => {
          if (live === l) stop(timeout);
          return timeout;
        },
      );
    },
  };
}
