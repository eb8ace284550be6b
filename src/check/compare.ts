// Shared helpers of the checks (src/check/specs/*): validating what a student's function gave
// (NaN, wrong shape, wrong type → a message saying what was wrong) and comparing it with ours.
// Every validator returns either the validated value or a string: the reason it is not valid.
import type { CaseResult, CheckSpec, Json, Outcome } from './types.ts';

/** Relative tolerance of numbers (matrices, vectors, coordinates). */
export const REL = 1e-9;
/** The absolute floor of the tolerance, for numbers near 0. */
export const ABS = 1e-9;

/** A passing case. */
export const pass = (got: Json, note?: string): CaseResult => (note ? { ok: true, why: '', note, got } : { ok: true, why: '', got });
/** A failing case. */
export const fail = (why: string, got: Json): CaseResult => ({ ok: false, why, got });

/** Whether got is within the tolerance of want: |got − want| ≤ max(rel·max(|got|, |want|, scale), abs). */
export function closeNumber(got: number, want: number, rel = REL, abs = ABS, scale = 0): boolean {
  if (got === want) return true;
  return Math.abs(got - want) <= Math.max(rel * Math.max(Math.abs(got), Math.abs(want), scale), abs);
}

/** A short description of a value, for messages: NaN, undefined, "a string", [1, 2]… */
export function describe(v: Json, depth = 0): string {
  if (v === null) return 'null';
  if (typeof v === 'number') return String(v);
  if (typeof v === 'boolean') return String(v);
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? v.slice(0, 40) + '…' : v);
  if (Array.isArray(v)) {
    if (depth > 2) return '[…]';
    const shown = v.slice(0, 6).map((x) => describe(x, depth + 1));
    return `[${shown.join(', ')}${v.length > 6 ? ', …' : ''}]`;
  }
  const marker = special(v);
  if (marker) return marker;
  const keys = Object.keys(v);
  return keys.length ? `{${keys.slice(0, 4).join(', ')}${keys.length > 4 ? ', …' : ''}}` : '{}';
}

/** The name of a sandbox marker (src/check/sandbox-program.ts plain()), or null for a plain object. */
function special(v: { [key: string]: Json }): string | null {
  if ('nonFinite' in v) return String(v.nonFinite);
  if ('undefined' in v) return 'undefined';
  if ('function' in v) return 'a function';
  if ('bigint' in v) return `a BigInt ${String(v.bigint)}n`;
  if ('symbol' in v) return 'a Symbol';
  if ('promise' in v) return 'a Promise';
  if ('tooLong' in v) return `a list of ${String(v.tooLong)} items`;
  if ('tooDeep' in v) return 'a value nested too deep';
  return null;
}

/** What kind of value v is, for "returned …, expected …" messages. */
export function kindOf(v: Json): string {
  if (v === null) return 'null';
  if (typeof v === 'number') return 'a number';
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  if (typeof v === 'string') return 'a string';
  if (Array.isArray(v)) return `a list of ${v.length}`;
  return special(v) ?? 'an object';
}

/** `v` as a finite number, or why not ("NaN at [1]", "a string at [1]"). `at` names where it is. */
export function number(v: Json, at = ''): number | string {
  const where = at ? ` at ${at}` : '';
  if (typeof v === 'number') return v;
  if (v && typeof v === 'object' && !Array.isArray(v) && 'nonFinite' in v) return `returned ${String(v.nonFinite)}${where}`;
  return `returned ${kindOf(v)}${where}, expected a number`;
}

/** `v` as a list of exactly n finite numbers, or why not ("returned 2 numbers, expected 3", "returned NaN at [1]"). */
export function numberList(v: Json, n: number, what = `a list of ${n} numbers`, at = ''): number[] | string {
  if (!Array.isArray(v)) return `returned ${kindOf(v)}${at ? ` at ${at}` : ''}, expected ${what}`;
  if (v.length !== n) return `returned ${v.length} ${v.length === 1 ? 'number' : 'numbers'}${at ? ` at ${at}` : ''}, expected ${n}`;
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    const x = number(v[i], `${at}[${i}]`);
    if (typeof x === 'string') return x;
    out.push(x);
  }
  return out;
}

