import { describe, it, expect } from 'vitest';
import { parseDecimal, formatDecimal, formatFixed, toFixed, precisionBits, DecimalError } from '../../../src/fractal/deep/index.ts';
import { fixedToNumber } from '../../../src/fractal/deep/reference.ts';
import { ldexp, normalizeFE, exponentOf } from '../../../src/fractal/deep/floatexp.ts';

describe('decimal strings', () => {
  it('reads plain and exponent forms exactly', () => {
    expect(parseDecimal('-0.743643887037158704752191506114774')).toEqual({ mant: -743643887037158704752191506114774n, exp: -33 });
    expect(parseDecimal('1.5e-87')).toEqual({ mant: 15n, exp: -88 });
    expect(parseDecimal('3.2E-100')).toEqual({ mant: 32n, exp: -101 });
    expect(parseDecimal('+12.500')).toEqual({ mant: 125n, exp: -1 });
    expect(parseDecimal('.5')).toEqual({ mant: 5n, exp: -1 });
    expect(parseDecimal('7.')).toEqual({ mant: 7n, exp: 0 });
    expect(parseDecimal('-0')).toEqual({ mant: 0n, exp: 0 });
    expect(parseDecimal('100')).toEqual({ mant: 1n, exp: 2 });
  });

  it.each(['', ' ', '1e', 'e5', '1.2.3', '--1', '+-1', '0x10', '1,5', 'Infinity', 'NaN', '1e-5x', '1 2', '.', '1e+', '٣'])(
    'refuses %j with a message naming the number',
    (s) => {
      expect(() => parseDecimal(s, 'the width')).toThrow(DecimalError);
      expect(() => parseDecimal(s, 'the width')).toThrow(/the width must be a decimal number/);
    },
  );

  it('refuses absurd lengths and exponents', () => {
    expect(() => parseDecimal('1'.repeat(20001))).toThrow(/more than 20000 digits/);
    expect(() => parseDecimal('1e12345678901')).toThrow(/the number's exponent is out of range/);
  });

  it('bounds the text and the exponent; a message quotes at most a short prefix', () => {
    const zeros = '0.' + '0'.repeat(100000) + '1';
    const err = (s: string) => {
      try {
        parseDecimal(s, 'the width');
      } catch (e) {
        return (e as Error).message;
      }
      return '';
    };
    expect(err(zeros)).toMatch(/^the width is 100003 characters long/);
    expect(err(zeros).length).toBeLessThan(200);
    expect(err('x'.repeat(100000)).length).toBeLessThan(200);
    expect(err('x'.repeat(10000))).toContain('not "xxxxxxxxxxxxxxxxxxxxxxxx… (10000 characters)"');
    // an exponent of any reasonable size is read; the view's own limits then speak (deepViewProblem)
    expect(parseDecimal('1e-9999999')).toEqual({ mant: 1n, exp: -9999999 });
    expect(err('1e-12345678901')).toMatch(/^the width's exponent is out of range/);
  });

  it('formats back to strings that read back the same', () => {
    for (const s of ['-0.743643887037158704752191506114774', '1.5e-87', '3.2e-100', '42', '-0.00125', '1e+30', '12345.678'])
      expect(parseDecimal(formatDecimal(parseDecimal(s)))).toEqual(parseDecimal(s));
    expect(formatDecimal(parseDecimal('3.2E-100'))).toBe('3.2e-100');
    expect(formatDecimal(parseDecimal('-0.00125'))).toBe('-0.00125');
    expect(formatDecimal(parseDecimal('0.123456789'), 3)).toBe('0.123');
    expect(formatDecimal(parseDecimal('9.9996e-50'), 4)).toBe('1e-49');
  });

  it('fixed point: toFixed rounds to nearest, formatFixed gives the significant digits asked for', () => {
    expect(toFixed(parseDecimal('1.5'), 4)).toBe(24n);
    expect(toFixed(parseDecimal('-0.03125'), 5)).toBe(-1n);
    expect(toFixed(parseDecimal('0.1'), 3)).toBe(1n); // 0.8 → 1
    expect(toFixed(parseDecimal('2e3'), 1)).toBe(4000n);
    const bits = 400;
    const x = toFixed(parseDecimal('-0.743643887037158704752191506114774'), bits);
    expect(formatFixed(x, bits, 33)).toBe('-0.743643887037158704752191506114774');
    expect(formatFixed(x, bits, 5)).toBe('-0.74364');
    expect(formatFixed(toFixed(parseDecimal('1.5e-87'), bits), bits, 10)).toBe('1.5e-87');
    expect(formatFixed(toFixed(parseDecimal('-99.99996'), bits), bits, 6)).toBe('-100');
    expect(formatFixed(0n, bits)).toBe('0');
    expect(fixedToNumber(x, bits)).toBe(Number('-0.743643887037158704752191506114774'));
    expect(fixedToNumber(toFixed(parseDecimal('3e-200'), 1400), 1400)).toBe(3e-200);
  });

  it('precision: −log2(width / pixels) + 64, at least 128', () => {
    expect(precisionBits(parseDecimal('1e-100'), 1000)).toBe(Math.ceil(100 * Math.log2(10) + Math.log2(1000)) + 64);
    expect(precisionBits(parseDecimal('1'), 10)).toBe(128);
  });

  it('floatexp helpers: ldexp past the double range, exponents exact at powers of two', () => {
    expect(ldexp(1, -1074)).toBe(5e-324);
    expect(ldexp(3 * 2 ** 1000, -2000)).toBe(3 * 2 ** -1000);
    expect(ldexp(3 * 2 ** -1000, 2000)).toBe(3 * 2 ** 1000);
    expect(ldexp(1, 1024)).toBe(Infinity);
    expect(exponentOf(1)).toBe(0);
    expect(exponentOf(2 ** -1000)).toBe(-1000);
    expect(exponentOf(0.999999999999)).toBe(-1);
    expect(normalizeFE(12, 5)).toEqual({ m: 1.5, e: 8 });
  });
});
