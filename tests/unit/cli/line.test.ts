import { describe, it, expect } from 'vitest';
import { decodePng, darkPixels, runCli } from '../../test-utils.ts';
import { bresenham } from '../../../src/raster/line.ts';

describe('icg line', () => {
  it('--json gives the pixels in drawing order from (x1, y1)', async () => {
    const r = await runCli(['line', '10', '10', '200', '100', '--json']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const { pixels } = JSON.parse(r.out);
    const expected: number[][] = [];
    bresenham(10, 10, 200, 100, (x, y) => expected.push([x, y]));
    expect(pixels).toEqual(expected);
    expect(pixels.length).toBe(191);
    expect(pixels[0]).toEqual([10, 10]);
    expect(pixels[190]).toEqual([200, 100]);
  });

  it('takes negative coordinates and goes right to left', async () => {
    const { pixels } = JSON.parse((await runCli(['line', '3', '-2', '-3', '1', '--json'])).out);
    expect(pixels[0]).toEqual([3, -2]);
    expect(pixels[pixels.length - 1]).toEqual([-3, 1]);
    expect(pixels.length).toBe(7);
  });

  it('--out writes a PNG just large enough, with exactly the line in it', async () => {
    const r = await runCli(['line', '2', '1', '12', '5', '--out', 'l.png']);
    expect(r.code).toBe(0);
    const img = decodePng(r.files.get('l.png')!);
    expect([img.width, img.height]).toEqual([13, 6]);
    const expected: string[] = [];
    bresenham(2, 1, 12, 5, (x, y) => expected.push(`${x},${y}`));
    expect(darkPixels(img).sort()).toEqual(expected.sort());
    const s = await runCli(['line', '2', '1', '12', '5', '--out', 'l.png', '--size', '8x4']);
    expect(decodePng(s.files.get('l.png')!).width).toBe(8);
  });

  it('--float draws the procedure of 2.6.1 and says where it does not apply', async () => {
    const r = await runCli(['line', '0', '0', '5', '20', '--float']);
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/6 pixels/);
    expect(r.out).toMatch(/steeper than 45/);
  });

  it('refuses bad input with one line on stderr and nothing on stdout', async () => {
    for (const argv of [
      ['line', '1', '2', '3'],
      ['line', '1', '2', '3', 'x'],
      ['line', '0', '0', '1.5', '2'],
      ['line', '0', '0', '1', '1e9'],
      ['line', '-5', '-5', '-1', '-1', '--out', 'a.png'],
    ]) {
      const r = await runCli(argv);
      expect(r.code, argv.join(' ')).toBe(1);
      expect(r.out).toBe('');
      expect(r.err.trim().split('\n')).toHaveLength(1);
      expect(r.err).toMatch(/^icg: /);
    }
    const u = await runCli(['line', '0', '0', '1', '1', '--bogus']);
    expect(u.code).toBe(2);
  });
});
