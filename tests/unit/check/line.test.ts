import { describe, expect, it } from 'vitest';
import { bresenham261, onLineEitherTie, TIE_NOTE } from '../../../src/check/specs/line.ts';
import { pixelsOf } from '../../../src/check/compare.ts';
import { bresenham } from '../../../src/raster/line.ts';
import { checkCode, LINE_261, LINE_RIGHT } from '../../check-utils.ts';

const check = (code: string, cases = 300) => checkCode('line', code, cases);

describe('line', () => {
  it('passes a right solution on every case, with no note', async () => {
    const v = await check(LINE_RIGHT);
    expect(v).toMatchObject({ cases: 300, passed: 300, note: null, firstFailure: null });
  });

  it('passes the assignment’s own tie convention (2.6.1, D > 0), with a note naming it', async () => {
    const v = await check(LINE_261);
    expect(v).toMatchObject({ passed: 300, firstFailure: null, note: TIE_NOTE });
  });

  it('passes 2.6.1 drawn from the other end (the end points swapped so that x grows)', async () => {
    const swapped = LINE_261.replace(
      '{\n  const dx',
      '{\n  if (Math.abs(x2 - x1) >= Math.abs(y2 - y1) ? x1 > x2 : y1 > y2) { [x1, x2] = [x2, x1]; [y1, y2] = [y2, y1]; }\n  const dx',
    );
    const v = await check(swapped);
    expect(v).toMatchObject({ passed: 300, note: TIE_NOTE });
  });

  it('fails a line without its last pixel, shrunk to a tiny line', async () => {
    const v = await check(LINE_RIGHT.replaceAll('i <= d', 'i < d'));
    const [x1, y1, x2, y2] = v.firstFailure!.input as number[];
    expect(Math.max(Math.abs(x2 - x1), Math.abs(y2 - y1))).toBeLessThanOrEqual(1);
    expect(v.firstFailure?.why).toMatch(/is missing|never called/);
  });

  it('fails a solution that only works in the first octant', async () => {
    const v = await check(`function line(x1, y1, x2, y2, setPixel) {
      let y = y1, e = 2 * (y2 - y1) - (x2 - x1);
      for (let x = x1; x <= x2; x++) { setPixel(x, y); if (e > 0) { y++; e -= 2 * (x2 - x1); } e += 2 * (y2 - y1); }
    }`);
    expect(v.failed).toBeGreaterThan(0);
    expect(v.firstFailure!.input).toHaveLength(4);
    expect((v.firstFailure!.input as number[]).every((c) => Math.abs(c) <= 1)).toBe(true);
  });

  it('fails a steep line whose x steps the wrong way (a swapped octant), naming a pixel', async () => {
    const v = await check(LINE_RIGHT.replace('{ x += sx; e -= 2 * dy; }', '{ x -= sx; e -= 2 * dy; }'));
    expect(v.firstFailure?.why).toMatch(/pixel \(-?\d+, -?\d+\) (is missing|is not on the line)/);
    const [x1, y1, x2, y2] = v.firstFailure!.input as number[];
    expect(Math.abs(y2 - y1)).toBeGreaterThan(Math.abs(x2 - x1));
  });

  it('fails non-integer pixels and both pixels of a tie', async () => {
    const half = await check('function line(x1, y1, x2, y2, setPixel) { setPixel(x1 + 0.5, y1); }', 5);
    expect(half.firstFailure?.why).toMatch(/a pixel is two integers/);
    const both = await check(
      LINE_RIGHT.replace('setPixel(x, y); if (e > tie)', 'setPixel(x, y); if (e === 0 || e === -1) setPixel(x, y + sy); if (e > tie)'),
    );
    expect(both.failed).toBeGreaterThan(0);
  });

  it('accepts either pixel at a tie, and nothing more than half a pixel off', () => {
    const set = (d: typeof bresenham, c: [number, number, number, number]) => {
      const out: [number, number][] = [];
      d(...c, (x, y) => out.push([x, y]));
      return pixelsOf(out);
    };
    expect(onLineEitherTie(set(bresenham261, [0, 0, 4, 1]), [0, 0, 4, 1])).toBe(true);
    expect(onLineEitherTie(set(bresenham, [0, 0, 4, 1]), [0, 0, 4, 1])).toBe(true);
    expect(
      onLineEitherTie(
        pixelsOf([
          [0, 0],
          [1, 0],
          [2, 0],
          [3, 0],
          [4, 0],
        ]),
        [0, 0, 4, 1],
      ),
    ).toBe(false);
    expect(
      onLineEitherTie(
        pixelsOf([
          [0, 0],
          [1, 1],
        ]),
        [0, 0, 1, 1],
      ),
    ).toBe(true);
  });
});
