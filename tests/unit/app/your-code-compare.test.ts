// The comparisons "Your code" shows (pixels only theirs / only ours, values entry by entry) and
// #/line's hooks: pasted output read into pixels, a failing case moved onto the canvas.
import { describe, it, expect } from 'vitest';
import { diffPixels, leaves, pixelPairs, sameLeaf, showLeaf } from '../../../src/app/your-code/compare.ts';
import { onCanvas } from '../../../src/labs/line/code.ts';
import { parsePixels } from '../../../src/check/printed.ts';

describe('pixels, ours against theirs', () => {
  it('splits into both, only ours and only theirs (a pixel set twice counts once)', () => {
    const d = diffPixels(
      [
        [0, 0],
        [1, 0],
        [2, 1],
      ],
      [
        [0, 0],
        [0, 0],
        [1, 1],
        [2, 1],
      ],
    );
    expect(d).toEqual({
      both: [
        [0, 0],
        [2, 1],
      ],
      oursOnly: [[1, 0]],
      theirsOnly: [[1, 1]],
    });
  });
  it('takes only integer pairs from a pixel list', () => {
    expect(pixelPairs([[1, 2], [1.5, 2], 'x', [3], { tooLong: 9 }])).toEqual([[1, 2]]);
    expect(pixelPairs({ a: 1 })).toBeNull();
  });
});

describe('values, entry by entry', () => {
  it('lists the leaves by path', () => {
    expect([...leaves([[1, 2], { nonFinite: 'NaN' }, null])]).toEqual([
      ['[0][0]', 1],
      ['[0][1]', 2],
      ['[1]', { nonFinite: 'NaN' }],
      ['[2]', null],
    ]);
    expect([...leaves(true)]).toEqual([['value', true]]);
  });
  it('marks numbers as differing beyond a relative 1e-9', () => {
    expect(sameLeaf(1, 1 + 1e-12)).toBe(true);
    expect(sameLeaf(1e6, 1e6 + 1)).toBe(false);
    expect(sameLeaf(1, '1')).toBe(false);
    expect(sameLeaf(undefined, 0)).toBe(false);
    expect(showLeaf({ nonFinite: 'Infinity' })).toBe('Infinity');
    expect(showLeaf(0.1 + 0.2)).toBe('0.3');
  });
  it('marks a pasted number as agreeing within the precision it was printed with', () => {
    expect(sameLeaf(-0.7071067811865475, -0.707107)).toBe(false);
    expect(sameLeaf(-0.7071067811865475, -0.707107, 5e-7)).toBe(true);
    expect(sameLeaf(-0.7071067811865475, -0.707109, 5e-7)).toBe(false);
  });
});

describe('#/line: pasted output and cases on the canvas', () => {
  it('reads one pixel a line in the usual spellings', () => {
    expect(parsePixels('0 0\n1,0\n(2, 1)\n\n# done\n-3\t4\n')).toEqual({
      kind: 'pixels',
      pixels: [
        [0, 0],
        [1, 0],
        [2, 1],
        [-3, 4],
      ],
    });
    expect(parsePixels('0 0\n1 x\n')).toEqual({ error: 'line 2 is not a pixel “x y”: “1 x”' });
    expect(parsePixels(' \n')).toMatchObject({ error: expect.stringMatching(/no pixel/) });
  });
  it('moves a case off the canvas onto it, keeping its shape', () => {
    expect(onCanvas([10, 10, 200, 100])).toEqual({ ends: [10, 10, 200, 100], shift: [0, 0] });
    expect(onCanvas([-3, 2, 4, -7])).toEqual({ ends: [0, 9, 7, 0], shift: [3, 7] });
    expect(onCanvas([390, 5, 410, 252])).toEqual({ ends: [379, 2, 399, 249], shift: [-11, -3] });
    expect(onCanvas([0, 0, 0, 250])).toBeNull(); // taller than the canvas
    expect(onCanvas([-250, 0, 250, 0])).toBeNull();
  });
});
