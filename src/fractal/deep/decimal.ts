// Exact decimal strings for deep views (lab 8 past float64): a centre such as
// "-0.743643887037158704752191506114774" or a width such as "3.2e-100" is read exactly, as an
// integer mantissa and a power of ten, and turned into BigInt fixed point (value · 2^bits) when
// the reference orbit needs it. Nothing here rounds through a double.

/** An exact decimal: mant · 10^exp. */
export interface Decimal {
  mant: bigint;
  exp: number;
}

/** Digits past which a decimal is refused: far beyond any zoom that fits in memory. */
export const MAX_DECIMAL_DIGITS = 20000;
/** Characters past which a decimal's text is refused before it is read (the digits, a sign, a point, an exponent, some zeros). */
const MAX_DECIMAL_TEXT = MAX_DECIMAL_DIGITS + 100;
/** Largest |exponent| read (the value's power of ten stays an exact integer; views bound it far tighter). */
const MAX_DECIMAL_EXPONENT = 999_999_999;
const DECIMAL_RE = /^([+-]?)(\d+(?:\.\d*)?|\.\d+)(?:[eE]([+-]?\d+))?$/;

/** Thrown for a string that is not a plain decimal number. */
export class DecimalError extends Error {}

/** A value for a message: itself when short, else its first characters and its length. */
export function quoteValue(text: string): string {
  const s = String(text);
  return s.length <= 40 ? s : `${s.slice(0, 24)}… (${s.length} characters)`;
}

/**
 * Reads "−1.25", "1.5e-87", "3.2E-100", ".5", "7." exactly. Refuses anything else (hex, "1e",
 * "Infinity", "NaN", spaces, commas, two signs), more than MAX_DECIMAL_DIGITS digits, a text longer
 * than MAX_DECIMAL_TEXT and an exponent beyond MAX_DECIMAL_EXPONENT, with a message saying what was
 * wrong that quotes at most a short prefix of the text.
 */
export function parseDecimal(text: string, what = 'the number'): Decimal {
  const s = String(text).trim();
  if (s.length > MAX_DECIMAL_TEXT)
    throw new DecimalError(`${what} is ${s.length} characters long: a decimal here has at most ${MAX_DECIMAL_DIGITS} digits`);
  const m = DECIMAL_RE.exec(s);
  if (!m)
    throw new DecimalError(
      `${what} must be a decimal number such as -0.7436438870371587 or 1.5e-87 (digits, one optional point, an optional exponent), not "${quoteValue(text)}"`,
    );
  const [, sign, body, expText] = m;
  const dot = body.indexOf('.');
  const intPart = dot < 0 ? body : body.slice(0, dot);
  const fracPart = dot < 0 ? '' : body.slice(dot + 1);
  const digits = (intPart + fracPart).replace(/^0+(?=\d)/, '');
  if (digits.length > MAX_DECIMAL_DIGITS) throw new DecimalError(`${what} has more than ${MAX_DECIMAL_DIGITS} digits`);
  const written = expText ? Number(expText) : 0;
  if (!(Math.abs(written) <= MAX_DECIMAL_EXPONENT))
    throw new DecimalError(`${what}'s exponent is out of range (at most ${MAX_DECIMAL_EXPONENT} either way), in "${quoteValue(s)}"`);
  const exp = written - fracPart.length;
  let mant = BigInt(digits);
  if (sign === '-') mant = -mant;
  return normalize({ mant, exp });
}

/** The same value with trailing zeros of the mantissa moved into the exponent (0 is 0·10^0). */
function normalize(d: Decimal): Decimal {
  if (d.mant === 0n) return { mant: 0n, exp: 0 };
  let { mant, exp } = d;
  while (mant % 10n === 0n) {
    mant /= 10n;
    exp++;
  }
  return { mant, exp };
}

/** log2(10). */
export const LOG2_10 = Math.log2(10);

export function pow10(n: number): bigint {
  return 10n ** BigInt(n);
}

/** Integer division rounding to nearest, ties away from zero. */
export function divRound(a: bigint, b: bigint): bigint {
  if (b < 0n) {
    a = -a;
    b = -b;
  }
  const q = a / b,
    r = a - q * b;
  if (2n * (r < 0n ? -r : r) >= b) return a < 0n ? q - 1n : q + 1n;
  return q;
}

