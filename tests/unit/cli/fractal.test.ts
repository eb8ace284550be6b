import { describe, it, expect } from 'vitest';
import { runCli } from '../../test-utils.ts';
import { escapeCount, pixelU, pixelV, example } from '../../../src/fractal/index.ts';

describe('icg fractal', () => {
  it('--json gives width, height and the counts row-major, top row (v_max) first', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--size', '5x4', '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect(Object.keys(j)).toEqual(['width', 'height', 'counts']);
    expect([j.width, j.height, j.counts.length]).toEqual([5, 4, 20]);
    const v = { ...example('mandelbrot'), width: 5, height: 4 };
    for (let row = 0; row < 4; row++) {
      const y0 = 3 - row; // the first row of the JSON is y0 = y_max − 1
      for (let x0 = 0; x0 < 5; x0++) expect(j.counts[row * 5 + x0]).toBe(escapeCount(pixelU(v, x0), pixelV(v, y0), 0, 0, 100, 16));
    }
  });

  it('julia takes --c, --u, --v, --eps, --max', async () => {
    const r = await runCli([
      'fractal',
      'julia',
      '--c',
      '-0.8,0.156',
      '--u',
      '-1.5,1.5',
      '--v=-1,1',
      '--eps',
      '4',
      '--max',
      '50',
      '--size',
      '3x2',
      '--json',
    ]);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    const v = { ...example('julia'), uMin: -1.5, uMax: 1.5, vMin: -1, vMax: 1, width: 3, height: 2 };
    expect(j.counts[3]).toBe(escapeCount(-0.8, 0.156, pixelU(v, 0), pixelV(v, 0), 4, 50));
    expect(j.counts[1]).toBe(escapeCount(-0.8, 0.156, pixelU(v, 1), pixelV(v, 1), 4, 50));
  });

  it('defaults are the assignment’s examples at 600 × 600', async () => {
    const r = await runCli(['fractal', 'julia']);
    expect(r.code).toBe(0);
    expect(r.out).toContain('julia 600×600, eps = 100, m = 16, u ∈ (-1, 1), v ∈ (-1.2, 1.2), c = 0.32 + 0.043i');
  });

  it('--out writes a PNG of the requested size', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--size', '40x30', '--out', 'm.png']);
    expect(r.code).toBe(0);
    const png = r.files.get('m.png')!;
    expect(Array.from(png.subarray(1, 4))).toEqual([80, 78, 71]);
    const dv = new DataView(png.buffer, png.byteOffset);
    expect([dv.getUint32(16), dv.getUint32(20)]).toEqual([40, 30]);
  });

  it.each([
    [['--max', '0'], /m/],
    [['--max', '2.5'], /whole number/],
    [['--eps', '0'], /eps/],
    [['--eps', '-3'], /eps/],
    [['--u', '1,-1'], /u_min must be less than u_max/],
    [['--v', '0,0'], /v_min/],
    [['--size', '5000x5000'], /out of range/],
    [['--u', 'a,b'], /--u/],
  ])('bad values %j exit 1 with one line', async (args, msg) => {
    const r = await runCli(['fractal', 'mandelbrot', ...args]);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toMatch(/^icg: /);
    expect(r.err).toMatch(msg);
  });

  it('an unknown set is bad input; no set is a usage mistake', async () => {
    expect((await runCli(['fractal', 'sierpinski'])).code).toBe(1);
    expect((await runCli(['fractal'])).code).toBe(2);
    expect((await runCli(['fractal', 'julia', '--zoom', '2'])).code).toBe(2);
  });
});

describe('the page’s float64 limit', () => {
  it('a view whose pixel step is below 16 units in the last place exits 1 at once, naming the limit', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--v', '0.75,0.7500000000000003', '--size', '4x3', '--json']);
    expect([r.code, r.out]).toEqual([1, '']);
    expect(r.err).toMatch(/^icg: .*float64/);
  });
  it('a deep view still within float64 renders', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--u', '-0.75,-0.7499999999', '--v', '0.1,0.1000000001', '--size', '4x3', '--json']);
    expect(r.code).toBe(0);
  });
});
