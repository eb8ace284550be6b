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

/** Every number printed in a console's output, in order; NaN and infinities as the sandbox's markers. */
export function printedNumbers(text: string): Json[] {
  const out: Json[] = [];
  for (const m of text.matchAll(NUMBER)) {
    const sign = m[1] === '-' ? -1 : 1;
    if (m[2]) out.push({ nonFinite: m[2].toLowerCase() === 'nan' ? 'NaN' : sign < 0 ? '-Infinity' : 'Infinity' });
    else out.push(sign * Number(m[3]) + 0);
  }
  return out;
}

/** The last `count` numbers of a console's output (the result is printed after what was read in). */
export function lastNumbers(text: string, count: number, what: string): Outcome | { error: string } {
  const v = printedNumbers(text);
  if (v.length < count) return { error: `Found ${v.length} number${v.length === 1 ? '' : 's'} in the text; ${what} needs ${count}.` };
  return { kind: 'value', value: v.slice(-count) };
}
