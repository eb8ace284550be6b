// Deep zoom: perturbation (src/fractal/deep) against the procedure of 8.3 run per pixel in BigInt
// fixed point (deep-procedure.ts) at widths 1e-20, 1e-50 and 1e-100 (and 1e-400, past the doubles),
// around Misiurewicz points, where the boundary of the set has structure at every scale.
import { describe, it, expect } from 'vitest';
import { renderDeep, renderDeepTile, deepReference, deepBits, type DeepView } from '../../../src/fractal/deep/index.ts';
import { exactRender, exactCount, exactPixel } from './deep-procedure.ts';

// c = i (z: 0, i, −1 + i, −i, −1 + i, …), and two points z_(k+1) = z_k after k steps, refined by
// Newton's method in fixed point (misiurewicz() in deep-procedure.ts) to 130 digits: M(3,1) near
// −0.2282 + 1.1151i and M(4,1) near −0.1011 + 0.9563i.
const M31 = [
  '-0.2281554936539618192145720140991260067373983511745080323795979810844156630360130667574210427119704372689395853868164699053606217683',
  '1.115142508039937359745764636315014068188778090467954603627468033481040909294635516857257200687476522887210032245103332467408949082',
] as const;
const M41 = [
  '-0.1010963638456221610257854457386225654638054428262534838769311776607808407404705842748212198105167790334045319085567411939715461443',
  '0.9562865108091415007710960577299774358098333365105291700343143215005246590657167325269784107873398072043444724926469284366752406567',
] as const;

/** Compares and returns [share of exact pixels, largest difference, distinct counts]. */
function compare(v: DeepView): [number, number, number] {
  const got = renderDeep(v, deepReference(v));
  const bits = deepBits(v) + 64; // the procedure with 64 bits more than the reference
  const want = exactRender(v, bits);
  let same = 0,
    worst = 0;
  for (let i = 0; i < got.length; i++) {
    // where they differ, the procedure once more with 256 bits more still: its k is the truth
    if (got[i] !== want[i]) want[i] = exactPixel(v, i % v.pixelsX, v.pixelsY - 1 - Math.floor(i / v.pixelsX), bits + 256);
    const d = Math.abs(got[i] - want[i]);
    if (d === 0) same++;
    worst = Math.max(worst, d);
  }
  return [same / got.length, worst, new Set(want).size];
}

// Odd sizes: no pixel centre falls on the centre of the view, the Misiurewicz point itself, whose
// repelling orbit escapes after a count that depends on the digits given, not on the view.
const base = { pixelsX: 33, pixelsY: 25 } as const;
const cases: [string, DeepView][] = [];
for (const width of ['1e-20', '1e-50', '1e-100'] as const) {
  cases.push([`c = i, ${width}, eps 2`, { ...base, kind: 'mandelbrot', centerRe: '0', centerIm: '1', width, eps: 2, m: 1000 }]);
  cases.push([`M(4,1), ${width}, eps 100`, { ...base, kind: 'mandelbrot', centerRe: M41[0], centerIm: M41[1], width, eps: 100, m: 1500 }]);
  cases.push([
    `Julia c = i at 0, ${width}, eps 2`,
    { ...base, kind: 'julia', centerRe: '0', centerIm: '0', cRe: '0', cIm: '1', width, eps: 2, m: 1000 },
  ]);
}
cases.push(['M(3,1), 1e-50, eps 2', { ...base, kind: 'mandelbrot', centerRe: M31[0], centerIm: M31[1], width: '3.2e-50', eps: 2, m: 600 }]);
// 1.7e-70 off the point: a view beside the point, not centred on it (the reference escapes early)
cases.push([
  'beside M(4,1), 1e-70, eps 2',
  { ...base, kind: 'mandelbrot', centerRe: M41[0].slice(0, 72), centerIm: M41[1], width: '1e-70', eps: 2, m: 3000 },
]);

describe('deep views: perturbation gives the procedure’s k', () => {
  it.each(cases)('%s: ≥ 99.5 % exact, every other pixel within 1, and the image has structure', (_name, v) => {
    const [share, worst, distinct] = compare(v);
    if (process.env.DEEP_REPORT) console.log(`${_name}: ${(share * 100).toFixed(2)} % exact, worst ${worst}, ${distinct} distinct k`);
    expect(distinct).toBeGreaterThan(10); // real structure, not a flat image
    expect(share).toBeGreaterThanOrEqual(0.995);
    expect(worst).toBeLessThanOrEqual(1);
  });

  it('past the doubles (width 1e-400, extended-exponent deltas): the same criterion', () => {
    const v: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-400', pixelsX: 17, pixelsY: 13, eps: 2, m: 1200 };
    const [share, worst, distinct] = compare(v);
    expect(distinct).toBeGreaterThan(5);
    expect(share).toBeGreaterThanOrEqual(0.995);
    expect(worst).toBeLessThanOrEqual(1);
  });

  // Rebasing at work: near the minibrot of the Seahorse valley point the pixels' orbits pass close
  // to 0 where the reference's does not; without the rebase on |z| < |δ| these pixels get counts
  // off by tens to thousands (checked by disabling it), with it the procedure's.
  it('rebasing on |Z_n + δ_n| < |δ_n|: long orbits near a minibrot (width 1e-15, m = 20000) get the procedure’s k', () => {
    const v: DeepView = {
      kind: 'mandelbrot',
      centerRe: '-0.743643887037158704752191506114774',
      centerIm: '0.131825904205311970493132056385139',
      width: '1e-15',
      pixelsX: 33,
      pixelsY: 25,
      eps: 2,
      m: 20000,
    };
    const ref = deepReference(v);
    const bits = deepBits(v) + 64;
    for (const [x0, y0] of [
      [24, 24],
      [20, 20],
      [19, 19],
      [24, 23],
      [7, 10],
      [4, 12],
    ])
      expect(renderDeepTile(v, ref, { x: x0, y: y0, w: 1, h: 1 })[0]).toBe(exactPixel(v, x0, y0, bits));
  });

  it('the test’s own procedure is the procedure: small cases by hand', () => {
    const B = 64,
      one = 1n << 64n;
    const eps2 = 4n * one * one; // eps = 2
    expect(exactCount(0n, 0n, 0n, 0n, eps2, B, 50)).toBe(50); // c = 0 stays
    expect(exactCount(0n, 0n, one, 0n, eps2, B, 50)).toBe(1); // c = 1: z1 = 1, z2 = 2 ≥ 2
    expect(exactCount(0n, 0n, 3n * one, 0n, eps2, B, 50)).toBe(0); // z1 = 3
    expect(exactCount(0n, 0n, -2n * one, 0n, eps2, B, 50)).toBe(0); // z1 = −2: |z1| = 2 ≥ 2
  });
});
