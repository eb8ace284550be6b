import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams, writeParams, type Schema } from '../../../src/formats/params.ts';
import { parseNumber } from '../../../src/formats/number.ts';
import { numberListParam, parseNumberList } from '../../../src/formats/numlist.ts';
import { parseHash } from '../../../src/app/router.ts';

const schema = {
  x1: { type: 'number', default: 10, int: true, min: -1000, max: 1000 },
  scale: { type: 'number', default: 1.5 },
  grid: { type: 'bool', default: false },
  mode: { type: 'enum', default: 'int', options: ['int', 'float'] },
  pts: numberListParam([1, 2, 3]),
} satisfies Schema;

describe('URL hash parameters', () => {
  it('parse the route and the query of a hash', () => {
    const r = parseHash('#/line?x1=10&y1=20');
    expect(r.path).toBe('line');
    expect(r.query.get('y1')).toBe('20');
    expect(parseHash('').path).toBe('');
    expect(parseHash('#/').path).toBe('');
  });
  it('read valid values', () => {
    const { values, problems } = readParams(schema, new URLSearchParams('x1=-5&scale=2e-1&grid=1&mode=float&pts=4,5,6'));
    expect(problems).toEqual([]);
    expect(values).toEqual({ x1: -5, scale: 0.2, grid: true, mode: 'float', pts: [4, 5, 6] });
  });
  it('bad values fall back to the defaults, each named in a problem', () => {
    const { values, problems } = readParams(schema, new URLSearchParams('x1=1.5&scale=abc&grid=maybe&mode=x&pts=1,2'));
    expect(values).toEqual({ x1: 10, scale: 1.5, grid: false, mode: 'int', pts: [1, 2, 3] });
    expect(problems).toHaveLength(5);
    expect(problems[0]).toMatch(/^x1:/);
  });
  it('out-of-range numbers are refused', () => {
    expect(readParams(schema, new URLSearchParams('x1=5000')).values.x1).toBe(10);
  });
  it('write then read gives the same values', () => {
    const v = { x1: 3, scale: -0.25, grid: true, mode: 'float', pts: [0.5, -1, 1e3] };
    expect(readParams(schema, writeParams(schema, v)).values).toEqual(v);
  });
  it('never yields NaN or Infinity, whatever the query (property)', () =>
    fc.assert(
      fc.property(fc.dictionary(fc.constantFrom('x1', 'scale', 'grid', 'mode', 'pts', 'other'), fc.string()), (d) => {
        const { values } = readParams(schema, new URLSearchParams(d));
        for (const v of [values.x1, values.scale, ...values.pts]) expect(Number.isFinite(v)).toBe(true);
      }),
      { numRuns: 500 },
    ));
  it('parseNumber is strict', () => {
    expect(parseNumber('12')).toBe(12);
    expect(parseNumber(' -1.5e2 ')).toBe(-150);
    for (const bad of ['', '1,5', '0x10', 'Infinity', 'NaN', '1e999', '12px', '--1']) expect(parseNumber(bad)).toBeNull();
  });
  it('number lists take commas or spaces and an exact count', () => {
    expect(parseNumberList('1, 2 3')).toEqual([1, 2, 3]);
    expect(parseNumberList('1,2', 3)).toBeNull();
    expect(parseNumberList('1,a')).toBeNull();
  });
  it('a decimal comma in a link’s single number is refused with a hint (links are written with "."; a comma separates list items)', () => {
    const { values, problems } = readParams(schema, new URLSearchParams('scale=3,5&pts=1,2,3'));
    expect(values.scale).toBe(1.5);
    expect(values.pts).toEqual([1, 2, 3]);
    expect(problems).toEqual(['scale: "3,5" is not a number (a link writes the decimal point as ".": 3.5); using the default']);
    expect(parseNumber('3,5')).toBeNull(); // the CLI and number lists keep their meaning of ","
  });
  it('a number list can say which range its numbers must keep, and names it when refused', () => {
    const s2 = { v: numberListParam([1, 2, 3], 1e6) } satisfies Schema;
    expect(readParams(s2, new URLSearchParams('v=1e6,-1e6,0')).values.v).toEqual([1e6, -1e6, 0]);
    const r = readParams(s2, new URLSearchParams('v=1e308,1e308,1e308'));
    expect(r.values.v).toEqual([1, 2, 3]);
    expect(r.problems).toEqual(['v: "1e308,1e308,1e308" has a number beyond ±1e6; using the default']);
    expect(readParams(s2, new URLSearchParams('v=1,2')).problems).toEqual([
      'v: "1,2" cannot be read (it needs 3 numbers); using the default',
    ]);
  });
});
