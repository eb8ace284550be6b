// Bivariate linear approximation (src/fractal/deep/bla.ts): the jumps give the counts the step-by-step
// perturbation gives, on the views of the deep tests (deep.test.ts, deep-edges.test.ts), while
// jumping most iterations at depth; the table's steps are the products they stand for.
import { describe, it, expect } from 'vitest';
import { renderDeep, deepReference, deepBits, type DeepView } from '../../../src/fractal/deep/index.ts';
import { buildBla } from '../../../src/fractal/deep/bla.ts';
import { tableFor } from '../../../src/fractal/deep/perturb.ts';
import { prepareDeep } from '../../../src/fractal/deep/view.ts';
import { escapeThreshold } from '../../../src/fractal/index.ts';
import { exactPixel } from './deep-procedure.ts';

const M31 = [
  '-0.2281554936539618192145720140991260067373983511745080323795979810844156630360130667574210427119704372689395853868164699053606217683',
  '1.115142508039937359745764636315014068188778090467954603627468033481040909294635516857257200687476522887210032245103332467408949082',
] as const;
const M41 = [
  '-0.1010963638456221610257854457386225654638054428262534838769311776607808407404705842748212198105167790334045319085567411939715461443',
  '0.9562865108091415007710960577299774358098333365105291700343143215005246590657167325269784107873398072043444724926469284366752406567',
] as const;

