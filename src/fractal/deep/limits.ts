// What a deep view's decimal strings may be: the width from 1e-10000 to 1e100, the centre and
// Julia's c within 1e90 of 0 with at most MAX_DECIMAL_DIGITS digits after the point (the reference
// carries every digit given). One check per value, so that a link's value can be refused on its
// own (the page) and a whole view at once (deepViewProblem, the CLI).
import { DecimalError, parseDecimal, log2Abs, quoteValue, LOG2_10, MAX_DECIMAL_DIGITS, type Decimal } from './decimal.ts';

/** Limits of a deep view: the float views' pixel limits, and widths down to 1e-10000. */
export const DEEP_LIMITS = { maxSide: 8192, maxPixels: 8192 * 8192, maxIterations: 1_000_000, minWidthExp10: -10000 } as const;

/** What is wrong with a width already read from `text`, or null. */
export function widthValueProblem(w: Decimal, text: string, what = 'the width'): string | null {
  const shown = quoteValue(String(text).trim());
  if (w.mant <= 0n) return `${what} must be > 0, not ${shown}`;
  const wLog10 = log2Abs(w) / LOG2_10;
  if (wLog10 < DEEP_LIMITS.minWidthExp10) return `${what} must be at least 1e${DEEP_LIMITS.minWidthExp10}, not ${shown}`;
  if (wLog10 > 100) return `${what} must be at most 1e100, not ${shown}`;
  return null;
}

/** What is wrong with a coordinate of the centre or of c (`what`: "the centre’s real part" …), or null. */
export function coordinateValueProblem(d: Decimal, what: string): string | null {
  if (log2Abs(d) > 300) return `${what.replace(/’s .*/, '')} must be within 1e90 of 0`;
  if (-d.exp > MAX_DECIMAL_DIGITS) return `${what} has digits down to 1e${d.exp}: at most ${MAX_DECIMAL_DIGITS} after the point`;
  return null;
}

/** A decimal string read, or the reason it cannot be. */
function read(text: string, what: string): Decimal | string {
  try {
    return parseDecimal(text, what);
  } catch (e) {
    if (e instanceof DecimalError) return e.message;
    throw e;
  }
}

/** What is wrong with a width given as a decimal string, or null. */
export function deepWidthProblem(text: string, what = 'the width'): string | null {
  const w = read(text, what);
  return typeof w === 'string' ? w : widthValueProblem(w, text, what);
}

/** What is wrong with a coordinate given as a decimal string, or null. */
export function deepCoordinateProblem(text: string, what: string): string | null {
  const d = read(text, what);
  return typeof d === 'string' ? d : coordinateValueProblem(d, what);
}
