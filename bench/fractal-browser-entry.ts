// In-browser part of bench/fractal-browser.ts: the same frame as bench/fractal.bench.ts, measured in
// Chromium: plain and fast kernel on the main thread, then the fast kernel on Web Workers (one per core).
import {
  renderPlain,
  renderFast,
  procedureIterations,
  TileScheduler,
  defaultTileShape,
  type FractalView,
  type TileResult,
  type TileWorker,
} from '../src/fractal/index.ts';

const v: FractalView = {
  kind: 'mandelbrot',
  eps: 100,
  m: 256,
  uMin: -2.5,
  uMax: 1,
  vMin: -1,
  vMax: 1,
  width: 1920,
  height: 1080,
  cRe: 0,
  cIm: 0,
};
const out = document.getElementById('out')!;
const lines: string[] = [];
const results: Record<string, number> = {};
const log = (s: string) => {
  lines.push(s);
  out.textContent = lines.join('\n');
};
const median = (t: number[]) => t.sort((a, b) => a - b)[Math.floor(t.length / 2)];
const pause = () => new Promise((r) => setTimeout(r, 0));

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

async function main() {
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
    const s = new TileScheduler(webWorker, n);
    const frame = () =>
      new Promise<number>((resolve) => {
        const t0 = performance.now();
        s.render(v, { coarseStep: 1, tileW, tileH, onTile: () => {}, onDone: () => resolve(performance.now() - t0) });
      });
    for (let i = 0; i < 4; i++) await frame();
    const t: number[] = [];
    for (let i = 0; i < 15; i++) t.push(await frame());
    const ms = median(t);
    const [tw, th] = defaultTileShape(v, tileW, tileH);
    results[`workers${n}_${tw}x${th}`] = ms;
    log(
      `${`fast kernel, ${n} Web Worker${n > 1 ? 's' : ''} (tiles ${tw}×${th})`.padEnd(44)} ${ms.toFixed(1).padStart(8)} ms/frame  ${(iterations / ms / 1e3).toFixed(0)} M iterations/s`,
    );
    s.dispose();
  }
  (window as unknown as { __bench: unknown }).__bench = { lines, results };
}
main().catch((e) => ((window as unknown as { __bench: unknown }).__bench = { error: String(e) }));