const base = { pixelsX: 33, pixelsY: 25 } as const;
const views: [string, DeepView][] = [];
for (const width of ['1e-20', '1e-50', '1e-100'] as const) {
  views.push([`c = i, ${width}`, { ...base, kind: 'mandelbrot', centerRe: '0', centerIm: '1', width, eps: 2, m: 1000 }]);
  views.push([`M(4,1), ${width}`, { ...base, kind: 'mandelbrot', centerRe: M41[0], centerIm: M41[1], width, eps: 100, m: 1500 }]);
  views.push([
    `Julia c = i at 0, ${width}`,
    { ...base, kind: 'julia', centerRe: '0', centerIm: '0', cRe: '0', cIm: '1', width, eps: 2, m: 1000 },
  ]);
}
views.push(['M(3,1), 3.2e-50', { ...base, kind: 'mandelbrot', centerRe: M31[0], centerIm: M31[1], width: '3.2e-50', eps: 2, m: 600 }]);
views.push([
  'beside M(4,1), 1e-70',
  { ...base, kind: 'mandelbrot', centerRe: M41[0].slice(0, 72), centerIm: M41[1], width: '1e-70', eps: 2, m: 3000 },
]);
views.push([
  'c = i, 1e-400',
  { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-400', pixelsX: 17, pixelsY: 13, eps: 2, m: 1200 },
]);
views.push([
  'Seahorse minibrot, 1e-15, m = 20000',
  {
    ...base,
    kind: 'mandelbrot',
    centerRe: '-0.743643887037158704752191506114774',
    centerIm: '0.131825904205311970493132056385139',
    width: '1e-15',
    eps: 2,
    m: 20000,
  },
]);
views.push([
  'eps = 2 at the tip −2',
  { kind: 'mandelbrot', centerRe: '-2', centerIm: '0', width: '1e-20', pixelsX: 8, pixelsY: 6, eps: 2, m: 3000 },
]);
views.push([
  'Julia on a repelling periodic point',
  {
    kind: 'julia',
    cRe: '-0.125',
    cIm: '0.75',
    centerRe: '1.27894977102584128564821947347562762195847683',
    centerIm: '-0.481417434022917961126637169048714012428412906',
    width: '1e-20',
    pixelsX: 8,
    pixelsY: 6,
    eps: 2,
    m: 3000,
  },
]);
for (const width of ['1e-165', '1e-330'])
  views.push([
    `Julia c = i around 0, ${width}`,
    { kind: 'julia', cRe: '0', cIm: '1', centerRe: '0', centerIm: '0', width, pixelsX: 9, pixelsY: 7, eps: 2, m: 3000 },
  ]);

/** Σ (k + 1) of a frame's counts. */
const iterationsOf = (c: Uint32Array) => c.reduce((s, k) => s + k + 1, 0);

describe('deep views with BLA: the counts of step-by-step perturbation', () => {
  it.each(views)('%s: bla: false gives the same counts as the default (BLA on)', (_name, v) => {
    const ref = deepReference(v);
    const stats = { skipped: 0 };
    const on = renderDeep(v, ref, undefined, stats);
    const off = renderDeep({ ...v, bla: false }, ref);
    expect(Array.from(on)).toEqual(Array.from(off));
    expect(stats.skipped).toBeLessThan(iterationsOf(on));
  });

  it('at depth most iterations are jumped (and none with bla: false)', () => {
    for (const [name, v] of views.filter(([n]) => /1e-100|1e-400/.test(n))) {
      const ref = deepReference(v);
      const on = { skipped: 0 },
        off = { skipped: 0 };
      const counts = renderDeep(v, ref, undefined, on);
      renderDeep({ ...v, bla: false }, ref, undefined, off);
      expect(on.skipped / iterationsOf(counts), name).toBeGreaterThan(0.4);
      expect(off.skipped).toBe(0);
    }
  });

  it('a view whose table has no valid step anywhere (the tip −2: |Z_n| = 2 from n = 1) runs the step loop, without a table', () => {
    const tip = views.find(([name]) => name.startsWith('eps = 2 at the tip'))![1];
    const c = views.find(([name]) => name === 'c = i, 1e-100')![1];
    expect(tableFor(prepareDeep(tip), deepReference(tip))).toBeNull();
    expect(tableFor(prepareDeep(c), deepReference(c))).not.toBeNull();
    expect(tableFor(prepareDeep({ ...c, bla: false }), deepReference(c))).toBeNull();
  });

  it('a jump never passes m: with m below the pixels’ counts every pixel gets m, as the procedure does', () => {
    const v: DeepView = { ...base, kind: 'mandelbrot', centerRe: M41[0], centerIm: M41[1], width: '1e-100', eps: 100, m: 37 };
    const counts = renderDeep(v);
    expect(new Set(counts)).toEqual(new Set([37]));
    expect(exactPixel(v, 3, 4, deepBits(v) + 64)).toBe(37);
  });
});

describe('the BLA table', () => {
  const v: DeepView = { ...base, kind: 'mandelbrot', centerRe: M41[0], centerIm: M41[1], width: '1e-100', eps: 100, m: 1500 };
  const ref = deepReference(v);
  const last = ref.length - 1;
  const T = escapeThreshold(v.eps);
  const t = buildBla(ref.orbit, ref.orbit, last, T, true, 1e-100);

  it('level 0 is one step (A = 2Z_n, B = 1), level L the product of 2^L of them (A = Π 2Z, B = Σ of the tails)', () => {
    expect(t.levels[0].length).toBe(5 * last);
    expect([t.levels[0][5 * 3], t.levels[0][5 * 3 + 1], t.levels[0][5 * 3 + 2]]).toEqual([2 * ref.orbit[6], 2 * ref.orbit[7], 1]);
    // level 3, entry 2: steps 16 … 23, δ_24 = A δ_16 + B δc with A = Π 2Z_j, B = Σ_j Π_{i>j} 2Z_i
    let ar = 1,
      ai = 0,
      br = 0,
      bi = 0;
    for (let j = 16; j < 24; j++) {
      const zr = 2 * ref.orbit[2 * j],
        zi = 2 * ref.orbit[2 * j + 1];
      [ar, ai] = [zr * ar - zi * ai, zr * ai + zi * ar];
      [br, bi] = [zr * br - zi * bi + 1, zr * bi + zi * br];
    }
    const e = 5 * 2,
      L3 = t.levels[3];
    for (const [got, want] of [
      [L3[e], ar],
      [L3[e + 1], ai],
      [L3[e + 2], br],
      [L3[e + 3], bi],
    ])
      expect(Math.abs(got - want)).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.hypot(ar, ai, br, bi)));
  });

  it('radii: a merged step is valid for no more than its first half; 0 where Z_n is 0 or comes near eps', () => {
    for (let L = 1; L < t.levels.length; L++)
      for (let i = 0; 5 * i < t.levels[L].length; i++) expect(t.levels[L][5 * i + 4]).toBeLessThanOrEqual(t.levels[L - 1][10 * i + 4]);
    expect(t.levels[0][4]).toBe(0); // Z_0 = 0
    for (let n = 0; n < last; n++) {
      const z2 = ref.orbit[2 * n] ** 2 + ref.orbit[2 * n + 1] ** 2;
      if (z2 >= T * (1 - 2 ** -20)) expect(t.levels[0][5 * n + 4]).toBe(0);
      else expect(Math.sqrt(t.levels[0][5 * n + 4])).toBeLessThanOrEqual(2 ** -53 * Math.sqrt(z2));
    }
  });

  it('its reach is the largest radius of level 0: a delta at least that large jumps nowhere (the step loop goes on)', () => {
    let most = 0;
    for (let n = 0; n < last; n++) most = Math.max(most, t.levels[0][5 * n + 4]);
    expect(most).toBeGreaterThan(0);
    expect(t.reach2).toBe(most);
    for (let L = 1; L < t.levels.length; L++)
      for (let i = 0; 5 * i < t.levels[L].length; i++) expect(t.levels[L][5 * i + 4]).toBeLessThanOrEqual(t.reach2);
  });
});
