import { describe, it, expect } from 'vitest';
import { runCli } from '../../test-utils.ts';
import { renderDeepCapable } from '../../../src/cli/fractal-deep.ts';
import { referenceWork } from '../../../src/fractal/deep/work.ts';
import { renderDeep, deepReference, toFloatView, type DeepView } from '../../../src/fractal/deep/index.ts';
import { renderFast } from '../../../src/fractal/index.ts';

const RE = '-0.743643887037158704752191506114774',
  IM = '0.131825904205311970493132056385139';

describe('icg fractal --center --width (deep views)', () => {
  it('--json: the perturbation counts, row-major, top row first, as the deep core gives them', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--center', '0,1', '--width', '1e-25', '--size', '9x7', '--max', '500', '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect(Object.keys(j)).toEqual(['width', 'height', 'skipped', 'counts']);
    const v: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-25', pixelsX: 9, pixelsY: 7, eps: 100, m: 500 };
    expect(j.counts).toEqual(Array.from(renderDeep(v, deepReference(v))));
    expect(new Set(j.counts).size).toBeGreaterThan(5);
  });

  it('--json says the share of iterations jumped by BLA ("skipped"); --no-bla and ICG_BLA=off jump none, with the same counts', async () => {
    const args = ['fractal', 'mandelbrot', '--center', '0,1', '--width', '1e-80', '--size', '9x7', '--max', '500', '--json'];
    const on = JSON.parse((await runCli(args)).out);
    expect(on.skipped).toBeGreaterThan(0.5);
    expect(on.skipped).toBeLessThan(1);
    const off = JSON.parse((await runCli([...args, '--no-bla'])).out);
    expect(off.skipped).toBe(0);
    expect(off.counts).toEqual(on.counts);
    process.env.ICG_BLA = 'off';
    try {
      expect(JSON.parse((await runCli(args)).out).skipped).toBe(0);
    } finally {
      delete process.env.ICG_BLA;
    }
    const text = (await runCli(args.slice(0, -1))).out;
    expect(text).toMatch(/% of the iterations jumped by linear approximation/);
    expect((await runCli([...args.slice(0, -1), '--no-bla'])).out).toMatch(/every step iterated \(--no-bla\)/);
  });

  it('julia takes --c as decimal strings; the text says perturbation and the bits', async () => {
    const args = ['fractal', 'julia', '--center', '0,0', '--c', '0,1', '--width', '3.2E-60', '--size', '5x4', '--max', '500', '--eps', '2'];
    const j = JSON.parse((await runCli([...args, '--json'])).out);
    const v: DeepView = {
      kind: 'julia',
      centerRe: '0',
      centerIm: '0',
      cRe: '0',
      cIm: '1',
      width: '3.2e-60',
      pixelsX: 5,
      pixelsY: 4,
      eps: 2,
      m: 500,
    };
    expect(j.counts).toEqual(Array.from(renderDeep(v)));
    const t = await runCli(args);
    expect(t.code).toBe(0);
    expect(t.out).toContain('julia 5×4, eps = 2, m = 500, centre 0, 0, width 3.2e-60, c = 0, 1');
    expect(t.out).toMatch(/perturbation from a reference orbit of \d+ points at \d+ bits/);
  });

  it('a view within float64 is the float kernel’s, on the area RE ± W/2, IM ± H/2', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--center', '-0.5,0.25', '--width', '0.75', '--size', '8x6', '--max', '40', '--json']);
    const v: DeepView = { kind: 'mandelbrot', centerRe: '-0.5', centerIm: '0.25', width: '0.75', pixelsX: 8, pixelsY: 6, eps: 100, m: 40 };
    const fv = toFloatView(v);
    expect([fv.uMin, fv.uMax, fv.vMin, fv.vMax]).toEqual([-0.875, -0.125, 0.25 - 0.28125, 0.25 + 0.28125]);
    expect(JSON.parse(r.out).counts).toEqual(Array.from(renderFast(fv)));
    expect((await runCli(['fractal', 'mandelbrot', '--width', '1', '--size', '4x3'])).out).toContain('float64 kernel');
  });

  it('--out writes a PNG of the size asked for', async () => {
    const r = await runCli([
      'fractal',
      'mandelbrot',
      '--center',
      `${RE},${IM}`,
      '--width',
      '1e-40',
      '--size',
      '12x10',
      '--max',
      '100',
      '--out',
      'd.png',
    ]);
    expect(r.code).toBe(0);
    const png = r.files.get('d.png')!;
    const dv = new DataView(png.buffer, png.byteOffset);
    expect([dv.getUint32(16), dv.getUint32(20)]).toEqual([12, 10]);
    expect(r.out).toContain('wrote d.png');
  });

  it.each([
    [['--width', '1e-5x'], /--width must be a decimal number/],
    [['--width', '0'], /--width must be > 0/],
    [['--width', '-1e-9'], /--width must be > 0/],
    [['--center', '1,2,3'], /--center must be two decimal numbers/],
    [['--center', '0x1,0'], /--center: real part must be a decimal number/],
    [['--center', '1'], /--center must be two/],
    [['--width', '1e-5', '--max', '0'], /m/],
    [['--width', '1e-5', '--c', '0,1'], /--c is the Julia set/],
    [['--width', '1e-5', '--size', '4096x4096', '--max', '1000'], /too much work/],
  ])('bad values %j exit 1 with one line', async (args, msg) => {
    const r = await runCli(['fractal', 'mandelbrot', ...args]);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toMatch(msg);
  });

  it.each([
    [['--width', '0.' + '0'.repeat(100000) + '1'], /^--width is 100003 characters long/],
    [['--width', '1e-9999999'], /^--width must be at least 1e-10000, not 1e-9999999$/],
    [['--width', '1e+9999999'], /^--width must be at most 1e100, not 1e\+9999999$/],
    [['--center', '1e-9999999,0'], /^--center: real part has digits down to 1e-9999999: at most 20000 after the point/],
    [['--center', `0.${'1'.repeat(20050)},0`], /^--center: real part has more than 20000 digits$/],
    [['--center', `0.${'1'.repeat(30000)},0`], /^--center: real part is 30002 characters long/],
    [['--width', `1${'x'.repeat(5000)}`], /not "1xxxxxxxxxxxxxxxxxxxxxxx… \(5001 characters\)"/],
  ])('a long or far-out value %# is refused in one short line', async (args, msg) => {
    const r = await runCli(['fractal', 'mandelbrot', ...args]);
    expect(r.code).toBe(1);
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err.length).toBeLessThan(200);
    expect(r.err.replace(/^icg: /, '').trim()).toMatch(msg);
  });

  it('the reference orbit is in the work limit: 1e-10000 at m = 1 000 000 is refused at once, naming the limit', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--center', '-0.1,0.1', '--width', '1e-10000', '--max', '1000000', '--size', '2x2']);
    expect(r.code).toBe(1);
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toMatch(/the reference orbit at 332\d\d bits for up to 1000000 steps is too much work/);
    expect(r.err).toMatch(/pixels × m plus the reference orbit must be ≤ 5e\+9 iterations \(m up to \d+ here\)/);
    // the m it offers is accepted
    const m = Number(/m up to (\d+)/.exec(r.err)![1]);
    const v: DeepView = { kind: 'mandelbrot', centerRe: '-0.1', centerIm: '0.1', width: '1e-10000', pixelsX: 2, pixelsY: 2, eps: 100, m };
    expect(4 * m + referenceWork(v)).toBeLessThanOrEqual(5e9);
    expect(4 * (m + 1) + referenceWork({ ...v, m: m + 1 })).toBeGreaterThan(5e9);
  });

  it('long work shows its progress on stderr: the reference orbit’s steps, then the tiles', async () => {
    let err = '';
    const io = {
      out: () => {},
      err: (t: string) => void (err += t + '\n'),
      writeFile: async () => {},
      readFile: async () => new Uint8Array(),
    };
    const v: DeepView = {
      kind: 'mandelbrot',
      centerRe: '-0.1',
      centerIm: '0.1',
      width: '1e-30',
      pixelsX: 256,
      pixelsY: 128,
      eps: 2,
      m: 1000,
    };
    const r = await renderDeepCapable(v, io, { afterMs: 0, everyMs: 0 });
    expect(r.deep).toBe(true);
    expect(err).toMatch(/^icg: reference orbit: 256 of up to 1000 steps at \d+ bits, \d+ s$/m);
    expect(err).toMatch(/^icg: rendering: \d+ of \d+ tiles, \d+ s$/m);
    // quick work says nothing
    err = '';
    await renderDeepCapable({ ...v, pixelsX: 8, pixelsY: 6, m: 300 }, io);
    expect(err).toBe('');
  });

  it('--u/--v with --center/--width is a usage mistake', async () => {
    const r = await runCli(['fractal', 'mandelbrot', '--width', '1e-5', '--u', '-1,1']);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/--u is for float views/);
  });
});
