// Smooth colouring past float64: the deep renderer gives ν = k + 1 − log2(ln|z| / ln eps) from |z|
// at the escape (known there exactly: no jump passes an iteration where the escape test could
// fire), as the float kernel does.
import { describe, it, expect } from 'vitest';
import { renderDeepTile, deepReference, toFloatView, type DeepView } from '../../../src/fractal/deep/index.ts';
import { renderFast } from '../../../src/fractal/index.ts';

const M41 = [
  '-0.1010963638456221610257854457386225654638054428262534838769311776607808407404705842748212198105167790334045319085567411939715461443',
  '0.9562865108091415007710960577299774358098333365105291700343143215005246590657167325269784107873398072043444724926469284366752406567',
] as const;

function deepSmooth(v: DeepView): [Uint32Array, Float32Array] {
  const n = v.pixelsX * v.pixelsY;
  const counts = new Uint32Array(n),
    smooth = new Float32Array(n);
  renderDeepTile(v, deepReference(v), { x: 0, y: 0, w: v.pixelsX, h: v.pixelsY }, counts, undefined, 1, smooth);
  return [counts, smooth];
}

describe('smooth colouring of deep views', () => {
  it('is the float kernel’s ν where both draw the view (width 1e-6)', () => {
    const v: DeepView = {
      kind: 'mandelbrot',
      centerRe: M41[0].slice(0, 20),
      centerIm: M41[1].slice(0, 20),
      width: '1e-6',
      pixelsX: 40,
      pixelsY: 30,
      eps: 2,
      m: 2000,
    };
    const [counts, smooth] = deepSmooth(v);
    const fs = new Float32Array(40 * 30);
    const fc = renderFast(toFloatView(v), undefined, fs);
    let compared = 0;
    for (let i = 0; i < counts.length; i++)
      if (counts[i] === fc[i] && counts[i] < v.m) {
        compared++;
        expect(Math.abs(smooth[i] - fs[i])).toBeLessThan(1e-4);
      }
    expect(compared).toBeGreaterThan(1000);
  });

  it.each(['1e-60', '1e-400'])(
    'at %s lies in (k − 1, k + 1] for escaped pixels (eps = 2: |z| at the escape is below 4 + |c|) and varies within a band of k (BLA on)',
    (width) => {
      const v: DeepView = { kind: 'mandelbrot', centerRe: M41[0], centerIm: M41[1], width, pixelsX: 33, pixelsY: 25, eps: 2, m: 3000 };
      const [counts, smooth] = deepSmooth(v);
      let fractional = 0;
      for (let i = 0; i < counts.length; i++) {
        if (counts[i] >= v.m) expect(smooth[i]).toBe(counts[i]);
        else {
          expect(smooth[i]).toBeGreaterThan(counts[i] - 1);
          expect(smooth[i]).toBeLessThanOrEqual(counts[i] + 1);
          if (smooth[i] !== counts[i] && smooth[i] !== counts[i] + 1) fractional++;
        }
      }
      expect(fractional).toBeGreaterThan(counts.length / 2);
    },
  );
});
