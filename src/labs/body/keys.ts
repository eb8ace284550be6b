// Moving the test point V with the keyboard (pure, tested): d = steps along the two drawn axes
// (right, up) and along the dropped one, in units of `step`; the result is rounded to the step
// grid so repeated presses give clean numbers.
import type { DropAxis } from '../../view/ortho.ts';

/** Kept (right, up) and dropped coordinate indices for a drawing with `axis` = 0. */
export const AXES: Record<DropAxis, [number, number, number]> = { z: [0, 1, 2], y: [0, 2, 1], x: [1, 2, 0] };

/** A power of ten near 1/100 of the body's largest side (0.01 for the unit cube). */
export function testStep(size: readonly number[]): number {
  const s = Math.max(size[0], size[1], size[2]);
  if (!Number.isFinite(s) || s <= 0) return 0.01;
  return 10 ** Math.floor(Math.log10(s / 100) + 1e-9);
}

export function moveTestPoint(v: readonly number[], d: readonly [number, number, number], axis: DropAxis, step: number): number[] {
  const out = [v[0], v[1], v[2]];
  const ax = AXES[axis];
  for (let k = 0; k < 3; k++) {
    if (!d[k]) continue;
    const i = ax[k];
    const moved = Math.round(out[i] / step + d[k]) * step;
    out[i] = Number(moved.toPrecision(12));
  }
  return out;
}
