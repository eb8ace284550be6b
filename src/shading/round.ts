// Math.round without its cost in a hot loop. V8 compiles Math.round(x) as ceil(x)
// followed by a branch on the fraction, which the processor cannot predict for numbers such as
// snapped window coordinates or interpolated intensities: about half of the calls pay a
// misprediction. roundHalfUp gives exactly Math.round's number (the same bits, −0 and NaN
// included) with a branch that goes the same way for nearly every input.
//
// Why floor(x + 0.5) is exact for 1 ≤ |x| < 2^52: x is a multiple of its unit in the last place
// u (u ≤ ½ there), and so is x + 0.5; for x ≥ 1 the sum t = x + 0.5 is either in x's binade
// (exact) or in the next one, where it could only round up to the next integer n + 1 if
// t = n + 1 − u, i.e. if the power of two starting that binade lay in (n + ½ − u, n + 1 − u],
// which holds no integer; for x ≤ −1, |t| < |x|, so t is exact. Math.round(x) is ⌊x + ½⌋ of the
// exact sum, so the two agree. Below 1 in magnitude (ties such as 0.5 − 2⁻⁵⁴, the sign of a zero
// result) and from 2^52 on (sums that are ties), NaN and ±∞, Math.round itself is called.

const BIG = 4503599627370496; // 2^52

/** Math.round(x), the same number for every x. */
export function roundHalfUp(x: number): number {
  const a = Math.abs(x);
  return a >= 1 && a < BIG ? Math.floor(x + 0.5) : Math.round(x);
}