/** `v` as `rows` lists of `cols` finite numbers, or why not ("returned 2 rows, expected 3", "returned NaN at [1][2]"). */
export function matrix(v: Json, rows: number, cols: number, what = `${rows} rows of ${cols} numbers`): number[][] | string {
  if (!Array.isArray(v)) return `returned ${kindOf(v)}, expected ${what}`;
  if (v.length !== rows) return `returned ${v.length} ${v.length === 1 ? 'row' : 'rows'}, expected ${rows}`;
  const out: number[][] = [];
  for (let r = 0; r < rows; r++) {
    const row = numberList(v[r], cols, `a list of ${cols} numbers`, `[${r}]`);
    if (typeof row === 'string') return row;
    out.push(row);
  }
  return out;
}

/** `v` as a boolean, or why not ("returned 1, expected true or false"). */
export function boolean(v: Json): boolean | string {
  return typeof v === 'boolean' ? v : `returned ${describe(v)}, expected true or false`;
}

/**
 * The index of the first number of `got` not within the tolerance of `want`, or -1 when all are.
 * The relative tolerance is taken of the largest |want| too (`scaled`), so a component near 0 of a
 * large vector is not held to a tighter bound than its rounding allows.
 */
export function firstDifference(got: readonly number[], want: readonly number[], rel = REL, abs = ABS, scaled = true): number {
  const scale = scaled ? Math.max(0, ...want.map(Math.abs)) : 0;
  for (let i = 0; i < want.length; i++) if (!closeNumber(got[i], want[i], rel, abs, scale)) return i;
  return -1;
}

/**
 * A set of pixels: the sorted, distinct keys (y + R)·S + (x + R) of its pixels in an Int32Array
 * (R = PIXEL_RANGE, S = 2R + 1), so bottom row first, then left to right. No string and no object
 * per pixel, and two sets are compared in one merge: judging a 300,000-pixel answer takes a sort
 * of 300,000 integers (the page judges on its own thread). pixelSet refuses coordinates beyond ±R.
 */
export type Pixels = Int32Array;
export const PIXEL_RANGE = 16383;
const SPAN = 2 * PIXEL_RANGE + 1;
const key = (x: number, y: number) => (y + PIXEL_RANGE) * SPAN + (x + PIXEL_RANGE);
export const keyX = (k: number): number => (k % SPAN) - PIXEL_RANGE;
export const keyY = (k: number): number => Math.floor(k / SPAN) - PIXEL_RANGE;

/** Sorts keys and drops the repeated ones (a pixel set twice counts once). */
function distinct(keys: Int32Array): Pixels {
  keys.sort();
  let n = 0;
  for (let i = 0; i < keys.length; i++) if (i === 0 || keys[i] !== keys[i - 1]) keys[n++] = keys[i];
  return keys.subarray(0, n);
}

/** The setPixel calls as a set of integer pixels (duplicates allowed), or why not ("setPixel(1.5, 2): pixels are integers"). */
export function pixelSet(pixels: readonly Json[]): Pixels | string {
  const keys = new Int32Array(pixels.length);
  for (let i = 0; i < pixels.length; i++) {
    const p = pixels[i];
    const [x, y] = Array.isArray(p) ? p : [p, undefined];
    if (typeof x !== 'number' || typeof y !== 'number' || !Number.isInteger(x) || !Number.isInteger(y))
      return `called setPixel(${describe(x ?? { undefined: true })}, ${describe(y ?? { undefined: true })}): a pixel is two integers`;
    if (Math.abs(x) > PIXEL_RANGE || Math.abs(y) > PIXEL_RANGE)
      return `called setPixel(${x}, ${y}): far off every case (the check's pixels are within ±${PIXEL_RANGE})`;
    keys[i] = key(x, y); // -0 and 0 give the same key
  }
  return distinct(keys);
}

/** A set of pixels from [x, y] pairs (within ±PIXEL_RANGE). */
export function pixelsOf(list: readonly (readonly [number, number])[]): Pixels {
  const keys = new Int32Array(list.length);
  for (let i = 0; i < list.length; i++) keys[i] = key(list[i][0], list[i][1]);
  return distinct(keys);
}

