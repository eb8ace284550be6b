// Number lists in URL parameters and CLI arguments: "1,2,3" or "1 2 3" (commas and/or spaces).
import { parseNumber, formatLimit } from './number.ts';

export function parseNumberList(text: string, count?: number): number[] | null {
  const parts = text
    .trim()
    .split(/[\s,;]+/)
    .filter((p) => p !== '');
  if (count !== undefined && parts.length !== count) return null;
  const out: number[] = [];
  for (const p of parts) {
    const v = parseNumber(p);
    if (v === null) return null;
    out.push(v);
  }
  return out;
}

export function formatNumberList(v: readonly number[]): string {
  return v.map((x) => String(x)).join(',');
}

/** A URL parameter holding exactly `count` numbers, each within ±`limit` when one is given. */
export function numberListParam(
  def: number[],
  limit?: number,
): {
  type: 'custom';
  default: number[];
  parse: (t: string) => number[] | null;
  format: (v: number[]) => string;
  explain: (t: string) => string;
} {
  return {
    type: 'custom',
    default: def,
    parse: (t) => {
      const v = parseNumberList(t, def.length);
      return v && (limit === undefined || v.every((x) => Math.abs(x) <= limit)) ? v : null;
    },
    format: (v: number[]) => formatNumberList(v),
    explain: (t) => {
      const v = parseNumberList(t);
      if (v && v.length !== def.length) return `cannot be read (it needs ${def.length} numbers)`;
      if (v && limit !== undefined && v.some((x) => Math.abs(x) > limit)) return `has a number beyond ±${formatLimit(limit)}`;
      return 'cannot be read';
    },
  };
}
