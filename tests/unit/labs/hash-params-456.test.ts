// The URL-hash parameters of #/body, #/projection and #/bezier: whatever text a link puts in any
// key, reading never throws and yields values in range (no NaN, no Infinity), and what the page
// writes reads back unchanged.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams, writeParams, defaults, type Schema, type ParamSpec } from '../../../src/ui/params.ts';
import * as body from '../../../src/labs/body/page.ts';
import * as projection from '../../../src/labs/projection/page.ts';
import * as bezier from '../../../src/labs/bezier/page.ts';
import { MAX_POINTS, MIN_POINTS } from '../../../src/labs/bezier/params.ts';

const nasty = fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e999', '-1e999', '0x10', '1e-400', '', ' ', '-0', '+5', '.5', '5.', '1,2', '1 2 3 4', ',,,', ';;', '1,2;3', '[]', '{}', 'null', 'undefined', '%', '\u0000', '١٢', 'centre', 'file', 'cube', 'bunny', 'true', 'false', '1,1,3', '0,0,0;1,1,1');
const nums = fc.array(fc.oneof(fc.integer({ min: -20, max: 500 }), fc.double()), { maxLength: 40 });
const text = fc.oneof(fc.string({ maxLength: 60 }), fc.double().map(String), fc.integer({ min: -1e6, max: 1e6 }).map(String), nasty,
  fc.tuple(nums, fc.constantFrom(',', ' ', ';')).map(([a, sep]) => a.join(sep)),
  // point lists "x,y,z;x,y,z" with garbage mixed in
  fc.array(fc.tuple(nums.map((a) => a.slice(0, 3).join(',')), fc.boolean()), { maxLength: 120 }).map((g) => g.map(([s, bad]) => (bad ? s + 'x' : s)).join(';')));

function checkValue(key: string, spec: ParamSpec, v: unknown): void {
  switch (spec.type) {
    case 'number':
      expect(typeof v === 'number' && Number.isFinite(v), `${key} = ${String(v)}`).toBe(true);
      if (spec.int) expect(Number.isInteger(v), key).toBe(true);
      if (spec.min !== undefined) expect(v as number).toBeGreaterThanOrEqual(spec.min);
      if (spec.max !== undefined) expect(v as number).toBeLessThanOrEqual(spec.max);
      break;
    case 'bool': expect(typeof v).toBe('boolean'); break;
    case 'enum': expect(spec.options).toContain(v); break;
    case 'string': expect(typeof v).toBe('string'); break;
    case 'custom': {
      const flat = (Array.isArray(v) ? v.flat(3) : [v]) as unknown[];
      for (const x of flat) expect(typeof x === 'number' && Number.isFinite(x), `${key} holds ${String(x)}`).toBe(true);
    }
  }
}

const triple = (v: unknown) => { expect(Array.isArray(v) && v.length === 3).toBe(true); };
const pages: [string, Schema, (values: Record<string, unknown>) => void][] = [
  ['body', body.schema, (v) => { const t = v.test as number[]; expect(t.length === 0 || t.length === 3).toBe(true); }],
  ['projection', projection.schema, (v) => {
    triple(v.eye); triple(v.gaze);
    const poly = v.poly as number[];
    expect(poly.length % 3 === 0 && poly.length >= 9 && poly.length <= 3000).toBe(true);
  }],
  ['bezier', bezier.schema as Schema, (v) => {
    triple(v.eye); triple(v.gaze);
    const pts = v.pts as number[][];
    expect(pts.length).toBeGreaterThanOrEqual(MIN_POINTS);
    expect(pts.length).toBeLessThanOrEqual(MAX_POINTS);
    for (const q of pts) expect(q).toHaveLength(3);
  }],
];

describe.each(pages)('#/%s hash parameters', (_name, schema, extra) => {
  const keys = Object.keys(schema);
  it('property: random text in any keys never throws, gives finite values in range, each bad key reported', () => {
    fc.assert(fc.property(fc.dictionary(fc.constantFrom(...keys), text, { maxKeys: keys.length }), (dict) => {
      const { values, problems } = readParams(schema, new URLSearchParams(dict));
      for (const [k, spec] of Object.entries(schema)) checkValue(k, spec, (values as Record<string, unknown>)[k]);
      extra(values as Record<string, unknown>);
      for (const p of problems) expect(keys.some((k) => p.startsWith(`${k}:`))).toBe(true);
      expect(problems.length).toBeLessThanOrEqual(Object.keys(dict).length);
    }), { numRuns: 300 });
  });
  it('property: what the page writes it reads back unchanged (the link reproduces the view)', () => {
    fc.assert(fc.property(fc.dictionary(fc.constantFrom(...keys), text, { maxKeys: keys.length }), (dict) => {
      const first = readParams(schema, new URLSearchParams(dict)).values;
      const again = readParams(schema, writeParams(schema, first));
      expect(again.problems).toEqual([]);
      const plain = (v: unknown) => JSON.parse(JSON.stringify(v)) as unknown;
      expect(plain(again.values)).toEqual(plain(first));
    }), { numRuns: 300 });
  });
  it('the defaults read back without problems', () => {
    const r = readParams(schema, writeParams(schema, defaults(schema)));
    expect(r.problems).toEqual([]);
    expect(r.values).toEqual(defaults(schema));
  });
});

describe('#/bezier pts in the link', () => {
  it('keeps 4 decimals as it writes them and refuses coordinates beyond ±1e6', async () => {
    const { parsePoints, formatPoints, MAX_COORD } = await import('../../../src/labs/bezier/params.ts');
    expect(parsePoints('0.123456,0,-0.00001;1,1,1')).toEqual([[0.1235, 0, 0], [1, 1, 1]]);
    expect(parsePoints(`${MAX_COORD * 10},0,0;0,0,0`)).toBeNull();
    const p = parsePoints('5e-324,0;1e6,-1e6,2')!;
    expect(parsePoints(formatPoints(p))).toEqual(p);
  });
});
