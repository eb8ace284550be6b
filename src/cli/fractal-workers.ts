// `icg fractal` on every core: the frame is cut into the page's tiles (full-height strips for the
// Mandelbrot set, so mirrored rows stay in one tile; bands for Julia) and handed out by the page's
// TileScheduler to worker_threads, with the main thread working as one of them (no thread to wait
// for at start, no idle core). Every tile runs the same fast kernel as renderFast, so the counts are
// the same as the one-thread render's, pixel for pixel (tests/unit/fractal/threads.test.ts).
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { handleRequest, placeTile, TileScheduler, type TileResult, type TileWorker } from '../fractal/tiles.ts';
import { renderFast } from '../fractal/escape.ts';
import type { FractalView } from '../fractal/view.ts';
import { warmUpKernel } from '../fractal/warm-up.ts';

/** Below this much work at worst (pixels × m) one thread is quicker than starting workers. */
export const THREADS_MIN_WORK = 2e7;

/** Threads to use: ICG_THREADS when set (1 renders on the main thread only), else every core. */
export function threadCount(env: NodeJS.ProcessEnv = process.env): number {
  const n = Number(env.ICG_THREADS);
  if (env.ICG_THREADS !== undefined && Number.isInteger(n) && n >= 1) return Math.min(n, 64);
  return availableParallelism();
}

/**
 * The worker's code. Compiled (this module bundled into dist-cli/icg.mjs), the entry is the file
 * built beside it; run as TypeScript (tsx, vitest), a small ES module registers tsx in the thread
 * first and then imports fractal-worker.ts.
 */
function startWorker(): Worker {
  const here = import.meta.url;
  if (!/\.ts$/.test(new URL(here).pathname)) return new Worker(new URL('./fractal-worker.mjs', here));
  const entry = new URL('./fractal-worker.ts', here).href;
  const tsx = import.meta.resolve('tsx/esm/api');
  const boot = `import { register } from ${JSON.stringify(tsx)}; register(); await import(${JSON.stringify(entry)});`;
  return new Worker(new URL(DATA_JS + encodeURIComponent(boot))); // a data: URL of the two lines above, not a file
}

function threadWorker(onError: (e: Error) => void): TileWorker {
  const w = startWorker();
  w.on('error', onError);
  w.on('exit', (code) => {
    if (code !== 0) onError(new Error(`a fractal worker stopped (exit code ${code})`));
  });
  return {
    post: (req) => w.postMessage(req),
    onResult: (fn) => w.on('message', (r: TileResult) => fn(r)),
    terminate: () => {
      w.removeAllListeners('exit');
      void w.terminate();
    },
  };
}

/** The main thread as a worker: each tile after the current task, so results of the others get in. */
function mainThreadWorker(): TileWorker {
  let deliver: (r: TileResult) => void = () => {};
  let stopped = false;
  return {
    post: (req) =>
      setImmediate(() => {
        if (!stopped) deliver(handleRequest(req));
      }),
    onResult: (fn) => {
      deliver = fn;
    },
    terminate: () => {
      stopped = true;
    },
  };
}

/**
 * The counts of a view (row-major, top row first: exactly renderFast's), on `threads` threads: the
 * main thread and threads − 1 workers. One thread, or a small view, renders on the main thread.
 */
const DATA_JS = 'data:text/javascript,';

export async function renderOnThreads(v: FractalView, threads = threadCount()): Promise<Uint32Array> {
  if (v.width * v.height * v.m >= THREADS_MIN_WORK) warmUpKernel();
  if (threads <= 1 || v.width * v.height * v.m < THREADS_MIN_WORK) return renderFast(v);
  const frame = new Uint32Array(v.width * v.height);
  return new Promise<Uint32Array>((resolve, reject) => {
    let failed = false;
    const fail = (e: Error) => {
      if (failed) return;
      failed = true;
      scheduler.dispose();
      reject(e);
    };
    let made = 0;
    const scheduler = new TileScheduler(() => (made++ === 0 ? mainThreadWorker() : threadWorker(fail)), threads);
    scheduler.render(v, {
      coarseStep: 1,
      onTile: (res) => placeTile(frame, v.width, v.height, res.tile, res.counts),
      onDone: () => {
        scheduler.dispose();
        resolve(frame);
      },
    });
  });
}
