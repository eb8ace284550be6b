// Argument parsing shared by the icg commands. Mistakes become InputError (exit 1: the values are
// wrong) or UsageError (exit 2: the command line is malformed); never a stack trace.
import { parseNumber } from '../formats/number.ts';
import { parseNumberList } from '../formats/numlist.ts';

export class InputError extends Error {}
export class UsageError extends Error {}

export interface ParsedArgs {
  positionals: string[];
  flags: Map<string, string | true>;
}

/**
 * Splits argv into positionals and --flags. `valued` names the flags that take a value
 * (`--out FILE` or `--out=FILE`); `booleans` the ones that do not. Unknown flags are a usage error.
 * A lone "-5" is a positional (a negative number), not a flag. A value that is one of these
 * options (`--out --json`) is a usage error: the value was forgotten.
 */
export function parseArgs(argv: string[], valued: string[], booleans: string[] = ['json']): ParsedArgs {
  const positionals: string[] = [];
  const flags = new Map<string, string | true>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a.startsWith('--')) {
      const eq = a.indexOf('=');
      const name = a.slice(2, eq >= 0 ? eq : undefined);
      if (valued.includes(name)) {
        const v = eq >= 0 ? a.slice(eq + 1) : argv[++i];
        if (v === undefined) throw new UsageError(`--${name} needs a value`);
        // "--out --json": the value is missing, not a file named --json (--out=--json is explicit).
        if (eq < 0 && v.startsWith('--')) {
          const other = v.slice(2, v.includes('=') ? v.indexOf('=') : undefined);
          if (valued.includes(other) || booleans.includes(other))
            throw new UsageError(`--${name} needs a value, not the option --${other}`);
        }
        flags.set(name, v);
      } else if (booleans.includes(name)) {
        if (eq >= 0) throw new UsageError(`--${name} takes no value`);
        flags.set(name, true);
      } else throw new UsageError(`unknown option --${name}`);
    } else positionals.push(a);
  }
  return { positionals, flags };
}

export function num(text: string, what: string): number {
  const v = parseNumber(text);
  if (v === null) throw new InputError(`${what} must be a number, not "${text}"`);
  return v;
}

export function numbers(texts: string[], count: number, what: string): number[] {
  if (texts.length !== count) throw new InputError(`${what}: expected ${count} numbers, got ${texts.length}`);
  return texts.map((t, i) => num(t, `${what} #${i + 1}`));
}

/** "x,y,z" (exactly `count` numbers). */
export function tuple(text: string, count: number, what: string): number[] {
  const v = parseNumberList(text, count);
  if (!v) throw new InputError(`${what} must be ${count} numbers separated by commas, not "${text}"`);
  return v;
}

/** "x,y x,y ..." as points of `dims` coordinates; `allow2d` accepts 2D points with z = 0. */
export function pointList(text: string, dims: 2 | 3, what = '--points', allow2d = false): number[][] {
  const groups = text.trim().split(/\s+/).filter(Boolean);
  return groups.map((g, i) => {
    const v = parseNumberList(g);
    if (!v) throw new InputError(`${what}: point ${i + 1} "${g}" is not a list of numbers`);
    if (v.length === dims) return v;
    if (allow2d && dims === 3 && v.length === 2) return [v[0], v[1], 0];
    throw new InputError(`${what}: point ${i + 1} "${g}" must have ${dims} coordinates`);
  });
}

/** "WxH" with both sides whole numbers in [1, max]. */
export function size(text: string, max: number, what = '--size'): [number, number] {
  const m = /^(\d+)[x×](\d+)$/i.exec(text.trim());
  if (!m) throw new InputError(`${what} must look like 600x400, not "${text}"`);
  const w = Number(m[1]),
    hgt = Number(m[2]);
  if (w < 1 || hgt < 1 || w > max || hgt > max || w * hgt > max * max)
    throw new InputError(`${what} ${text} is out of range: each side from 1 to ${max}`);
  return [w, hgt];
}

/** JSON for --json output; refuses NaN and Infinity (they would be silently written as null). */
export function toJson(value: unknown): string {
  return JSON.stringify(value, (_k, v) => {
    if (typeof v === 'number' && !Number.isFinite(v)) throw new InputError('the result is not a finite number (NaN or Infinity)');
    if (ArrayBuffer.isView(v) && !(v instanceof DataView)) return Array.from(v as unknown as ArrayLike<number>);
    return v;
  });
}
