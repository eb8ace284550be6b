// `icg fractal` renders on worker_threads (src/cli/fractal-workers.ts); the counts must be
// the one-thread render's, pixel for pixel, whatever the number of threads and the set.
import { describe, it, expect } from 'vitest';
import { Worker } from 'node:worker_threads';
import { renderOnThreads, threadCount, THREADS_MIN_WORK } from '../../../src/cli/fractal-workers.ts';
import { renderFast, renderPlain, example, type FractalView } from '../../../src/fractal/index.ts';
import { deepReference, renderDeep, type DeepView } from '../../../src/fractal/deep/index.ts';

function differing(a: Uint32Array, b: Uint32Array): number {
  let d = a.length === b.length ? 0 : Math.max(a.length, b.length);
  for (let i = 0; i < Math.min(a.length, b.length); i++) if (a[i] !== b[i]) d++;
  return d;
}

describe('icg fractal on several threads', () => {
  const views: FractalView[] = [
    { ...example('mandelbrot'), width: 333, height: 250, eps: 2, m: 400, uMin: -2.2, uMax: 0.7, vMin: -1.1, vMax: 1.1 },
    { ...example('mandelbrot'), width: 301, height: 207, eps: 100, m: 400, uMin: -0.8, uMax: -0.7, vMin: 0.05, vMax: 0.15 },
    { ...example('julia'), width: 257, height: 199, m: 500 },
  ];

  it('the workers alone give the one-thread counts: Mandelbrot (strips, mirrored rows) and Julia (bands), 1 and 2 workers', async () => {
    // (each call starts its workers: in TypeScript, through tsx, that takes a while; three calls)
    for (const [v, threads] of [
      [views[0], 2],
      [views[1], 3],
      [views[2], 2],
    ] as const) {
      expect(v.width * v.height * v.m).toBeGreaterThanOrEqual(THREADS_MIN_WORK); // really on workers
      const stats = { tiles: 0, byMain: 0, byWorkers: 0 };
      const counts = await renderOnThreads(v, { threads, mainThread: false, stats });
      expect(stats.byWorkers).toBe(stats.tiles);
      expect(stats.tiles).toBeGreaterThan(1);
      expect(differing(counts, renderFast(v)), `${v.kind} on ${threads - 1} workers`).toBe(0);
      if (v.kind === 'julia') expect(differing(counts, renderPlain(v))).toBe(0); // and the procedure itself
    }
  }, 60_000);

  it('the main thread does not wait for a worker that holds every tile: it renders them itself, the first result counts', async () => {
    // Two strips, both handed to the worker before the main thread starts; the worker (through tsx)
    // is not even online when the main thread has rendered them both.
    const v = { ...example('mandelbrot'), width: 64, height: 400, eps: 2, m: 1000, uMin: -2, uMax: 0.5, vMin: -1, vMax: 1 };
    expect(v.width * v.height * v.m).toBeGreaterThanOrEqual(THREADS_MIN_WORK);
    const stats = { tiles: 0, byMain: 0, byWorkers: 0 };
    const counts = await renderOnThreads(v, { threads: 2, stats });
    expect(stats.tiles).toBe(2);
    expect(stats.byMain).toBeGreaterThanOrEqual(1);
    expect(stats.byMain + stats.byWorkers).toBe(2);
    expect(differing(counts, renderFast(v))).toBe(0);
  }, 60_000);

  it('a worker that fails is dropped: the main thread renders its tiles, the counts are whole and right', async () => {
    // a frame of some 0.3 s on one thread; the workers fail within milliseconds of their start
    const v = { ...example('mandelbrot'), width: 640, height: 480, eps: 100, m: 2000, uMin: -0.8, uMax: -0.7, vMin: 0.05, vMax: 0.15 };
    const failing = () => new Worker("throw new Error('boom')", { eval: true });
    const stats = { tiles: 0, byMain: 0, byWorkers: 0 };
    const lost: string[] = [];
    const counts = await renderOnThreads(v, { threads: 3, makeWorker: failing, stats, onWorkerLost: (e) => lost.push(e.message) });
    expect(lost.length).toBeGreaterThanOrEqual(1);
    expect(stats.byWorkers).toBe(0);
    expect(stats.byMain).toBe(stats.tiles);
    expect(differing(counts, renderFast(v))).toBe(0);
    // without the main thread the failure is the frame's
    await expect(renderOnThreads(v, { threads: 2, makeWorker: failing, mainThread: false })).rejects.toThrow(/boom|exit code/);
  }, 60_000);

  it('a deep view (width 1e-20) on workers gives renderDeep’s counts', async () => {
    const dv: DeepView = {
      kind: 'mandelbrot',
      // M(4,1), the Misiurewicz point near −0.1011 + 0.9563i (structure at every scale; bench/deep.bench.ts)
      centerRe: '-0.10109636384562216102578544573862256546380544282625348387693117766078',
      centerIm: '0.95628651080914150077109605772997743580983333651052917003431432150052',
      width: '1e-20',
      pixelsX: 160,
      pixelsY: 100,
      eps: 2,
      m: 2000,
    };
    const ref = deepReference(dv);
    const flat = { ...example('mandelbrot'), width: dv.pixelsX, height: dv.pixelsY, m: dv.m };
    const stats = { tiles: 0, byMain: 0, byWorkers: 0 };
    const counts = await renderOnThreads(flat, { threads: 3, mainThread: false, deep: { view: dv, ref }, stats });
    expect(stats.byWorkers).toBe(stats.tiles);
    expect(stats.tiles).toBeGreaterThan(2);
    const one = renderDeep(dv, ref);
    expect(differing(counts, one)).toBe(0);
    expect(new Set(one).size).toBeGreaterThan(10); // structure, not a flat view
  }, 60_000);

  it('small views and one thread stay on the main thread, with the same counts', async () => {
    const v = { ...example('julia'), width: 40, height: 30 };
    expect(differing(await renderOnThreads(v, { threads: 2 }), renderPlain(v))).toBe(0);
    const w = { ...example('mandelbrot'), width: 200, height: 200, m: 600 };
    expect(differing(await renderOnThreads(w, { threads: 1 }), renderPlain(w))).toBe(0);
  });

  it('ICG_THREADS chooses the number of threads; otherwise every core', () => {
    expect(threadCount({ ICG_THREADS: '1' })).toBe(1);
    expect(threadCount({ ICG_THREADS: '3' })).toBe(3);
    expect(threadCount({ ICG_THREADS: 'x' })).toBeGreaterThanOrEqual(1);
    expect(threadCount({})).toBeGreaterThanOrEqual(1);
  });
});
