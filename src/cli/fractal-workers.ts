// `icg fractal` on every core: the frame is cut into the page's tiles (full-height strips for the
// Mandelbrot set, so mirrored rows stay in one tile; bands for Julia and for deep views) and handed
// out to worker_threads, with the main thread working as one of them from the first moment. A worker
// is online some 40 ms after it is started and at full speed (its kernel compiled) some 100 ms after,
// so on a short frame the main thread would end up waiting for the few tiles a cold worker still
// holds; instead, once no tile is left to hand out, the main thread renders the tiles the workers
// still hold, from the last handed out, and whichever result comes first is kept. Two threads are
// then never much slower than one, and nearly twice as fast on a long frame. Every tile runs the
// kernel renderFast (or renderDeep) runs, so the counts are the one-thread render's, pixel for pixel
// (tests/unit/fractal/threads.test.ts).
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { handleRequest, placeTile, planTiles, defaultTileShape, type TileRequest, type TileResult } from '../fractal/tiles.ts';
import { renderFast } from '../fractal/escape.ts';
import type { FractalView } from '../fractal/view.ts';
import { renderDeep, type DeepView, type DeepReference } from '../fractal/deep/index.ts';
import { warmUpKernel } from '../fractal/warm-up.ts';

/** Below this much work at worst (pixels × m) one thread is quicker than starting workers. */
export const THREADS_MIN_WORK = 2e7;
/** Tiles a worker holds at once (the next is there when one ends). */
const DEPTH = 2;
/** Deep tiles: bands (no mirrored rows to keep together). */
const DEEP_TILE: [number, number] = [128, 32];

/** Threads to use: ICG_THREADS when set (1 renders on the main thread only), else every core. */
export function threadCount(env: NodeJS.ProcessEnv = process.env): number {
  const n = Number(env.ICG_THREADS);
  if (env.ICG_THREADS !== undefined && Number.isInteger(n) && n >= 1) return Math.min(n, 64);
  return availableParallelism();
}

const DATA_JS = 'data:text/javascript,';

/** The line the CLI writes to stderr when a worker fails (the counts are still whole: the main thread took its tiles). */
export const workerLostNote = (e: Error): string => `icg: a fractal worker failed (${e.message}); the main thread rendered its tiles`;

/**
 * The worker's code. Compiled (this module bundled into dist-cli/icg.cjs), the entry is the file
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

/** Jobs of this process: the main thread keeps the reference orbit of the deep job it is on by number. */
let jobs = 0;

export interface ThreadOptions {
  /** Threads in all, the main thread included (threadCount() unless given). */
  threads?: number;
  /** A deep view and its reference orbit: every tile by perturbation (`v` then gives only the kind and the size). */
  deep?: { view: DeepView; ref: DeepReference };
  /** false: the main thread only hands out tiles (tests use it to see the workers' counts). */
  mainThread?: boolean;
  /** Deep views: Σ (k + 1) of the frame and the iterations of it jumped by linear approximation, added to. */
  deepStats?: { iterations: number; skipped: number };
  /** Filled in with the tiles whose results were kept, by who rendered them. */
  stats?: { tiles: number; byMain: number; byWorkers: number };
  /** Starts a worker (tests start one that fails); the fractal worker unless given. */
  makeWorker?: () => Worker;
  /** Told when a worker fails and the main thread takes its tiles over (the CLI writes it to stderr). */
  onWorkerLost?: (e: Error) => void;
  /** Told after each tile: how many of how many are done (the CLI's progress on long work). */
  onProgress?: (done: number, total: number) => void;
}

/**
 * The counts of a view (row-major, top row first: exactly renderFast's, or renderDeep's for a deep
 * view), on the main thread and threads − 1 workers. One thread, or a small view, renders on the main
 * thread alone.
 */
