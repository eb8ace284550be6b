// The one strict number parser of the app: the whole text must be a plain decimal or exponent
// number ("12", "-0.5", ".5", "5.", "1e-3"); no hex, no "Infinity", no "1_0", no blanks inside.
// URL parameters, number fields, number lists, scene, point-list, vertex and OBJ files and the
// CLI's arguments all read numbers through it, so a number is the same everywhere.

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** Whether a text (already trimmed) is written as a decimal number; says nothing of its size. */
export function isDecimal(text: string): boolean {
  return DECIMAL.test(text);
}

export interface NumberOptions {
  /**
   * A field holds one number, so a single comma with no dot is a decimal comma many students
   * type: "3,5" is 3.5. Off for lists and links, where a comma separates items.
   */
  decimalComma?: boolean;
}

/** "3,5" → "3.5" when the text has exactly one comma and no dot; otherwise the text. */
export function decimalPoint(text: string): string {
  return /^[^.,]*,[^.,]*$/.test(text) ? text.replace(',', '.') : text;
}

/** Parses one number strictly (blanks around it are ignored): a finite number, or null. */
export function parseNumber(text: string, opts: NumberOptions = {}): number | null {
  let t = text.trim();
  if (opts.decimalComma) t = decimalPoint(t);
  if (t === '' || !DECIMAL.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** A range bound as people write it: 1000000 → "1e6", -1e6 → "-1e6", 399 → "399". */
export function formatLimit(x: number): string {
  return Math.abs(x) >= 1e4 && Number.isFinite(x) ? x.toExponential().replace('e+', 'e') : String(x);
}
