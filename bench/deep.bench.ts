// Lab 8 past float64 (issue 14): a 1920×1080 frame at width 1e-60, m = 2000, by perturbation on
// every core (worker_threads; the reference orbit in BigInt included in the frame's time), against
// a plain double-precision loop doing the same number of iterations on one core: the same Σ (k + 1)
// z = z² + c steps with the escape test, for a c inside the set capped at each pixel's k + 1.
// Target: the deep frame costs no more than about twice the plain loop. Then the same frame as the
// whole command a user types, `icg fractal mandelbrot --center … --width 1e-60 …` (compiled CLI: start-up,
// the reference, every core through src/cli/fractal-workers.ts, the summary), against the same loop.
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { formatRate } from './harness.ts';
import { deepReference, renderDeep, deepBits, type DeepView, type DeepReference } from '../src/fractal/deep/index.ts';
import { escapeThreshold, placeTile, procedureIterations, type Tile } from '../src/fractal/index.ts';

// M(4,1), the Misiurewicz point near −0.1011 + 0.9563i (z_5 = z_4), to 130 digits
// (tests/unit/fractal/deep.test.ts): structure at every scale, counts around 500 at 1e-60.
const VIEW: DeepView = {
  kind: 'mandelbrot',
  centerRe:
    '-0.1010963638456221610257854457386225654638054428262534838769311776607808407404705842748212198105167790334045319085567411939715461443',
  centerIm:
    '0.9562865108091415007710960577299774358098333365105291700343143215005246590657167325269784107873398072043444724926469284366752406567',
  width: '1e-60',
  pixelsX: 1920,
  pixelsY: 1080,
  eps: 2,
  m: 2000,
};
const RUNS = Number(process.env.DEEP_RUNS ?? 3);

/** CPU time (user + system, every thread of the process) since c, in ms. */
const cpuMs = (c: NodeJS.CpuUsage) => {
  const d = process.cpuUsage(c);
  return (d.user + d.system) / 1000;
};
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const line = (name: string, ms: number, runs: number, iterations: number) =>
  console.log(
    `${name.padEnd(56)} median ${ms.toFixed(1).padStart(9)} ms  (${runs} runs)  ${formatRate((iterations / ms) * 1000)}iterations/s`,
  );

// --- the counts once, and the plain loop doing as many iterations ---------------------------
const t0 = performance.now();
const reference = renderDeep(VIEW);
const oneCoreMs = performance.now() - t0;
const iterations = procedureIterations(reference);
console.log(
  `deep frame ${VIEW.pixelsX}×${VIEW.pixelsY}, width ${VIEW.width}, m = ${VIEW.m}, eps = ${VIEW.eps}: ${formatRate(iterations)}iterations (Σ (k + 1)), reference at ${deepBits(VIEW)} bits`,
);

/** The plain loop: for each pixel k + 1 steps of z = z² + c with the escape test (c inside the set: it never fires). */
function plainLoop(counts: Uint32Array): number {
  const T = escapeThreshold(VIEW.eps);
  const cr = -0.1,
    ci = 0.1;
  let sink = 0;
  for (let p = 0; p < counts.length; p++) {
    const n = counts[p] + 1;
    let zr = 0,
      zi = 0,
      zr2 = 0,
      zi2 = 0,
      k = 0;
    for (; k < n; k++) {
      zi = 2 * zr * zi + ci;
      zr = zr2 - zi2 + cr;
      zr2 = zr * zr;
      zi2 = zi * zi;
      if (!(zr2 + zi2 < T)) break;
    }
    sink += k;
  }
  return sink;
}
plainLoop(reference); // warm-up
const plainTimes: number[] = [],
  plainCpu: number[] = [];
for (let i = 0; i < RUNS; i++) {
  const t = performance.now(),
    c = process.cpuUsage();
  if (plainLoop(reference) !== iterations) throw new Error('the plain loop did not do the same iterations');
  plainTimes.push(performance.now() - t);
  plainCpu.push(cpuMs(c));
}
const plainMs = median(plainTimes);
line('plain double loop, same iterations, 1 thread', plainMs, RUNS, iterations);

// --- perturbation on every core ---------------------------------------------------------------
const TSX_API = import.meta.resolve('tsx/esm/api');
function startWorker(): Worker {
  const url = new URL('./deep-worker.ts', import.meta.url).href;
  const boot = `import { register } from ${JSON.stringify(TSX_API)}; register(); await import(${JSON.stringify(url)});`;
  return new Worker(new URL('data:text/javascript,' + encodeURIComponent(boot)));
}

