// The CLI's work limits, refused at once and written in each command's --help.
import { describe, it, expect, beforeAll } from 'vitest';
import { runCli } from '../../test-utils.ts';

const ring = (n: number) =>
  Array.from(
    { length: n },
    (_, i) =>
      `${Math.round(50000 + 40000 * Math.cos((-2 * Math.PI * i) / n))},${Math.round(50000 + 40000 * Math.sin((-2 * Math.PI * i) / n))}`,
  ).join(' ');
const wave = (n: number) => Array.from({ length: n }, (_, i) => `${i},${(i * 7) % 5},0`).join(' ');
const timed = async (argv: string[]) => {
  const t = performance.now();
  const r = await runCli(argv);
  return { ...r, ms: performance.now() - t };
};

describe('work limits', () => {
  beforeAll(() => runCli(['vectors'])); // loads the CLI's modules before the timed runs
  it('polygon: 20 000 vertices are refused at once; the limit is in --help', async () => {
    const r = await timed(['polygon', '--points', ring(20000)]);
    expect([r.code, r.out, r.err]).toEqual([1, '', 'icg: --points: at most 2000 vertices, got 20000\n']);
    expect(r.ms).toBeLessThan(2000);
    expect((await runCli(['polygon', '--help'])).out).toMatch(/at most 2000 vertices/);
  });
  it('polygon: 2000 vertices still work', async () => {
    expect((await runCli(['polygon', '--points', ring(2000), '--json'])).code).toBe(0);
  });
  it('bezier: 20 000 control points with --step 1e-6 are refused at once', async () => {
    const r = await timed(['bezier', '--points', wave(20000), '--step', '1e-6']);
    expect([r.code, r.out, r.err]).toEqual([1, '', 'icg: --points: at most 100 control points, got 20000\n']);
    expect(r.ms).toBeLessThan(2000);
  });
  it('bezier: 100 control points need a step of at least 1e-4 (control points² × intervals ≤ 1e8)', async () => {
    const r = await timed(['bezier', '--points', wave(100), '--step', '1e-5', '--method', 'casteljau']);
    expect([r.code, r.out]).toEqual([1, '']);
    expect(r.err).toMatch(/^icg: --step 1e-5 with 100 control points is too much work: .*--step of at least 0\.0001/);
    expect(r.ms).toBeLessThan(2000);
    expect((await runCli(['bezier', '--points', wave(100), '--step', '1e-4', '--json'])).code).toBe(0);
    expect((await runCli(['bezier', '--points', wave(4), '--step', '1e-5', '--json'])).code).toBe(0); // a cubic at a fine step
  }, 20_000);
  it('bezier --help states the limits', async () => {
    expect((await runCli(['bezier', '--help'])).out).toMatch(/at most 100 control points.*1e8/s);
  });
});

describe('the fractal work budget', () => {
  it('m = 1e6 over 4096 × 4096 (1.7e13 iterations at worst) is refused at once; the limit is in --help', async () => {
    const r = await timed(['fractal', 'julia', '--max', '1000000', '--size', '4096x4096', '--json']);
    expect([r.code, r.out]).toEqual([1, '']);
    expect(r.err).toMatch(/^icg: .*pixels × m .* 5e9/);
    expect(r.ms).toBeLessThan(2000);
    expect((await runCli(['fractal', '--help'])).out).toMatch(/pixels × m ≤ 5e9/);
  });
  it('the budget itself is allowed: 100 × 100 pixels at m = 100 000', async () => {
    expect((await runCli(['fractal', 'mandelbrot', '--max', '100000', '--size', '100x100', '--u', '2,3', '--json'])).code).toBe(0);
  });
});
