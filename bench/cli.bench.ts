// Speed where users feel it: the CLI as a user runs it, a new process each time.
// 1. `icg fractal mandelbrot --eps 2 --max 1000 --size 1920x1080`, the whole command (start-up,
//    every core, the summary printed) against a plain single-threaded loop (renderPlain, in this
//    process) over the same view. Target: under a fifth.
// 2. Start-up: `icg vectors` and `icg --help` (compiled, dist-cli/) against bare `node -e 0`, and
//    the tsx fallback for comparison. Target: under twice `node -e 0`.
// Medians of wall-clock times, runs interleaved; and the CPU time of the children (user + system,
// from /proc/self/stat), which a busy shared machine inflates less than the wall clock.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, statSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';
import { renderPlain, example, type FractalView } from '../src/fractal/index.ts';

const here = join(dirname(fileURLToPath(import.meta.url)), '..');
// A snapshot of the project (src, bin, scripts, package.json; node_modules linked), built there: edits
// in the working tree while this runs (it takes minutes) cannot make the build stale, which would
// send bin/icg.js to tsx. The same bin/icg.js and build script as the tree's.
const root = mkdtempSync(join(tmpdir(), 'icg-bench-cli-'));
for (const d of ['src', 'bin', 'scripts']) cpSync(join(here, d), join(root, d), { recursive: true });
cpSync(join(here, 'package.json'), join(root, 'package.json'));
symlinkSync(join(here, 'node_modules'), join(root, 'node_modules'));
process.on('exit', () => rmSync(root, { recursive: true, force: true }));
const icg = join(root, 'bin/icg.js');

/** CPU time of the waited-for children of this process so far, in ms (cutime + cstime). */
function childCpuMs(): number {
  try {
    const stat = readFileSync('/proc/self/stat', 'utf8');
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' '); // fields from the 3rd on
    return ((Number(fields[13]) + Number(fields[14])) / 100) * 1000; // USER_HZ = 100 on Linux
  } catch {
    return NaN;
  }
}

interface Run {
  wall: number[];
  cpu: number[];
}
function run(cmd: string, args: string[], env: NodeJS.ProcessEnv = process.env): { ms: number; cpuMs: number } {
  const c0 = childCpuMs(),
    t0 = performance.now();
  const r = spawnSync(cmd, args, { cwd: root, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const ms = performance.now() - t0;
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed: ${r.stderr}`);
  return { ms, cpuMs: childCpuMs() - c0 };
}
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / xs.length;

/** Runs each case `runs` times, interleaved (so a burst of load hits all of them alike). */
function interleaved(cases: [string, () => { ms: number; cpuMs: number }][], runs: number): Map<string, Run> {
  const res = new Map<string, Run>(cases.map(([name]) => [name, { wall: [], cpu: [] }]));
  for (const [, fn] of cases) fn(); // warm the file cache
  for (let i = 0; i < runs; i++)
    for (const [name, fn] of cases) {
      const { ms, cpuMs } = fn();
      res.get(name)!.wall.push(ms);
      res.get(name)!.cpu.push(cpuMs);
    }
  return res;
}
function line(name: string, r: Run): string {
  return `${name.padEnd(56)} median ${median(r.wall).toFixed(1).padStart(9)} ms  (${r.wall.length} runs)  CPU ${mean(r.cpu).toFixed(1)} ms a run`;
}

/** Builds the compiled CLI in the snapshot, so that bin/icg.js runs it rather than tsx. */
function buildCli(): void {
  const built = spawnSync(process.execPath, [join(root, 'scripts/build-cli.js')], { cwd: root, encoding: 'utf8' });
  console.log(built.status === 0 ? built.stdout.trim() : `build-cli failed (the fallback is measured): ${built.stderr.trim()}`);
}
/** Whether the build is still current (bin/icg.js's test): an edit meanwhile means tsx ran. */
function buildCurrent(): boolean {
  try {
    const m = JSON.parse(readFileSync(join(root, 'dist-cli/inputs.json'), 'utf8')) as { inputs: Record<string, [number, number]> };
    return Object.entries(m.inputs).every(([p, [size, mtime]]) => {
      const s = statSync(join(root, p), { throwIfNoEntry: false });
      return !!s && s.size === size && s.mtimeMs === mtime;
    });
  } catch {
    return false;
  }
}
const staleNote = () => (buildCurrent() ? '' : '  (NOTE: the build is not current: these ran through tsx)');

// --- 1. icg fractal at eps = 2, m = 1000, 1920×1080 -----------------------------------------
{
  buildCli();
  const v: FractalView = { ...example('mandelbrot'), eps: 2, m: 1000, width: 1920, height: 1080 };
  const args = [icg, 'fractal', 'mandelbrot', '--eps', '2', '--max', '1000', '--size', '1920x1080'];
  const out = new Uint32Array(v.width * v.height);
  renderPlain(v, out); // warm-up
  const plain: Run = { wall: [], cpu: [] };
  const cmd: Run = { wall: [], cpu: [] };
  const one: Run = { wall: [], cpu: [] };
  const runs = 5;
  for (let i = 0; i < runs; i++) {
    const c0 = process.cpuUsage(),
      t0 = performance.now();
    renderPlain(v, out);
    plain.wall.push(performance.now() - t0);
    const c = process.cpuUsage(c0);
    plain.cpu.push((c.user + c.system) / 1000);
    for (const [r, env] of [
      [cmd, process.env],
      [one, { ...process.env, ICG_THREADS: '1' }],
    ] as const) {
      const { ms, cpuMs } = run(process.execPath, args, env);
      r.wall.push(ms);
      r.cpu.push(cpuMs);
    }
  }
  console.log('icg fractal eps 2 m 1000 1920x1080: whole command vs plain loop');
  console.log(line('plain loop (renderPlain, 1 thread, in process)', plain));
  console.log(line('icg fractal mandelbrot --eps 2 --max 1000 --size 1920x1080', cmd));
  console.log(line('  the same with ICG_THREADS=1', one));
  const ratio = median(cmd.wall) / median(plain.wall);
  console.log(
    `whole command / plain loop: ${ratio.toFixed(3)} (1/${(1 / ratio).toFixed(1)}; target < 0.2); one thread: ${(median(one.wall) / median(plain.wall)).toFixed(3)}${staleNote()}`,
  );
}

// --- 2. start-up --------------------------------------------------------------------------------
{
  const tsxBoot = `import { register } from 'tsx/esm/api'; register(); const { main } = await import('./src/cli/main.ts'); process.exitCode = await main(['vectors']);`;
  const r = interleaved(
    [
      ['node -e 0', () => run(process.execPath, ['-e', '0'])],
      ['icg vectors (bin/icg.js, compiled)', () => run(process.execPath, [icg, 'vectors'])],
      ['icg --help (bin/icg.js, compiled)', () => run(process.execPath, [icg, '--help'])],
      ['icg vectors through tsx (the fallback)', () => run(process.execPath, ['--input-type=module', '-e', tsxBoot])],
    ],
    20,
  );
  console.log(`\nCLI start-up: a trivial command vs bare node${staleNote()}`);
  for (const [name, x] of r) console.log(line(name, x));
  const base = median(r.get('node -e 0')!.wall),
    baseCpu = mean(r.get('node -e 0')!.cpu);
  for (const [name, x] of r)
    if (name !== 'node -e 0')
      console.log(
        `${name} / node -e 0: ${(median(x.wall) / base).toFixed(2)} wall, ${(mean(x.cpu) / baseCpu).toFixed(2)} CPU${name.includes('compiled') ? ' (target < 2)' : ''}`,
      );
}