/** One whole frame: the reference orbit, then bands of rows handed out to the workers as they finish. */
function frame(workers: Worker[]): Promise<{ ms: number; counts: Uint32Array; refMs: number }> {
  return new Promise((resolve) => {
    const t = performance.now();
    const ref: DeepReference = deepReference(VIEW);
    const refMs = performance.now() - t;
    const { pixelsX: W, pixelsY: H } = VIEW;
    const tiles: Tile[] = [];
    for (let y = 0; y < H; y += 24) tiles.push({ x: 0, y, w: W, h: Math.min(24, H - y) });
    const counts = new Uint32Array(W * H);
    let next = 0,
      left = tiles.length;
    const send = (w: Worker) => {
      if (next < tiles.length) w.postMessage({ id: next, view: VIEW, ref: null, tile: tiles[next++] });
    };
    for (const w of workers) {
      w.removeAllListeners('message');
      w.on('message', (res: { tile: Tile; counts: Uint32Array }) => {
        placeTile(counts, W, H, res.tile, res.counts);
        if (--left === 0) resolve({ ms: performance.now() - t, counts, refMs });
        else send(w);
      });
      w.postMessage({ ref });
      send(w);
      send(w); // two in flight per worker: the next tile is there when one ends
    }
  });
}

const threads = Math.max(2, availableParallelism());
const workers = Array.from({ length: threads }, startWorker);
await frame(workers); // warm-up: worker start and JIT
const times: number[] = [],
  refTimes: number[] = [],
  deepCpu: number[] = [];
for (let i = 0; i < RUNS; i++) {
  const c = process.cpuUsage();
  const f = await frame(workers);
  deepCpu.push(cpuMs(c));
  for (let p = 0; p < f.counts.length; p++) if (f.counts[p] !== reference[p]) throw new Error(`the threaded frame differs at ${p}`);
  times.push(f.ms);
  refTimes.push(f.refMs);
}
for (const w of workers) void w.terminate();
const deepMs = median(times);
line('perturbation, 1 thread (first frame, reference included)', oneCoreMs, 1, iterations);
line(`perturbation, ${threads} worker_threads (reference included)`, deepMs, RUNS, iterations);
console.log(`${'  of which the reference orbit (BigInt, main thread)'.padEnd(56)} median ${median(refTimes).toFixed(1).padStart(9)} ms`);
console.log(`${'deep frame / plain loop, wall time (target ≤ ~2)'.padEnd(56)} ratio  ${(deepMs / plainMs).toFixed(2).padStart(9)}`);
// On a shared machine wall times wait for a core; CPU time does not: the frame's CPU time over
// `threads` cores against the plain loop's on one is the ratio an idle machine would show.
const plainCpuMs = median(plainCpu),
  deepCpuMs = median(deepCpu);
console.log(
  `${'CPU time: plain loop / deep frame (all threads)'.padEnd(56)}        ${plainCpuMs.toFixed(1)} ms / ${deepCpuMs.toFixed(1)} ms`,
);
console.log(
  `${`deep frame CPU / ${threads} cores ÷ plain loop CPU (target ≤ ~2)`.padEnd(56)} ratio  ${(deepCpuMs / threads / plainCpuMs).toFixed(2).padStart(9)}`,
);

// --- the whole command ------------------------------------------------------------------------
const root = fileURLToPath(new URL('..', import.meta.url));
const built = spawnSync(process.execPath, ['scripts/build-cli.js'], { cwd: root, encoding: 'utf8' });
if (built.status !== 0) throw new Error(`build-cli failed: ${built.stderr}`);
const args = [
  'bin/icg.js',
  'fractal',
  'mandelbrot',
  '--center',
  `${VIEW.centerRe},${VIEW.centerIm}`,
  '--width',
  VIEW.width,
  '--size',
  `${VIEW.pixelsX}x${VIEW.pixelsY}`,
  '--max',
  String(VIEW.m),
  '--eps',
  String(VIEW.eps),
];
const cmdTimes: number[] = [];
for (let i = 0; i < RUNS; i++) {
  const t = performance.now();
  const r = spawnSync(process.execPath, args, { cwd: root, encoding: 'utf8' });
  cmdTimes.push(performance.now() - t);
  if (r.status !== 0 || !/perturbation from a reference orbit/.test(r.stdout)) throw new Error(`icg fractal failed: ${r.stderr}`);
}
const cmdMs = median(cmdTimes);
line('icg fractal mandelbrot --center … --width 1e-60 (whole command)', cmdMs, RUNS, iterations);
console.log(`${'whole command / plain loop, wall time (target ≤ ~2)'.padEnd(56)} ratio  ${(cmdMs / plainMs).toFixed(2).padStart(9)}`);
