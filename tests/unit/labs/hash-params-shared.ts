// What every page's URL-hash parameters must do, checked by property tests in hash-params*.test.ts:
// whatever text a link puts in any key, reading never throws and yields values in range (no NaN,
// no Infinity), each refused key is named in a problem, what the page writes reads back unchanged,
// and the defaults read back without problems.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams, writeParams, defaults, type Schema, type ParamSpec } from '../../../src/formats/params.ts';

/** Text that breaks naive parsers; each test file adds its own page-specific values. */
export const NASTY = [
  'NaN',
  'Infinity',
  '-Infinity',
  '1e999',
  '-1e999',
  '0x10',
  '1e-400',
  '',
  ' ',
  '-0',
  '+5',
  '.5',
  '5.',
  '1,2',
  '1 2 3 4',
  ',,,',
  '[]',
  '{}',
  'null',
  'undefined',
  '%',
  '\u0000',
  '١٢',
];

const finite = (x: unknown) => typeof x === 'number' && Number.isFinite(x);

export function checkValue(key: string, spec: ParamSpec, v: unknown): void {
  switch (spec.type) {
    case 'number':
      expect(finite(v), `${key} = ${String(v)}`).toBe(true);
      if (spec.int) expect(Number.isInteger(v), key).toBe(true);
      if (spec.min !== undefined) expect(v as number).toBeGreaterThanOrEqual(spec.min);
      if (spec.max !== undefined) expect(v as number).toBeLessThanOrEqual(spec.max);
      break;
    case 'bool':
      expect(typeof v).toBe('boolean');
      break;
    case 'enum':
      expect(spec.options).toContain(v);
      break;
    case 'string':
      expect(typeof v).toBe('string');
      break;
    case 'custom':
      // text-valued custom parameters: colours, and the deep views' exact decimals ('' when unset)
      if (typeof v === 'string' && typeof spec.default === 'string' && spec.default.startsWith('#'))
        expect(v, key).toMatch(/^#[0-9a-f]{6}$/);
      else if (typeof v === 'string') expect(v, key).toMatch(/^(|[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?)$/i);
      else for (const x of (Array.isArray(v) ? v.flat(3) : [v]) as unknown[]) expect(finite(x), `${key} holds ${String(x)}`).toBe(true);
  }
}

export type PageParams = [name: string, schema: Schema, extra?: (values: Record<string, unknown>) => void];

export function describeHashParams(pages: PageParams[], text: fc.Arbitrary<string>, runs = 300): void {
  describe.each(pages)('#/%s hash parameters', (_name, schema, extra) => {
    const keys = Object.keys(schema);
    const dicts = fc.dictionary(fc.constantFrom(...keys), text, { maxKeys: keys.length });
    it('property: random text in any keys never throws, gives finite values in range, each bad key reported', () => {
      fc.assert(
        fc.property(dicts, (dict) => {
          const { values, problems } = readParams(schema, new URLSearchParams(dict));
          for (const [k, spec] of Object.entries(schema)) checkValue(k, spec, (values as Record<string, unknown>)[k]);
          extra?.(values as Record<string, unknown>);
          for (const p of problems) expect(keys.some((k) => p.startsWith(`${k}:`))).toBe(true);
          expect(problems.length).toBeLessThanOrEqual(Object.keys(dict).length);
        }),
        { numRuns: runs },
      );
    });
    it('property: what the page writes it reads back unchanged (the link reproduces the view)', () => {
      fc.assert(
        fc.property(dicts, (dict) => {
          const first = readParams(schema, new URLSearchParams(dict)).values;
          const again = readParams(schema, writeParams(schema, first));
          expect(again.problems).toEqual([]);
          const plain = (v: unknown) => JSON.parse(JSON.stringify(v)) as unknown; // -0 is written as 0
          expect(plain(again.values)).toEqual(plain(first));
        }),
        { numRuns: runs },
      );
    });
    it('the defaults read back without problems', () => {
      const r = readParams(schema, writeParams(schema, defaults(schema)));
      expect(r.problems).toEqual([]);
      expect(r.values).toEqual(defaults(schema));
    });
  });
}
