import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseNumber, isDecimal, decimalPoint, formatLimit } from '../../../src/formats/number.ts';

describe('the one number parser', () => {
  it('reads plain decimal and exponent numbers as Number() does', () => {
    for (const [t, v] of [
      ['12', 12],
      ['-0.5', -0.5],
      ['+.5', 0.5],
      ['5.', 5],
      ['1e-3', 1e-3],
      ['2E4', 2e4],
      ['  7  ', 7],
    ] as const)
      expect(parseNumber(t)).toBe(v);
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        expect(parseNumber(String(x))).toBe(x + 0);
      }),
    );
  });

  it('refuses everything Number() would take that is not written as a decimal number', () => {
    for (const t of ['', ' ', '.', '-', 'e3', '0x10', 'Infinity', '-Infinity', 'NaN', '1_0', '1 0', '1e', '1e+', '3,5', '1e400', '0b1'])
      expect(parseNumber(t), t).toBeNull();
    expect(isDecimal('1e400')).toBe(true); // written as a number, but not finite
    expect(isDecimal(' 1')).toBe(false);
  });

  it('takes a decimal comma only when asked (a field), never in a list or a link', () => {
    expect(parseNumber('3,5', { decimalComma: true })).toBe(3.5);
    expect(parseNumber('-,5', { decimalComma: true })).toBe(-0.5);
    expect(parseNumber('3,5,1', { decimalComma: true })).toBeNull();
    expect(parseNumber('3.5,1', { decimalComma: true })).toBeNull();
    expect(decimalPoint('1,2.3')).toBe('1,2.3');
  });

  it('writes range bounds as people do', () => {
    expect(formatLimit(1e6)).toBe('1e6');
    expect(formatLimit(-1e6)).toBe('-1e6');
    expect(formatLimit(399)).toBe('399');
  });
});
