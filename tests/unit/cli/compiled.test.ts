// The compiled CLI (scripts/build-cli.js → dist-cli/, run by bin/icg.js while current).
// Built here into a temporary folder (ICG_DIST_CLI), so the tree's own build is left alone.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { renderFast, example } from '../../../src/fractal/index.ts';

// A copy of the project (src, bin, scripts, package.json; node_modules linked), so that edits in the
// working tree while the test runs cannot make its build stale.
let proj = '',
  dir = '';
const icg = (args: string[], env: Record<string, string> = {}, cwd = proj): SpawnSyncReturns<string> =>
  spawnSync(process.execPath, [join(cwd, 'bin/icg.js'), ...args], {
    cwd,
    encoding: 'utf8',
    env: { ...process.env, ...env },
    timeout: 60_000,
  });
const viaTs = (args: string[]) => icg(args, {}, tsProj);
let tsProj = '';

beforeAll(() => {
  proj = mkdtempSync(join(tmpdir(), 'icg-compiled-'));
  for (const d of ['src', 'bin', 'scripts']) cpSync(d, join(proj, d), { recursive: true });
  cpSync('package.json', join(proj, 'package.json'));
  symlinkSync(resolve('node_modules'), join(proj, 'node_modules'));
  // the same copy without a build: bin/icg.js runs the TypeScript through tsx there
  tsProj = mkdtempSync(join(tmpdir(), 'icg-ts-'));
  for (const d of ['src', 'bin']) cpSync(join(proj, d), join(tsProj, d), { recursive: true });
  cpSync('package.json', join(tsProj, 'package.json'));
  symlinkSync(resolve('node_modules'), join(tsProj, 'node_modules'));
  dir = join(proj, 'dist-cli');
  const r = spawnSync(process.execPath, ['scripts/build-cli.js'], { cwd: proj, encoding: 'utf8', timeout: 60_000 });
  expect(r.status, r.stderr).toBe(0);
  // mark the bundle, so the output tells which CLI ran (the code cache is then rejected and remade)
  const bundle = join(dir, 'icg.cjs');
  writeFileSync(bundle, readFileSync(bundle, 'utf8').replace('usage: icg <command>', 'usage: icg-built <command>'));
}, 70_000);
const builtRuns = () => expect(icg(['--help']).stdout).toMatch(/^usage: icg-built <command>/);
afterAll(() => {
  for (const d of [proj, tsProj]) if (d) rmSync(d, { recursive: true, force: true });
});

describe('the compiled CLI', () => {
  it('has the bundle, its code cache, the fractal worker and the list of inputs; fast-check and bunny stay outside', () => {
    for (const f of ['icg.cjs', 'icg.cache', 'fractal-worker.mjs', 'inputs.json']) expect(existsSync(join(dir, f)), f).toBe(true);
    const manifest = JSON.parse(readFileSync(join(dir, 'inputs.json'), 'utf8'));
    expect(manifest.inputs['src/cli/main.ts']).toHaveLength(2);
    expect(manifest.inputs['src/cli/fractal-worker.ts']).toHaveLength(2);
    const code = readFileSync(join(dir, 'icg.cjs'), 'utf8');
    expect(code.length).toBeLessThan(600_000);
    expect(code).not.toMatch(/function\s+assert\s*\(\s*property/); // fast-check's body is not bundled
  });

  it('prints what the TypeScript CLI prints: vectors, a Julia view, a Mandelbrot view on the workers', () => {
    builtRuns();
    for (const args of [
      ['vectors', '--json'],
      ['fractal', 'julia', '--size', '3x2', '--json'],
      ['solve', '1', '1', '1', '6', '-1', '-2', '1', '-2', '2', '1', '3', '13'],
    ]) {
      const a = icg(args),
        b = viaTs(args);
      expect([a.status, a.stderr]).toEqual([0, '']);
      expect(a.stdout, args.join(' ')).toBe(b.stdout);
    }
    // 200 × 200 at m = 600 is enough work for the worker threads: the built worker file runs
    const r = icg(['fractal', 'mandelbrot', '--size', '200x200', '--max', '600', '--eps', '2', '--json'], { ICG_THREADS: '2' });
    expect([r.status, r.stderr]).toEqual([0, '']);
    const counts = JSON.parse(r.stdout).counts as number[];
    const v = { ...example('mandelbrot'), width: 200, height: 200, m: 600, eps: 2 };
    expect(counts).toEqual(Array.from(renderFast(v)));
  }, 60_000);

  it('icg check loads fast-check when it needs it', () => {
    builtRuns();
    const f = join(dir, 'solve.js');
    writeFileSync(
      f,
      `export function solve(A, b) {
        const m = A.map((r, i) => [...r, b[i]]), n = m.length;
        for (let c = 0; c < n; c++) {
          let p = c;
          for (let r = c + 1; r < n; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
          [m[c], m[p]] = [m[p], m[c]];
          for (let r = 0; r < n; r++) if (r !== c) { const k = m[r][c] / m[c][c]; for (let j = c; j <= n; j++) m[r][j] -= k * m[c][j]; }
        }
        return m.map((r, i) => r[n] / r[i]);
      }`,
    );
    const args = ['check', 'solve', '--code', f, '--cases', '30', '--seed', '7', '--json'];
    const r = icg(args);
    expect(r.stderr).toBe('');
    expect(JSON.parse(r.stdout)).toMatchObject({ cases: 30 });
    expect(r.stdout).toBe(viaTs(args).stdout);
  }, 60_000);

  it('is used only while every input is unchanged: a changed size or mtime in the list means tsx', () => {
    builtRuns();
    const manifestFile = join(dir, 'inputs.json');
    const manifest = JSON.parse(readFileSync(manifestFile, 'utf8'));
    const [size, mtime] = manifest.inputs['src/cli/main.ts'];
    manifest.inputs['src/cli/main.ts'] = [size, mtime - 1000];
    writeFileSync(manifestFile, JSON.stringify(manifest));
    const stale = icg(['--help']);
    expect([stale.status, stale.stderr]).toEqual([0, '']);
    expect(stale.stdout).toMatch(/^usage: icg <command>/);
    manifest.inputs['src/cli/main.ts'] = [size + 1, mtime];
    writeFileSync(manifestFile, JSON.stringify(manifest));
    expect(icg(['--help']).stdout).toMatch(/^usage: icg <command>/);
  }, 60_000);
});
