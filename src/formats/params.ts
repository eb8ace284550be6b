// Page parameters in the URL hash query. A schema gives each key its type, default and range;
// reading never yields NaN: unparseable values fall back to the default and are reported.
import { parseNumber } from './number.ts';
export type ParamSpec =
  | { type: 'number'; default: number; min?: number; max?: number; int?: boolean }
  | { type: 'bool'; default: boolean }
  | { type: 'enum'; default: string; options: readonly string[] }
  | { type: 'string'; default: string; maxLength?: number }
  | {
      type: 'custom';
      default: unknown;
      parse: (text: string) => unknown | null;
      format: (value: any) => string;
      explain?: (text: string) => string;
    };

export type Schema = Record<string, ParamSpec>;

type ValueOf<S extends ParamSpec> = S extends { type: 'number' }
  ? number
  : S extends { type: 'bool' }
    ? boolean
    : S extends { type: 'enum' } | { type: 'string' }
      ? string
      : S extends { type: 'custom'; default: infer D }
        ? D
        : never;

export type Values<S extends Schema> = { [K in keyof S]: ValueOf<S[K]> };

export function defaults<S extends Schema>(schema: S): Values<S> {
  const out: Record<string, unknown> = {};
  for (const [k, spec] of Object.entries(schema)) out[k] = structuredCloneSafe(spec.default);
  return out as Values<S>;
}

function structuredCloneSafe<T>(v: T): T {
  return typeof v === 'object' && v !== null ? (JSON.parse(JSON.stringify(v)) as T) : v;
}

function parseParam(spec: ParamSpec, raw: string): { value: unknown } | { error: string } {
  switch (spec.type) {
    case 'number':
      return parseNumberParam(spec, raw);
    case 'bool':
      if (raw === '1' || raw === 'true' || raw === 'on') return { value: true };
      if (raw === '0' || raw === 'false' || raw === 'off') return { value: false };
      return { error: `"${raw}" is not on/off` };
    case 'enum':
      return spec.options.includes(raw) ? { value: raw } : { error: `"${raw}" is not one of ${spec.options.join(', ')}` };
    case 'string':
      return raw.length <= (spec.maxLength ?? 2000) ? { value: raw } : { error: 'the text is too long' };
    case 'custom':
      return parseCustomParam(spec, raw);
  }
}

/** A number parameter: a number within the spec's range (and whole when it says so). */
function parseNumberParam(spec: Extract<ParamSpec, { type: 'number' }>, raw: string): { value: unknown } | { error: string } {
  const v = parseNumber(raw);
  if (v === null) {
    // Links are written with "." (a comma separates list items), so a decimal comma is refused, with the fix.
    const comma = /^\s*[+-]?\d*,\d+\s*$/.test(raw) ? parseNumber(raw, { decimalComma: true }) : null;
    return { error: `"${shorten(raw)}" is not a number${comma !== null ? ` (a link writes the decimal point as ".": ${comma})` : ''}` };
  }
  if (spec.int && !Number.isInteger(v)) return { error: `${raw} is not a whole number` };
  if (spec.min !== undefined && v < spec.min) return { error: `${raw} is below ${spec.min}` };
  if (spec.max !== undefined && v > spec.max) return { error: `${raw} is above ${spec.max}` };
  return { value: v };
}

/** A custom parameter: the spec's parse, and its explain (or "cannot be read") when that gives nothing; neither may throw out. */
function parseCustomParam(spec: Extract<ParamSpec, { type: 'custom' }>, raw: string): { value: unknown } | { error: string } {
  let v: unknown = null;
  try {
    v = spec.parse(raw);
  } catch {
    v = null;
  }
  if (v !== null && v !== undefined) return { value: v };
  let why = 'cannot be read';
  try {
    why = spec.explain?.(raw) ?? why;
  } catch {
    /* keep the plain reason */
  }
  return { error: `"${shorten(raw)}" ${why}` };
}

function shorten(s: string): string {
  return s.length > 40 ? s.slice(0, 37) + '…' : s;
}

/** Reads every key of the schema from the query; problems name the key and what was wrong. */
export function readParams<S extends Schema>(schema: S, query: URLSearchParams): { values: Values<S>; problems: string[] } {
  const values = defaults(schema) as Record<string, unknown>;
  const problems: string[] = [];
  for (const [k, spec] of Object.entries(schema)) {
    const raw = query.get(k);
    if (raw === null) continue;
    const r = parseParam(spec, raw);
    if ('error' in r) problems.push(`${k}: ${r.error}; using the default`);
    else values[k] = r.value;
  }
  return { values: values as Values<S>, problems };
}

function formatParam(spec: ParamSpec, value: unknown): string {
  switch (spec.type) {
    case 'number':
      return String(Number.isFinite(value as number) ? value : spec.default);
    case 'bool':
      return value ? '1' : '0';
    case 'custom':
      return spec.format(value);
    default:
      return String(value);
  }
}

export function writeParams<S extends Schema>(schema: S, values: Values<S>): URLSearchParams {
  const q = new URLSearchParams();
  for (const [k, spec] of Object.entries(schema)) q.set(k, formatParam(spec, (values as Record<string, unknown>)[k]));
  return q;
}
