// Numbers for printing: float noise and -0 tidied away.

/** Turn -0 into 0 and round away float noise below 1e-12, for printing. */
function tidy(x: number): number {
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