/** A set of pixels from scanline spans [y, x_from, x_to] (both ends included). */
export function pixelsOfSpans(spans: readonly (readonly [number, number, number])[]): Pixels {
  let n = 0;
  for (const [, a, b] of spans) n += Math.max(0, b - a + 1);
  const keys = new Int32Array(n);
  let i = 0;
  for (const [y, a, b] of spans) for (let x = a; x <= b; x++) keys[i++] = key(x, y);
  return distinct(keys);
}

/** The pixels of `a` that are not in `b`, as keys (bottom row first). */
export function pixelsOnlyIn(a: Pixels, b: Pixels): Int32Array {
  const out = new Int32Array(a.length);
  let n = 0,
    j = 0;
  for (let i = 0; i < a.length; i++) {
    while (j < b.length && b[j] < a[i]) j++;
    if (j >= b.length || b[j] !== a[i]) out[n++] = a[i];
  }
  return out.subarray(0, n);
}

/** How many pixels are in one of the sets and not in the other. */
export const pixelsApart = (a: Pixels, b: Pixels): number => pixelsOnlyIn(a, b).length + pixelsOnlyIn(b, a).length;

/** Whether two pixel sets hold the same pixels. */
export const samePixels = (a: Pixels, b: Pixels): boolean => a.length === b.length && a.every((k, i) => k === b[i]);

/** The first difference of two pixel sets as a message ("pixel (3, 2) is missing", "pixel (4, 1) should not be set"), or ''. */
export function pixelDifference(got: Pixels, want: Pixels, missing = 'is missing', extra = 'should not be set'): string {
  const show = (k: number) => `(${keyX(k)}, ${keyY(k)})`;
  const lacking = pixelsOnlyIn(want, got);
  const more = pixelsOnlyIn(got, want);
  const parts: string[] = [];
  const and = (n: number) => (n > 1 ? ` (and ${n - 1} more)` : '');
  if (lacking.length) parts.push(`pixel ${show(lacking[0])} ${missing}${and(lacking.length)}`);
  if (more.length) parts.push(`pixel ${show(more[0])} ${extra}${and(more.length)}`);
  return parts.join('; ');
}

/** The [x, y] list of a pixel set, bottom row first, for "expected" and "got". */
export const pixelList = (set: Pixels): [number, number][] => Array.from(set, (k) => [keyX(k), keyY(k)] as [number, number]);

/** The value a 'value' outcome holds (null for a 'pixels' one). */
export const valueOf = (o: Outcome & { kind: 'value' | 'pixels' }): Json => (o.kind === 'value' ? o.value : null);
/** The pixels a 'pixels' outcome holds (empty for a 'value' one). */
export const pixelsOfOutcome = (o: Outcome & { kind: 'value' | 'pixels' }): Json[] => (o.kind === 'pixels' ? o.pixels : []);

/**
 * Pasted output is compared within the precision it was printed with: each printed number within
 * `within` (half a unit of its last digit, src/check/printed.ts) plus the usual tolerance of ours
 * counts as ours, and the spec judges the rest as always. `got` stays the numbers as printed.
 */
export function withinPrinted(got: Json, want: Json, within: Json): Json {
  if (typeof got === 'number' && typeof want === 'number' && typeof within === 'number')
    return Math.abs(got - want) <= within + Math.max(REL * Math.abs(want), ABS) ? want : got;
  if (Array.isArray(got) && Array.isArray(want) && Array.isArray(within))
    return got.map((g, i) => (i < want.length && i < within.length ? withinPrinted(g, want[i], within[i]) : g));
  return got;
}

/** The spec, with its judge taking pasted numbers within the precision they were printed with (withinPrinted). */
export function acceptPrinted<I extends Json[]>(spec: CheckSpec<I>): CheckSpec<I> {
  return {
    ...spec,
    judge(input, o) {
      if (o.kind !== 'value' || o.within === undefined) return spec.judge(input, o);
      // `within` goes along, so that a spec can hold the printed numbers to another answer too (viewMatrix's hints)
      const r = spec.judge(input, { kind: 'value', value: withinPrinted(o.value, spec.expected(input), o.within), within: o.within });
      return { ...r, got: o.value, within: o.within };
    },
  };
}
