// In-browser part of bench/fractal-browser.ts: the same frame as bench/fractal.bench.ts, measured in
// Chromium: plain and fast kernel on the main thread, then the fast kernel on Web Workers (one per core).
import { renderPlain, renderFast, procedureIterations, type TileResult, type TileWorker } from '../src/fractal/index.ts';
import { FRACTAL_VIEW as v, timeTiledFrames } from './cases.ts';
import { log, median, pause, finish } from './browser-kit.ts';

const results: Record<string, number> = {};

async function timeSync(name: string, fn: () => unknown, runs: number, iterations: number) {
  fn();
  const t: number[] = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
    await pause();
  }
  const ms = median(t);
  results[name] = ms;
  log(`${name.padEnd(44)} ${ms.toFixed(1).padStart(8)} ms/frame  ${(iterations / ms / 1e3).toFixed(0)} M iterations/s`);
}

function webWorker(): TileWorker {
  const w = new Worker(new URL('../src/fractal/worker.ts', import.meta.url), { type: 'module' });
  return {
    post: (r) => w.postMessage(r),
    onResult: (fn) => {
      w.onmessage = (e: MessageEvent<TileResult>) => fn(e.data);
    },
    terminate: () => w.terminate(),
  };
}

const ref = renderPlain(v);
const iterations = procedureIterations(ref);
log(
  `frame ${v.width}×${v.height}, m = ${v.m}, ${(iterations / 1e6).toFixed(1)} M iterations of the procedure; ${navigator.hardwareConcurrency} cores`,
);
const buf = new Uint32Array(v.width * v.height);
await timeSync('plain procedure, main thread', () => renderPlain(v, buf), 5, iterations);
await timeSync('fast kernel, main thread', () => renderFast(v, buf), 9, iterations);
const cores = Math.max(1, navigator.hardwareConcurrency || 2);
for (const [n, tileW, tileH] of [
  [cores, undefined, undefined],
  [cores, 128, 32],
  [1, undefined, undefined],
] as const) {
  const { ms, tileW: tw, tileH: th } = await timeTiledFrames(webWorker, n, v, 15, tileW, tileH);
  results[`workers${n}_${tw}x${th}`] = ms;
  log(
    `${`fast kernel, ${n} Web Worker${n > 1 ? 's' : ''} (tiles ${tw}×${th})`.padEnd(44)} ${ms.toFixed(1).padStart(8)} ms/frame  ${(iterations / ms / 1e3).toFixed(0)} M iterations/s`,
  );
}
finish({ results });
