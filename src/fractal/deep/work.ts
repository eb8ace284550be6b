// The work of a deep view, in iterations of the per-pixel loop, for work limits: the pixels at
// worst (every pixel runs all m steps) plus the reference orbit, whose step at B bits costs three
// BigInt products of B bits. V8 multiplies big BigInts in about (B/64)^1.585 word operations
// (Karatsuba); measured in Node, a step costs about as much as 1 000 + 50·(B/64)^1.585 iterations
// of the pixel loop (4 µs at 300 bits, 2.6 ms at 33 000 bits, against about 3 ns an iteration).
import { deepBits, type DeepView } from './view.ts';

/** One reference step at `bits` bits, in pixel-loop iterations. */
function referenceStepWork(bits: number): number {
  return 1000 + 50 * (bits / 64) ** 1.585;
}

/** The reference orbit of the view at worst (m steps), in pixel-loop iterations. */
export function referenceWork(v: DeepView): number {
  return v.m * referenceStepWork(deepBits(v));
}

/**
 * Whether pixels × m plus the reference orbit stay within `maxWork`; if not, the reason in words and
 * the largest m that would, or null when they do.
 */
export function deepWorkProblem(v: DeepView, maxWork: number): string | null {
  const pixels = v.pixelsX * v.pixelsY;
  const bits = deepBits(v);
  const perStep = referenceStepWork(bits);
  if (pixels * v.m + v.m * perStep <= maxWork) return null;
  const mMax = Math.floor(maxWork / (pixels + perStep));
  const limit = `pixels × m plus the reference orbit must be ≤ ${maxWork.toExponential()} iterations (m up to ${mMax} here)`;
  if (v.m * perStep > pixels * v.m)
    return `the reference orbit at ${bits} bits for up to ${v.m} steps is too much work (as much as ${(v.m * perStep).toExponential(1)} iterations): ${limit}; a wider view or a centre with fewer digits needs fewer bits`;
  return `${v.pixelsX}×${v.pixelsY} pixels at m = ${v.m} is too much work: ${limit}`;
}
