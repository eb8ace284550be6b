// An extended-exponent float: a double mantissa and a separate integer exponent, value = m · 2^e.
// Doubles stop at about 1e-308 (5e-324 subnormal); the perturbation deltas of a view narrower than
// about 1e-300 per pixel are kept as a double times 2^e with e an ordinary integer, so the view can
// be 1e-1000 or 1e-10000 wide. Only the scaling helpers live here; the hot loop (perturb.ts) keeps
// the mantissas in local variables and one shared exponent per complex delta.

/** A real number m · 2^e (m a double, e an integer). */
export interface FloatExp {
  m: number;
  e: number;
}

const TWO_600 = 2 ** 600;
const TWO_M600 = 2 ** -600;

/** x · 2^k for any integer k, without overflow or underflow on the way (only in the result). */
export function ldexp(x: number, k: number): number {
  while (k > 600) {
    x *= TWO_600;
    k -= 600;
    if (!Number.isFinite(x)) return x;
  }
  while (k < -600) {
    x *= TWO_M600;
    k += 600;
    if (x === 0) return x;
  }
  return x * 2 ** k;
}

/** The exponent e with |x| ∈ [2^e, 2^(e+1)) (x finite and nonzero), as Math.frexp would give minus one. */
export function exponentOf(x: number): number {
  const a = Math.abs(x);
  let e = Math.floor(Math.log2(a));
  // log2 can round across a power of two: fix it exactly
  if (2 ** e > a) e--;
  else if (2 ** (e + 1) <= a) e++;
  return e;
}

/** m · 2^e with |m| in [1, 2) (0 stays 0·2^0). */
export function normalizeFE(m: number, e: number): FloatExp {
  if (m === 0 || !Number.isFinite(m)) return { m, e: 0 };
  const s = exponentOf(m);
  return { m: ldexp(m, -s), e: e + s };
}
