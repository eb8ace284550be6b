// The URL-hash parameters of #/shading and #/fractals: whatever text a link puts in any key,
// reading never throws and yields values in range (no NaN, no Infinity, points and areas within
// the page's limits), each bad key is reported, and what the page writes reads back unchanged.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams } from '../../../src/formats/params.ts';
import { describeHashParams, NASTY, type PageParams } from './hash-params-shared.ts';
import { schema as shading, MAX_SCENE_COORD } from '../../../src/labs/shading/params.ts';
import { schema as fractals, PAGE_MAX_SIDE, MAX_COORD, MAX_EPS } from '../../../src/labs/fractals/params.ts';

const nasty = fc.constantFrom(
  ...NASTY,
  '1e300',
  '1e300,0',
  '-1e300,1e300',
  '2,1',
  '1,1',
  '1,2,3',
  '1e5,0,0',
  '0,0,1e4',
  'file',
  'bunny',
  'phong',
  'off',
  'true',
  'false',
  '#ABCDEF',
  '#abc',
  'abcdef',
  '#gggggg',
  '400x400',
  '0x0',
  '4096x10',
  '10x4096',
  '2048x2048',
  '3.5x2',
  ' 10x10 ',
);
const nums = fc.array(fc.oneof(fc.integer({ min: -20, max: 3000 }), fc.double()), { maxLength: 5 });
const text = fc.oneof(
  fc.string({ maxLength: 40 }),
  fc.double().map(String),
  fc.integer({ min: -1e6, max: 1e6 }).map(String),
  nasty,
  fc.tuple(nums, fc.constantFrom(',', ' ', 'x', ', ')).map(([a, sep]) => a.join(sep)),
);

const pages: PageParams[] = [
  [
    'shading',
    shading,
    (v) => {
      for (const k of ['eye', 'gaze', 'light']) {
        const q = v[k] as number[];
        expect(q).toHaveLength(3);
        for (const x of q) expect(Math.abs(x)).toBeLessThanOrEqual(MAX_SCENE_COORD);
      }
      expect(v.body === 'file' || typeof v.body === 'string').toBe(true);
    },
  ],
  [
    'fractals',
    fractals,
    (v) => {
      for (const k of ['mu', 'mv', 'ju', 'jv']) {
        const [a, b] = v[k] as number[];
        expect(a, k).toBeLessThan(b);
        expect(Number.isFinite(b - a), `${k}: the span is finite`).toBe(true);
        expect(Math.max(Math.abs(a), Math.abs(b))).toBeLessThanOrEqual(MAX_COORD);
      }
      for (const k of ['msize', 'jsize']) {
        const s = v[k] as number[];
        expect(s).toHaveLength(2);
        for (const n of s) {
          expect(Number.isInteger(n)).toBe(true);
          expect(n).toBeGreaterThanOrEqual(1);
          expect(n).toBeLessThanOrEqual(PAGE_MAX_SIDE);
        }
      }
      expect((v.c as number[]).every((x) => Math.abs(x) <= MAX_COORD)).toBe(true);
      for (const k of ['meps', 'jeps']) expect(v[k] as number).toBeLessThanOrEqual(MAX_EPS);
    },
  ],
];

describeHashParams(pages, text, 400);

describe('limits that a link cannot pass', () => {
  it('#/shading refuses an eye beyond the scene limit and keeps the default', () => {
    const r = readParams(shading, new URLSearchParams({ eye: `${MAX_SCENE_COORD * 2},0,0`, light: '1,2,3' }));
    expect(r.values.eye).toEqual(shading.eye.default);
    expect(r.values.light).toEqual([1, 2, 3]);
    expect(r.problems.some((p) => p.startsWith('eye:'))).toBe(true);
  });
  it("#/shading: a link without orient (all links before it) orients faces for display; orient=0 keeps the file's winding", () => {
    expect(readParams(shading, new URLSearchParams({ body: 'file' })).values.orient).toBe(true);
    const r = readParams(shading, new URLSearchParams({ orient: '0' }));
    expect(r.values.orient).toBe(false);
    expect(r.problems).toEqual([]);
  });
  it('#/fractals refuses an area whose span would overflow and a resolution above the page limit', () => {
    const r = readParams(
      fractals,
      new URLSearchParams({ mu: '-1.7e308,1.7e308', msize: `${PAGE_MAX_SIDE + 1}x10`, mm: '1e9', jv: '-1,1' }),
    );
    expect(r.values.mu).toEqual(fractals.mu.default);
    expect(r.values.msize).toEqual(fractals.msize.default);
    expect(r.values.jv).toEqual([-1, 1]);
    expect(r.problems.map((p) => p.split(':')[0]).sort()).toEqual(['mm', 'msize', 'mu']);
  });
});
