import { describe, it, expect } from 'vitest';
import { runCli, runCliJson as json } from '../../test-utils.ts';
import { bresenham } from '../../../src/raster/line.ts';
import { bresenhamFloat } from '../../../src/raster/line-float.ts';

describe('icg line --trace', () => {
  it('--json: the pixels of bresenham and one step per pixel with x, y, d, stepped', async () => {
    for (const [x1, y1, x2, y2] of [
      [10, 10, 200, 100],
      [3, -2, -3, 1],
      [0, 0, 2, 9],
      [5, 5, 5, 5],
    ]) {
      const { pixels, steps } = await json(['line', String(x1), String(y1), String(x2), String(y2), '--trace', '--json']);
      const expected: number[][] = [];
      bresenham(x1, y1, x2, y2, (x, y) => expected.push([x, y]));
      expect(pixels).toEqual(expected);
      expect(steps.length).toBe(pixels.length);
      steps.forEach((s: { x: number; y: number; d: number; stepped: boolean }, i: number) => {
        expect(Object.keys(s).slice(0, 4)).toEqual(['x', 'y', 'd', 'stepped']);
        expect([s.x, s.y]).toEqual(pixels[i]);
        expect(Number.isInteger(s.d)).toBe(true);
        if (i + 1 < pixels.length) {
          const xMajor = Math.abs(x2 - x1) >= Math.abs(y2 - y1);
          const minor = xMajor ? 1 : 0;
          expect(s.stepped).toBe(pixels[i + 1][minor] !== pixels[i][minor]);
        }
      });
    }
  });

  it('the first steps of (10,10) → (200,100): e = 2·90 − 190 = −10, then 170, 170 − 380 + 180 = −30', async () => {
    const { steps } = await json(['line', '10', '10', '200', '100', '--trace', '--json']);
    expect(steps.slice(0, 3).map((s: { d: number; stepped: boolean }) => [s.d, s.stepped])).toEqual([
      [-10, false],
      [170, true],
      [-30, false],
    ]);
  });

  it('--float: the pixels of 2.6.1 and its D, also a vertical line (D is null)', async () => {
    const { pixels, steps } = await json(['line', '0', '0', '7', '3', '--float', '--trace', '--json']);
    const expected: number[][] = [];
    bresenhamFloat(0, 0, 7, 3, (x, y) => expected.push([x, y]));
    expect(pixels).toEqual(expected);
    let D = 3 / 7 - 0.5;
    for (const s of steps) {
      expect(s.d).toBe(D);
      expect(s.stepped).toBe(D > 0);
      if (D > 0) D -= 1;
      D += 3 / 7;
    }
    const v = await json(['line', '4', '0', '4', '6', '--float', '--trace', '--json']);
    expect(v.steps).toHaveLength(1);
    expect(v.steps[0].d).toBeNull();
  });

  it('without --json a table, capped with a note; without --trace the output has no trace', async () => {
    const r = await runCli(['line', '0', '0', '7', '3', '--trace']);
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/^\s+i\s+x\s+y\s+e\s+y steps\s+d1\s+d2$/m);
    expect(r.out).toMatch(/^\s+1\s+1\s+0\s+5\s+yes\s/m);
    const long = await runCli(['line', '0', '0', '300', '2', '--trace']);
    expect(long.out).toMatch(/… 261 more steps \(--trace --json lists them all\)/);
    expect(long.out.split('\n').length).toBeLessThan(50);
    const f = await runCli(['line', '0', '0', '3', '1', '--trace', '--float']);
    expect(f.out).toMatch(/\bD\b/);
    expect(JSON.parse((await runCli(['line', '0', '0', '3', '1', '--json'])).out)).toEqual({
      pixels: [
        [0, 0],
        [1, 0],
        [2, 1],
        [3, 1],
      ],
    });
  });
});
