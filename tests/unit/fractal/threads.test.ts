// Issue 14: `icg fractal` renders on worker_threads (src/cli/fractal-workers.ts); the counts must be
// the one-thread render's, pixel for pixel, whatever the number of threads and the set.
import { describe, it, expect } from 'vitest';
import { renderOnThreads, threadCount, THREADS_MIN_WORK } from '../../../src/cli/fractal-workers.ts';
import { renderFast, renderPlain, example, type FractalView } from '../../../src/fractal/index.ts';

function differing(a: Uint32Array, b: Uint32Array): number {
  let d = a.length === b.length ? 0 : Math.max(a.length, b.length);
  for (let i = 0; i < Math.min(a.length, b.length); i++) if (a[i] !== b[i]) d++;
  return d;
}

describe('icg fractal on several threads', () => {
  it('gives the one-thread counts: Mandelbrot (strips, mirrored rows) and Julia (bands), 2 and 3 threads', async () => {
    const views: FractalView[] = [
      { ...example('mandelbrot'), width: 333, height: 250, eps: 2, m: 400, uMin: -2.2, uMax: 0.7, vMin: -1.1, vMax: 1.1 },
      { ...example('mandelbrot'), width: 301, height: 207, eps: 100, m: 400, uMin: -0.8, uMax: -0.7, vMin: 0.05, vMax: 0.15 },
      { ...example('julia'), width: 257, height: 199, m: 500 },
    ];
    // (each call starts its workers: in TypeScript, through tsx, that takes a while; three calls)
    for (const [v, threads] of [
      [views[0], 2],
      [views[1], 3],
      [views[2], 2],
    ] as const) {
      expect(v.width * v.height * v.m).toBeGreaterThanOrEqual(THREADS_MIN_WORK); // really on workers
      const counts = await renderOnThreads(v, threads);
      expect(differing(counts, renderFast(v)), `${v.kind} on ${threads} threads`).toBe(0);
      if (v.kind === 'julia') expect(differing(counts, renderPlain(v))).toBe(0); // and the procedure itself
    }
  }, 60_000);

  it('small views and one thread stay on the main thread, with the same counts', async () => {
    const v = { ...example('julia'), width: 40, height: 30 };
    expect(differing(await renderOnThreads(v, 2), renderPlain(v))).toBe(0);
    const w = { ...example('mandelbrot'), width: 200, height: 200, m: 600 };
    expect(differing(await renderOnThreads(w, 1), renderPlain(w))).toBe(0);
  });

  it('ICG_THREADS chooses the number of threads; otherwise every core', () => {
    expect(threadCount({ ICG_THREADS: '1' })).toBe(1);
    expect(threadCount({ ICG_THREADS: '3' })).toBe(3);
    expect(threadCount({ ICG_THREADS: 'x' })).toBeGreaterThanOrEqual(1);
    expect(threadCount({})).toBeGreaterThanOrEqual(1);
  });
});
