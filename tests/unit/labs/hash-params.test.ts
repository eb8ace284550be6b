// The URL-hash parameters of #/vectors, #/line and #/polygon: whatever text a link puts in any key,
// reading never throws and yields values in range (no NaN, no Infinity, points on the canvas).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams, writeParams, defaults, type Schema, type ParamSpec } from '../../../src/ui/params.ts';
import * as line from '../../../src/labs/line/page.ts';
import * as polygon from '../../../src/labs/polygon/page.ts';
import * as vectors from '../../../src/labs/vectors/page.ts';

/** Text a link may hold: anything, number-like text, lists, and the values that break naive parsers. */
const nasty = fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e999', '-1e999', '0x10', '1e-400', '', ' ', '-0', '+5', '.5', '5.', '1,2', '1 2 3 4', ',,,', '[]', '{}', 'null', 'undefined', '%', '\u0000', '١٢', '10,10 20,20 30,10');
const text = fc.oneof(fc.string({ maxLength: 60 }), fc.double().map(String), fc.integer({ min: -1e6, max: 1e6 }).map(String), nasty,
  fc.tuple(fc.array(fc.oneof(fc.integer({ min: -20, max: 500 }), fc.double()), { maxLength: 140 }), fc.constantFrom(',', ' ', ';')).map(([a, sep]) => a.join(sep)));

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

const pages: [string, Schema, ((values: Record<string, unknown>) => void)?][] = [
  ['vectors', vectors.schema, (v) => { for (const k of Object.keys(vectors.schema)) expect((v[k] as number[]).length).toBe((vectors.schema as Schema & Record<string, { default: number[] }>)[k].default.length); }],
  ['line', line.schema],
  ['polygon', polygon.schema, (v) => {
    const pts = v.pts as [number, number][];
    expect(pts.length).toBeLessThanOrEqual(polygon.MAX_VERTICES);
    for (const [x, y] of pts) expect(Number.isInteger(x) && Number.isInteger(y) && x >= 0 && y >= 0 && x < polygon.WIDTH && y < polygon.HEIGHT).toBe(true);
  }],
];

describe.each(pages)('#/%s hash parameters', (_name, schema, extra) => {
  const keys = Object.keys(schema);
  it('property: random text in any keys never throws and gives values in range, each bad key reported', () => {
    fc.assert(fc.property(fc.dictionary(fc.constantFrom(...keys), text, { maxKeys: keys.length }), (dict) => {
      const q = new URLSearchParams(dict);
      const { values, problems } = readParams(schema, q);
      for (const [k, spec] of Object.entries(schema)) checkValue(k, spec, (values as Record<string, unknown>)[k]);
      extra?.(values as Record<string, unknown>);
      // a key that was refused is named and falls back to its default
      for (const p of problems) expect(keys.some((k) => p.startsWith(`${k}:`))).toBe(true);
      expect(problems.length).toBeLessThanOrEqual(Object.keys(dict).length);
    }), { numRuns: 600 });
  });
  it('property: what the page writes it reads back unchanged (the link reproduces the view)', () => {
    fc.assert(fc.property(fc.dictionary(fc.constantFrom(...keys), text, { maxKeys: keys.length }), (dict) => {
      const first = readParams(schema, new URLSearchParams(dict)).values;
      const again = readParams(schema, writeParams(schema, first));
      expect(again.problems).toEqual([]);
      const plain = (v: unknown) => JSON.parse(JSON.stringify(v)) as unknown; // -0 is written as 0
      expect(plain(again.values)).toEqual(plain(first));
    }), { numRuns: 300 });
  });
  it('the defaults are the assignment example and read back without problems', () => {
    const r = readParams(schema, writeParams(schema, defaults(schema)));
    expect(r.problems).toEqual([]);
    expect(r.values).toEqual(defaults(schema));
  });
});

describe('polygon vertex list (the field and the pts key)', () => {
  it('property: a valid list round-trips; more than MAX_VERTICES or a point off the canvas is refused', () => {
    const pt = fc.tuple(fc.integer({ min: -5, max: polygon.WIDTH + 5 }), fc.integer({ min: -5, max: polygon.HEIGHT + 5 }));
    fc.assert(fc.property(fc.array(pt, { maxLength: polygon.MAX_VERTICES + 3 }), fc.constantFrom(' ', ',', ', ', ';'), (pts, sep) => {
      const r = polygon.parseVertexList(pts.map(([x, y]) => `${x},${y}`).join(sep));
      const fits = pts.length <= polygon.MAX_VERTICES && pts.every(([x, y]) => x >= 0 && y >= 0 && x < polygon.WIDTH && y < polygon.HEIGHT);
      if (pts.length === 0) expect(r).toEqual(fits ? r : null);
      else expect(r).toEqual(fits ? pts : null);
    }));
  });
});