/** round(d · 2^bits): the fixed-point value with `bits` fractional bits. */
export function toFixed(d: Decimal, bits: number): bigint {
  if (d.exp >= 0) return (d.mant * pow10(d.exp)) << BigInt(bits);
  return divRound(d.mant << BigInt(bits), pow10(-d.exp));
}

/** The nearest double to a decimal (good to the last bit for everyday sizes; for display and float views). */
export function decimalToNumber(d: Decimal): number {
  return Number(`${d.mant}e${d.exp}`);
}

/** log2 |d| (approximate, for sizes and precisions; −Infinity for 0). */
export function log2Abs(d: Decimal): number {
  if (d.mant === 0n) return -Infinity;
  const s = (d.mant < 0n ? -d.mant : d.mant).toString();
  const lead = Number(s.slice(0, 17)) / 10 ** (Math.min(17, s.length) - 1);
  return Math.log2(lead) + (s.length - 1 + d.exp) * LOG2_10;
}

/** The decimal string of a rational num/den, rounded to `fracDigits` digits after the point (exact when it terminates). */
export function formatRational(num: bigint, den: bigint, fracDigits: number): string {
  if (den < 0n) {
    num = -num;
    den = -den;
  }
  const scaled = divRound(num * pow10(fracDigits), den);
  return formatDecimal(normalize({ mant: scaled, exp: -fracDigits }));
}

/**
 * A decimal as a string that parseDecimal reads back to the same value: plain notation
 * ("-0.00123", "42") while the exponent is modest, else one digit before the point and an
 * exponent ("1.5e-87"). With `sigDigits` the value is first rounded to that many significant digits.
 */
export function formatDecimal(d: Decimal, sigDigits?: number): string {
  let { mant, exp } = normalize(d);
  if (mant === 0n) return '0';
  const neg = mant < 0n;
  let digits = (neg ? -mant : mant).toString();
  if (sigDigits !== undefined && sigDigits >= 1 && digits.length > sigDigits) {
    const drop = digits.length - sigDigits;
    const r = divRound(neg ? -mant : mant, pow10(drop));
    ({ mant, exp } = normalize({ mant: r, exp: exp + drop }));
    digits = mant.toString();
  }
  const sign = neg ? '-' : '';
  const point = digits.length + exp; // digits before the decimal point
  if (exp >= 0 && point <= 21) return sign + digits + '0'.repeat(exp);
  if (exp < 0 && point > 0) return sign + digits.slice(0, point) + '.' + digits.slice(point);
  if (exp < 0 && point > -6) return sign + '0.' + '0'.repeat(-point) + digits;
  const e = point - 1;
  return sign + digits[0] + (digits.length > 1 ? '.' + digits.slice(1) : '') + 'e' + (e < 0 ? '-' : '+') + Math.abs(e);
}

/** A fixed-point value (value / 2^bits) as a decimal string with `sigDigits` significant digits. */
export function formatFixed(value: bigint, bits: number, sigDigits = 20): string {
  if (value === 0n) return '0';
  const neg = value < 0n;
  const a = neg ? -value : value;
  // e10 ≈ floor(log10(a / 2^bits)); then digits = round(a · 10^(sig − 1 − e10) / 2^bits)
  const log10 = (a.toString(2).length - bits) * Math.log10(2);
  let e10 = Math.floor(log10);
  for (let attempt = 0; attempt < 3; attempt++) {
    const k = sigDigits - 1 - e10;
    const scaled = k >= 0 ? divRound(a * pow10(k), 1n << BigInt(bits)) : divRound(a, pow10(-k) << BigInt(bits));
    const len = scaled.toString().length;
    if (len === sigDigits + 1 && scaled !== pow10(sigDigits)) e10++;
    else if (len < sigDigits) e10--;
    else return formatDecimal({ mant: neg ? -scaled : scaled, exp: -k });
  }
  throw new Error('formatFixed: no stable exponent'); // unreachable for a nonzero value
}

/**
 * The fractional bits a view needs: enough to resolve its pixel step (width / pixels) with 64 guard
 * bits below it, and at least 64 + 64. bits ≈ −log2(width / pixels) + 64.
 */
export function precisionBits(width: Decimal, pixels: number): number {
  const stepLog2 = log2Abs(width) - Math.log2(Math.max(1, pixels));
  return Math.max(128, Math.ceil(-stepLog2) + 64);
}