export async function renderOnThreads(v: FractalView, opts: ThreadOptions = {}): Promise<Uint32Array> {
  const { deep, stats } = opts;
  const threads = opts.threads ?? threadCount();
  const mainWorks = opts.mainThread ?? true;
  const small = v.width * v.height * v.m < THREADS_MIN_WORK;
  if (!deep && !small) warmUpKernel();
  if (threads <= 1 || small) return renderAlone(v, opts);
  const [tw, th] = deep ? DEEP_TILE : defaultTileShape(v);
  const tiles = planTiles(v.width, v.height, tw, th);
  const job = ++jobs;
  const request = (id: number, withRef: boolean) => tileRequest(v, deep, job, id, tiles[id], withRef);
  const frame = new Uint32Array(v.width * v.height);
  const done = new Uint8Array(tiles.length);
  let left = tiles.length;
  let next = 0; // the first tile not handed out yet
  let mainHasRef = false;
  const workers: Worker[] = [];

  return new Promise<Uint32Array>((resolve, reject) => {
    let over = false;
    const finish = (e?: Error) => {
      if (over) return;
      over = true;
      for (const w of workers) {
        w.removeAllListeners('exit');
        void w.terminate();
      }
      if (e) reject(e);
      else resolve(frame);
    };
    if (stats) Object.assign(stats, { tiles: tiles.length, byMain: 0, byWorkers: 0 });
    const take = (res: TileResult, byMain: boolean) => {
      if (over || done[res.id]) return; // a tile both threads rendered: the first result counts
      done[res.id] = 1;
      tally(opts, res, byMain);
      placeTile(frame, v.width, v.height, res.tile, res.counts);
      if (--left === 0) finish();
      else opts.onProgress?.(tiles.length - left, tiles.length);
    };
    // A worker that fails is dropped: the main thread renders the tiles it held (it takes every tile
    // not done once none is left to hand out). Without the main thread the frame fails with it.
    const lost = (w: Worker, e: Error) => {
      if (over) return;
      if (!mainWorks) return finish(e);
      w.removeAllListeners();
      void w.terminate();
      opts.onWorkerLost?.(e);
    };
    for (let i = 1; i < threads; i++) {
      const w = (opts.makeWorker ?? startWorker)();
      let held = 0,
        sent = 0; // the first request to a worker carries the deep job's reference orbit
      const feed = () => {
        for (; held < DEPTH && next < tiles.length; held++) w.postMessage(request(next++, sent++ === 0));
      };
      w.on('message', (res: TileResult) => {
        held--;
        take(res, false);
        if (!over) feed();
      });
      w.on('error', (e: unknown) => lost(w, e instanceof Error ? e : new Error(String(e))));
      w.on('exit', (code) => lost(w, new Error(`a fractal worker stopped (exit code ${code})`)));
      workers.push(w);
      feed();
    }
    // The main thread: one tile a task, so that the workers' results get in between.
    const step = () => {
      if (over) return;
      let id = -1;
      if (next < tiles.length) id = next++;
      else for (let j = tiles.length - 1; j >= 0 && id < 0; j--) if (!done[j]) id = j; // held by a worker
      if (id < 0) return; // cannot happen: left > 0 means some tile is not done
      try {
        take(handleRequest(request(id, !mainHasRef)), true);
        mainHasRef = true;
      } catch (e) {
        finish(e instanceof Error ? e : new Error(String(e)));
        return;
      }
      if (!over) setImmediate(step);
    };
    if (mainWorks) setImmediate(step);
  });
}

/** The whole view on the main thread (one thread, or a small view). */
function renderAlone(v: FractalView, opts: ThreadOptions): Uint32Array {
  const { deep, stats } = opts;
  if (stats) Object.assign(stats, { tiles: 1, byMain: 1, byWorkers: 0 });
  if (!deep) return renderFast(v);
  const ds = { skipped: 0 },
    counts = renderDeep(deep.view, deep.ref, undefined, ds);
  if (opts.deepStats) {
    opts.deepStats.skipped += ds.skipped;
    for (let i = 0; i < counts.length; i++) opts.deepStats.iterations += counts[i] + 1;
  }
  return counts;
}

/** The request for tile `id` of job `job`; `withRef`: the deep job's reference orbit goes with it (a thread's first request). */
function tileRequest(
  v: FractalView,
  deep: ThreadOptions['deep'],
  job: number,
  id: number,
  tile: TileRequest['tile'],
  withRef: boolean,
): TileRequest {
  return {
    type: 'render',
    job,
    id,
    view: v,
    tile,
    step: 1,
    smooth: false,
    ...(deep ? { deep: { view: deep.view, ...(withRef ? { ref: deep.ref } : {}) } } : {}),
  };
}

/** A kept tile in the stats: who rendered it, and a deep tile's iterations and those it jumped. */
function tally(opts: ThreadOptions, res: TileResult, byMain: boolean): void {
  if (opts.stats) opts.stats[byMain ? 'byMain' : 'byWorkers']++;
  if (opts.deepStats) {
    opts.deepStats.iterations += res.iterations;
    opts.deepStats.skipped += res.skipped ?? 0;
  }
}
