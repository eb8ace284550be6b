// Lab 8 past float64: deep frames by perturbation on every core (worker_threads; the reference orbit
// in BigInt included in the frame's time), with bivariate linear approximation (BLA) and without it,
// against a plain double-precision loop doing the same number of iterations on one core: the same
// Σ (k + 1) z = z² + c steps with the escape test, for a c inside the set capped at each pixel's k + 1.
// Three views: 1920×1080 at width 1e-60 around M(4,1), m = 2000, 640×360 at width 1e-100 on the
// spiral around the Misiurewicz point M(24,1) near −0.7757 + 0.1365i, m = 12 000, and 320×180 at
// 1e-300 on the same point, m = 40 000. For each: the
// share of iterations BLA jumped, the whole command a user types (`icg fractal mandelbrot --center …
// --width …`, compiled CLI: start-up, the reference, every core, the summary) with and without
// --no-bla (wall and CPU time), and a 40×30 version of the view (20×15 at 1e-300) against the
// BigInt procedure (its exact share). Then views where BLA has little to jump, with and without it.
// Target: the whole command at 1e-100 within a quarter of the plain loop.
import { Worker } from 'node:worker_threads';
import { availableParallelism, tmpdir } from 'node:os';
import { mkdtempSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { formatRate } from './harness.ts';
import { deepReference, renderDeep, deepBits, type DeepView, type DeepReference } from '../src/fractal/deep/index.ts';
import { escapeThreshold, placeTile, procedureIterations, type Tile } from '../src/fractal/index.ts';
import { exactPixel } from '../tests/unit/fractal/deep-procedure.ts';

// M(4,1), the Misiurewicz point near −0.1011 + 0.9563i (z_5 = z_4), to 130 digits
// (tests/unit/fractal/deep.test.ts): structure at every scale, counts around 500 at 1e-60.
const M41: DeepView = {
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
// M(24,1) (z_25 = z_24), the centre of the spiral near −0.77568377 + 0.13646737i, refined by Newton's
// method at 1200 bits (misiurewicz() in tests/unit/fractal/deep-procedure.ts) to 130 digits: counts
// from about 5 900 to 7 700 at 1e-100, the reference escaping after 7 745 steps.
const SPIRAL: DeepView = {
  kind: 'mandelbrot',
  centerRe:
    '-0.7756837680090537974694835039347410457282465046158003947949520014006660172228195898948831593687822550282522966890509725089429917908',
  centerIm:
    '0.1364673682946901247332744096178487651977721115924676964078001954008356659748155008754486112441786566257068230597598360099024693926',
  width: '1e-100',
  pixelsX: 640,
  pixelsY: 360,
  eps: 2,
  m: 12000,
};
// The same point to 330 digits (Newton at 1600 bits) for a view at 1e-300: counts about 18 000 to
// 22 000, m = 40 000. Smaller (320×180) and checked on 20×15 pixels: the BigInt procedure takes
// about 80 ms of CPU a pixel there (1225 bits, 18 000 steps).
const SPIRAL_300: DeepView = {
  ...SPIRAL,
  centerRe:
    '-0.775683768009053797469483503934741045728246504615800394794952001400666017222819589894883159368782255028252296689050972508942991790804637379375064948277466851397737639988597830060096399129865894739475697095406364503221246672424856704985538399732979983625775760983818477478281146623356755410282100970882005954993857674353811678733249',
  centerIm:
    '0.136467368294690124733274409617848765197772111592467696407800195400835665974815500875448611244178656625706823059759836009902469392551108149827753781145286649993814296666641015839865443932434240927700827323224648372086850408983014272362032382603194379430368984828366221324643855381738246127277999868022375912037454263877367158069353',
  width: '1e-300',
  pixelsX: 320,
  pixelsY: 180,
  m: 40000,
};
/** The size of the version checked against the BigInt procedure, per view. */
const CHECK = new Map<DeepView, [number, number]>([[SPIRAL_300, [20, 15]]]);
// Views where BLA has little or nothing to jump: the tip −2 (|Z_n| = 2 from n = 1, no step of the
// table is valid: the pixels run without a table) and a centre outside the set (the reference
// escapes after 30 steps, as the pixels do).
const EARLY: [string, DeepView][] = [
  ['tip −2, 1e-20, m = 3000', { ...M41, centerRe: '-2', centerIm: '0', width: '1e-20', m: 3000 }],
  ['outside at 0.26, 1e-20, m = 2000', { ...M41, centerRe: '0.26', centerIm: '0', width: '1e-20', m: 2000 }],
];
const RUNS = Number(process.env.DEEP_RUNS ?? 3);
const threads = Math.max(2, availableParallelism());
const root = fileURLToPath(new URL('..', import.meta.url));

/** CPU time (user + system, every thread of the process) since c, in ms. */
const cpuMs = (c: NodeJS.CpuUsage) => {
  const d = process.cpuUsage(c);
  return (d.user + d.system) / 1000;
};
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const line = (name: string, ms: number, runs: number, iterations: number) =>
  console.log(
    `${name.padEnd(60)} median ${ms.toFixed(1).padStart(9)} ms  (${runs} runs)  ${formatRate((iterations / ms) * 1000)}iterations/s`,
  );
const ratio = (name: string, r: number) => console.log(`${name.padEnd(60)} ratio  ${r.toFixed(3).padStart(9)}`);

/** The plain loop: for each pixel k + 1 steps of z = z² + c with the escape test (c inside the set: it never fires). */
function plainLoop(counts: Uint32Array, eps: number): number {
  const T = escapeThreshold(eps);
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

const TSX_API = import.meta.resolve('tsx/esm/api');
function startWorker(): Worker {
  const url = new URL('./deep-worker.ts', import.meta.url).href;
  const boot = `import { register } from ${JSON.stringify(TSX_API)}; register(); await import(${JSON.stringify(url)});`;
  return new Worker(new URL('data:text/javascript,' + encodeURIComponent(boot)));
}

interface Frame {
  ms: number;
  cpu: number;
  counts: Uint32Array;
  refMs: number;
  skipped: number;
}

/** One whole frame: the reference orbit, then bands of rows handed out to the workers as they finish. */
function frame(workers: Worker[], view: DeepView): Promise<Frame> {
  return new Promise((resolve) => {
    const t = performance.now(),
      c = process.cpuUsage();
    const ref: DeepReference = deepReference(view);
    const refMs = performance.now() - t;
    const { pixelsX: W, pixelsY: H } = view;
    const tiles: Tile[] = [];
    for (let y = 0; y < H; y += 24) tiles.push({ x: 0, y, w: W, h: Math.min(24, H - y) });
    const counts = new Uint32Array(W * H);
    let next = 0,
      left = tiles.length,
      skipped = 0;
    const send = (w: Worker) => {
      if (next < tiles.length) w.postMessage({ id: next, view, ref: null, tile: tiles[next++] });
    };
    for (const w of workers) {
      w.removeAllListeners('message');
      w.on('message', (res: { tile: Tile; counts: Uint32Array; skipped: number }) => {
        placeTile(counts, W, H, res.tile, res.counts);
        skipped += res.skipped;
        if (--left === 0) resolve({ ms: performance.now() - t, cpu: cpuMs(c), counts, refMs, skipped });
        else send(w);
      });
      w.postMessage({ ref });
      send(w);
      send(w); // two in flight per worker: the next tile is there when one ends
    }
  });
}

/** Median wall and CPU time of RUNS frames (after a warm-up one), each checked against `want`. */
async function frames(
  workers: Worker[],
  view: DeepView,
  want: Uint32Array,
): Promise<{ ms: number; cpu: number; refMs: number; skipped: number }> {
  await frame(workers, view);
  const fs: Frame[] = [];
  for (let i = 0; i < RUNS; i++) {
    const f = await frame(workers, view);
    for (let p = 0; p < f.counts.length; p++) if (f.counts[p] !== want[p]) throw new Error(`the threaded frame differs at ${p}`);
    fs.push(f);
  }
  return {
    ms: median(fs.map((f) => f.ms)),
    cpu: median(fs.map((f) => f.cpu)),
    refMs: median(fs.map((f) => f.refMs)),
    skipped: fs[0].skipped,
  };
}

/** The whole command, compiled CLI, RUNS times: median wall time and CPU time of the child (user + system, bash's time). */
function command(view: DeepView, extra: string[]): { ms: number; cpu: number } {
  const args = ['bench/deep-cli.mjs', cliDir, 'fractal', 'mandelbrot', '--center', `${view.centerRe},${view.centerIm}`];
  args.push('--width', view.width);
  args.push('--size', `${view.pixelsX}x${view.pixelsY}`, '--max', String(view.m), '--eps', String(view.eps), ...extra);
  const ts: number[] = [],
    cs: number[] = [];
  const timed = 'TIMEFORMAT="cpu %3U %3S"; time "$0" "$@"';
  for (let i = 0; i < RUNS; i++) {
    const t = performance.now();
    const r = spawnSync('/bin/bash', ['-c', timed, process.execPath, ...args], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 26 });
    ts.push(performance.now() - t);
    if (r.status !== 0 || !/perturbation from a reference orbit/.test(r.stdout)) throw new Error(`icg fractal failed: ${r.stderr}`);
    const cpu = /cpu ([\d.]+) ([\d.]+)\s*$/.exec(r.stderr);
    cs.push(cpu ? (Number(cpu[1]) + Number(cpu[2])) * 1000 : NaN);
  }
  return { ms: median(ts), cpu: median(cs) };
}

/**
 * A small version of the view (40×30 unless CHECK says): the share of counts equal to the BigInt
 * procedure's, BLA on and off, the largest difference, and the procedure's CPU time.
 */
function exactShares(view: DeepView): { size: string; ms: number; on: [number, number]; off: [number, number] } {
  const [w, h] = CHECK.get(view) ?? [40, 30];
  const v = { ...view, pixelsX: w, pixelsY: h };
  const bits = deepBits(v) + 64;
  const c = process.cpuUsage();
  const want = Array.from({ length: w * h }, (_, i) => exactPixel(v, i % w, h - 1 - Math.floor(i / w), bits));
  const ms = cpuMs(c);
  const share = (got: Uint32Array): [number, number] => {
    let same = 0,
      worst = 0;
    for (let i = 0; i < got.length; i++) {
      if (want[i] === got[i]) same++;
      worst = Math.max(worst, Math.abs(want[i] - got[i]));
    }
    return [same / got.length, worst];
  };
  return { size: `${w}×${h}`, ms, on: share(renderDeep(v)), off: share(renderDeep({ ...v, bla: false })) };
}

/** Frame CPU time on one thread (reference included), BLA on and off interleaved, medians of RUNS after a warm-up. */
function earlyViews(): void {
  console.log('\nviews where BLA has little to jump (1920×1080, one thread, CPU time, reference included)');
  for (const [name, view] of EARLY) {
    const on: number[] = [],
      off: number[] = [];
    let jumped = 0,
      iterations = 0;
    for (let r = 0; r <= RUNS; r++)
      for (const bla of [true, false]) {
        const stats = { skipped: 0 },
          c = process.cpuUsage();
        const counts = renderDeep({ ...view, bla }, undefined, undefined, stats);
        const ms = cpuMs(c);
        if (r > 0) (bla ? on : off).push(ms);
        if (bla) [jumped, iterations] = [stats.skipped, procedureIterations(counts)];
      }
    const share = ((jumped / iterations) * 100).toFixed(1);
    console.log(
      `${('  ' + name).padEnd(60)} with BLA ${median(on).toFixed(0)} ms, without ${median(off).toFixed(0)} ms, ${share} % jumped`,
    );
    ratio(`  ${name}: with BLA / without, CPU`, median(on) / median(off));
  }
}

// the CLI built for this run alone (bench/deep-cli.mjs runs it)
const cliDir = mkdtempSync(join(tmpdir(), 'icg-deep-bench-'));
const built = spawnSync(process.execPath, ['scripts/build-cli.js', '--out', cliDir], { cwd: root, encoding: 'utf8' });
if (built.status !== 0) throw new Error(`build-cli failed: ${built.stderr}`);
const workers = Array.from({ length: threads }, startWorker);
for (const view of [M41, SPIRAL, SPIRAL_300]) {
  const counts = renderDeep(view);
  const iterations = procedureIterations(counts);
  console.log(
    `\ndeep frame ${view.pixelsX}×${view.pixelsY}, width ${view.width}, m = ${view.m}, eps = ${view.eps}: ${formatRate(iterations)}iterations (Σ (k + 1)), reference at ${deepBits(view)} bits`,
  );
  plainLoop(counts, view.eps); // warm-up
  const plain: number[] = [],
    plainCpu: number[] = [];
  for (let i = 0; i < RUNS; i++) {
    const t = performance.now(),
      c = process.cpuUsage();
    if (plainLoop(counts, view.eps) !== iterations) throw new Error('the plain loop did not do the same iterations');
    plain.push(performance.now() - t);
    plainCpu.push(cpuMs(c));
  }
  const plainMs = median(plain),
    plainCpuMs = median(plainCpu);
  line('plain double loop, same iterations, 1 thread', plainMs, RUNS, iterations);
  const on = await frames(workers, view, counts);
  // step by step the counts can differ where a pixel is chaotic (its orbit passes so near 0 that
  // doubles lose it, with or without jumps): counted here, and both against BigInt below
  const offCounts = renderDeep({ ...view, bla: false });
  let differ = 0;
  for (let p = 0; p < counts.length; p++) if (offCounts[p] !== counts[p]) differ++;
  const off = await frames(workers, { ...view, bla: false }, offCounts);
  line(`perturbation + BLA, ${threads} worker_threads (reference included)`, on.ms, RUNS, iterations);
  line(`perturbation without BLA, ${threads} worker_threads`, off.ms, RUNS, iterations);
  console.log(`${'  of which the reference orbit (BigInt, main thread)'.padEnd(60)} median ${on.refMs.toFixed(1).padStart(9)} ms`);
  console.log(`${'  share of the iterations jumped by BLA'.padEnd(60)}        ${((on.skipped / iterations) * 100).toFixed(1)} %`);
  console.log(`${'  pixels whose count differs with BLA and without'.padEnd(60)}        ${differ} of ${counts.length}`);
  // On a shared machine wall times wait for a core; CPU time does not: the frame's CPU time over
  // `threads` cores against the plain loop's on one is the ratio an idle machine would show.
  console.log(
    `${'CPU time: plain loop / frame with BLA / without (all threads)'.padEnd(60)}        ${plainCpuMs.toFixed(0)} / ${on.cpu.toFixed(0)} / ${off.cpu.toFixed(0)} ms`,
  );
  ratio(`frame with BLA, CPU / ${threads} cores ÷ plain loop CPU`, on.cpu / threads / plainCpuMs);
  ratio(`frame without BLA, CPU / ${threads} cores ÷ plain loop CPU`, off.cpu / threads / plainCpuMs);
  ratio('frame with BLA / without, CPU', on.cpu / off.cpu);
  const cmd = command(view, []),
    cmdOff = command(view, ['--no-bla']);
  line(`icg fractal … --width ${view.width} (whole command)`, cmd.ms, RUNS, iterations);
  line(`icg fractal … --width ${view.width} --no-bla (whole command)`, cmdOff.ms, RUNS, iterations);
  ratio('whole command / plain loop, wall time (target at 1e-100 ≤ 0.25)', cmd.ms / plainMs);
  ratio('whole command --no-bla / plain loop, wall time', cmdOff.ms / plainMs);
  console.log(`${'CPU time: whole command with BLA / without'.padEnd(60)}        ${cmd.cpu.toFixed(0)} / ${cmdOff.cpu.toFixed(0)} ms`);
  ratio(`whole command, CPU / ${threads} cores ÷ plain loop CPU`, cmd.cpu / threads / plainCpuMs);
  ratio(`whole command --no-bla, CPU / ${threads} cores ÷ plain loop CPU`, cmdOff.cpu / threads / plainCpuMs);
  const ex = exactShares(view);
  for (const [name, [share, worst]] of [
    ['BLA', ex.on],
    ['no BLA', ex.off],
  ] as const)
    console.log(
      `${`${ex.size} version against the BigInt procedure, ${name}`.padEnd(60)}        ${(share * 100).toFixed(2)} % exact, worst ${worst}`,
    );
  console.log(`${`  the BigInt procedure on the ${ex.size} version, CPU`.padEnd(60)} ${ex.ms.toFixed(0).padStart(16)} ms`);
}
earlyViews();
for (const w of workers) void w.terminate();
rmSync(cliDir, { recursive: true, force: true });
