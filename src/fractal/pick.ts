// A picked c as a student would write it: of all the numbers that formula (1) maps back to the
// picked pixel, the one with the fewest decimals (0.1, not 0.10000000000000009).

/**
 * The shortest decimal in the pixel `i` of `n` pixels spanning [min, max]: formula (1) gives the
 * pixel's own value min + i·(max − min)/n, and any value nearer to it than half a pixel maps back
 * to the same pixel (i = round((value − min)·n/(max − min)), as the c marker is drawn).
 */
export function shortestInPixel(min: number, max: number, n: number, i: number): number {
  const step = (max - min) / n;
  const own = step * i + min; // formula (1)
  if (!Number.isFinite(own) || !(Math.abs(step) > 0) || !Number.isFinite(step)) return own;
  for (let k = 0; k <= 100; k++) {
    const v = Number(own.toFixed(k));
    if (Math.abs(v - own) < Math.abs(step) / 2 && Math.round((v - min) / step) === i) return v === 0 ? 0 : v;
  }
  return own;
}
