// Number lists in URL parameters and CLI arguments: "1,2,3" or "1 2 3" (commas and/or spaces).
import { parseNumber } from './params.ts';

export function parseNumberList(text: string, count?: number): number[] | null {
  const parts = text.trim().split(/[\s,;]+/).filter((p) => p !== '');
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

/** A URL parameter holding exactly `count` numbers. */
export function numberListParam(def: number[]): { type: 'custom'; default: number[]; parse: (t: string) => number[] | null; format: (v: number[]) => string } {
  return {
    type: 'custom',
    default: def,
    parse: (t) => parseNumberList(t, def.length),
    format: (v: number[]) => formatNumberList(v),
  };
}
