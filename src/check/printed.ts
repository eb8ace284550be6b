// Program output pasted by a student who writes the lab in C++, Python or Java ("Your code",
// paste mode): the pixels and numbers it printed, read into the outcome a check judges.
import type { Json, Outcome } from './types.ts';
import { OUTPUT_LIMIT } from './sandbox-program.ts';

/** Pasted output: one pixel a line, "x y" (or "x, y", "(x, y)"); blank lines and # comments skipped. */
export function parsePixels(text: string): Outcome | { error: string } {
  const pixels: Json[] = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const s = lines[i].replace(/#.*$/, '').trim();
    if (!s) continue;
    const m = /^\(?\s*(-?\d+)\s*[,;\s]\s*(-?\d+)\s*\)?$/.exec(s);
    if (!m) return { error: `line ${i + 1} is not a pixel “x y”: “${s.slice(0, 40)}”` };
    if (pixels.length >= OUTPUT_LIMIT) return { error: `more than ${OUTPUT_LIMIT} pixels` };
    pixels.push([Number(m[1]), Number(m[2])]);
  }
  if (!pixels.length) return { error: 'there is no pixel in it: paste one pixel “x y” a line' };
  return { kind: 'pixels', pixels };
}

/** A number standing alone (not part of a word such as "t1" or of a label such as "1.4.2"), or nan / inf as C, C++, Java and Python print them. */
const NUMBER = /(?<![\w.])([-+]?)(?:(nan|inf(?:inity)?)|(\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?))(?![\w.])/gi;

/** What paste mode's hints say of the numbers' precision. */
export const PRECISION_HINT =
  'Each number is compared within the precision it was printed with (half a unit of its last digit), so the 6 digits of printf("%f"), cout or Python’s "%.6f" are enough.';

/** Every number printed in a console's output, in order; NaN and infinities as the sandbox's markers. */
export function printedNumbers(text: string): Json[] {
  return readPrinted(text).values;
}

/**
 * Every number printed in a console's output with the precision it was printed with: `within[i]`
 * is half a unit of the last digit of number i (of its mantissa's last digit, for 1.5e-07), so that
 * −0.707107 stands for anything in −0.7071075 … −0.7071065. A number printed short is held to the
 * digits the program prints elsewhere: C++'s cout (and %g) drops trailing zeros, so beside
 * 0.707107 a 0.5 is 0.500000, never 0.5 ± 0.05; and a whole number alone (1) is never taken as
 * ± 0.5 but as cout's six significant digits at most. NaN and infinities have no precision (0).
 */
export function readPrinted(text: string): { values: Json[]; within: number[] } {
  const values: Json[] = [];
  const read: { v: number; unit: number; sig: number; fixed: boolean; whole: boolean }[] = [];
  for (const m of text.matchAll(NUMBER)) {
    const sign = m[1] === '-' ? -1 : 1;
    if (m[2]) {
      values.push({ nonFinite: m[2].toLowerCase() === 'nan' ? 'NaN' : sign < 0 ? '-Infinity' : 'Infinity' });
      read.push({ v: NaN, unit: 0, sig: 0, fixed: false, whole: false });
      continue;
    }
    const v = sign * Number(m[3]) + 0;
    const [mantissa, exponent] = m[3].split(/[eE]/);
    const dot = mantissa.indexOf('.');
    const decimals = dot < 0 ? 0 : mantissa.length - dot - 1;
    const sig = mantissa.replace('.', '').replace(/^0+/, '').length;
    values.push(v);
    read.push({
      v,
      unit: Number(exponent ?? 0) - decimals,
      sig,
      fixed: exponent === undefined && dot >= 0,
      whole: exponent === undefined && dot < 0,
    });
  }
  const finest = Math.min(...read.filter((r) => r.fixed).map((r) => r.unit)); // Infinity when no number has a decimal point
  const digits = Math.max(1, ...read.map((r) => r.sig));
  const half = (e: number) => 0.5 * 10 ** e;
  const within = read.map(({ v, unit, fixed, whole }) => {
    if (Number.isNaN(v)) return 0;
    const mag = v === 0 ? -Infinity : Math.floor(Math.log10(Math.abs(v)));
    let own = half(unit);
    if (whole) own = Math.min(own, v === 0 ? 0 : half(mag - 5)); // 1 is 1.00000 at most (cout's 6 digits)
    if (!fixed && !whole) return own; // 1.5e-07: its own digits
    return Math.min(own, Math.max(half(finest), v === 0 ? 0 : half(mag - digits + 1)));
  });
  return { values, within };
}

/** The last `count` numbers of a console's output (the result is printed after what was read in), with their precision. */
export function lastNumbers(text: string, count: number, what: string): Outcome | { error: string } {
  const { values, within } = readPrinted(text);
  if (values.length < count)
    return { error: `Found ${values.length} number${values.length === 1 ? '' : 's'} in the text; ${what} needs ${count}.` };
  return { kind: 'value', value: values.slice(-count), within: within.slice(-count) };
}
