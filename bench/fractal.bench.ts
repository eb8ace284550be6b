// Lab 8: 1920×1080, m = 256 over u ∈ (−2.5, 1), v ∈ (−1, 1): the plain procedure, the fast kernel on
// one thread and the fast kernel in tiles on every core (worker_threads, the browser path's scheduler).
// Iterations are the procedure's, Σ (k + 1) over the frame: the same work for every variant.
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { bench, formatRate } from './harness.ts';
import { renderPlain, renderFast, procedureIterations, type TileWorker, type TileResult } from '../src/fractal/index.ts';
import { FRACTAL_VIEW as v, timeTiledFrames } from './cases.ts';

const out = new Uint32Array(v.width * v.height);
const reference = renderPlain(v);
const iterations = procedureIterations(reference);
console.log(`frame ${v.width}×${v.height}, m = ${v.m}: ${formatRate(iterations)}iterations of the procedure per frame`);

bench('plain procedure (escapeCount per pixel, 1 thread)', () => renderPlain(v, out), {
  units: iterations,
  unitName: 'iterations',
  minMs: 2000,
});
bench('fast kernel, 1 thread', () => renderFast(v, out), { units: iterations, unitName: 'iterations', minMs: 2000 });
for (let i = 0; i < out.length; i++) if (out[i] !== reference[i]) throw new Error(`fast kernel differs at ${i}`);

// CPU time per frame (user + system of this process, no workers alive): what the kernels cost when
// the machine is shared with other work and wall-clock medians are inflated by waiting for a core.
for (const [name, fn] of [
  ['plain procedure', () => renderPlain(v, out)],
  ['fast kernel', () => renderFast(v, out)],
] as const) {
  const runs = 5;
  const c0 = process.cpuUsage();
  for (let i = 0; i < runs; i++) fn();
  const c = process.cpuUsage(c0);
  console.log(`${(name + ', CPU time per frame').padEnd(56)}        ${((c.user + c.system) / 1000 / runs).toFixed(1).padStart(9)} ms`);
}

// --- all cores: TileScheduler over worker_threads ---------------------------------------------
const TSX_API = import.meta.resolve('tsx/esm/api');
function threadWorker(): TileWorker {
  // the worker is TypeScript: a tiny ES module bootstrap registers tsx in the thread, then imports it
  const url = new URL('./fractal-worker.ts', import.meta.url).href;
  const boot = `import { register } from ${JSON.stringify(TSX_API)}; register(); await import(${JSON.stringify(url)});`;
  const w = new Worker(new URL('data:text/javascript,' + encodeURIComponent(boot)));
  return {
    post: (req) => w.postMessage(req),
    onResult: (fn) => w.on('message', (r: TileResult) => fn(r)),
    terminate: () => void w.terminate(),
  };
}

async function benchWorkers(threads: number, runs = 15, tileW?: number, tileH?: number): Promise<number> {
  const { ms, tileW: tw, tileH: th } = await timeTiledFrames(threadWorker, threads, v, runs, tileW, tileH);
  console.log(
    `${`fast kernel, ${threads} worker_threads (tiles ${tw}×${th})`.padEnd(56)} median ${ms.toFixed(3).padStart(9)} ms  (${runs} runs)  ${formatRate((iterations / ms) * 1000)} iterations/s`,
  );
  return ms;
}

const cores = availableParallelism();
await benchWorkers(cores);
await benchWorkers(cores, 15, 128, 32); // bands: no mirrored rows inside a tile
if (cores !== 2) await benchWorkers(2);
