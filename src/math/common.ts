// Shared numeric tolerance and comparison, used everywhere (as gl-matrix's glMatrix.EPSILON / equals).
export const EPSILON = 1e-9;

/** a ≈ b with a tolerance relative to their size (absolute near zero). */
export function equals(a: number, b: number, eps = EPSILON): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Every entry of a ≈ the same entry of b. */
export function arraysEqual(a: ArrayLike<number>, b: ArrayLike<number>, eps = EPSILON): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!equals(a[i], b[i], eps)) return false;
  return true;
}

/** Turn -0 into 0 and round away float noise below 1e-12, for printing. */
export function tidy(x: number): number {
  if (Math.abs(x) < 1e-12) return 0;
  const r = Math.round(x);
  return Math.abs(x - r) < 1e-9 * Math.max(1, Math.abs(x)) ? r : x;
}

/** A number for display: integers as they are, others with up to `digits` significant digits. */
export function formatNumber(x: number, digits = 6): string {
  if (!Number.isFinite(x)) return String(x);
  const t = tidy(x);
  if (Number.isInteger(t)) return String(t);
  return String(Number(t.toPrecision(digits)));
}
