// Deep views in the fractals page's link (src/labs/fractals/params.ts): the exact strings mre, mim,
// mw (and Julia's jre, jim, jw, cre, cim) read back as the deep view.
import { describe, it, expect } from 'vitest';
import { readParams, writeParams } from '../../../src/formats/params.ts';
import { schema, deepOf, setDeep } from '../../../src/labs/fractals/params.ts';

describe('deep views in the link', () => {
  it('mre, mim, mw read back as the deep view; empty or bad strings leave the float area in charge', () => {
    const q = new URLSearchParams({ mre: '0', mim: '1', mw: '1e-30', mm: '300', msize: '100x80' });
    const p = readParams(schema, q).values;
    expect(deepOf(p, 'mandelbrot')).toMatchObject({ centerRe: '0', centerIm: '1', width: '1e-30', m: 300, pixelsX: 100, pixelsY: 80 });
    const again = readParams(schema, writeParams(schema, p)).values;
    expect(deepOf(again, 'mandelbrot')).toEqual(deepOf(p, 'mandelbrot'));
    expect(deepOf(readParams(schema, new URLSearchParams({ mre: 'x', mim: '1', mw: '1e-30' })).values, 'mandelbrot')).toBeNull();
    expect(deepOf(readParams(schema, new URLSearchParams({ mu: '-1,0' })).values, 'mandelbrot')).toBeNull();
    setDeep(p, 'mandelbrot', null);
    expect([p.mre, p.mim, p.mw]).toEqual(['', '', '']);
  });
  it("Julia's exact c (cre, cim) goes into the Julia deep view", () => {
    const p = readParams(schema, new URLSearchParams({ jre: '0', jim: '0', jw: '1e-20', cre: '-0.1', cim: '0.9', c: '5,5' })).values;
    expect(deepOf(p, 'julia')).toMatchObject({ cRe: '-0.1', cIm: '0.9' });
  });
});
