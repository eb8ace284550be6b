// A fractal panel's views past float64: a gesture's new view — in float64 while it is exact
// there (the float view's own arithmetic, so a shallow view is unchanged by the deep path), in exact decimals past it (and from a deep view,
// the core's deep/explore.ts), back to float64 when zoomed out again — and the deep status lines.
// DOM-free.
import { float64Exhausted, zoomAbout, panBy, zoomToRect, type FractalView } from '../view.ts';
import { deepZoomAbout, deepPanBy, deepZoomToRect, deepFromFloatView } from './explore.ts';
import type { DeepReference } from './reference.ts';
import { approxFloat, widthText, isDeep, deepBits, type DeepView } from './approx.ts';

/** What a panel shows: the float view, and the exact one while past float64. */
export interface ViewState {
  float: FractalView;
  deep: DeepView | null;
}

/** A zoom about a point, a pan, or a zoom into a rectangle, in the panel's pixel units. */
export type ViewGesture =
  | { op: 'zoom'; fx: number; fy: number; factor: number }
  | { op: 'pan'; dx: number; dy: number }
  | { op: 'rect'; r: [number, number, number, number] };

/** The view a zoom, pan or rectangle gesture leads to from `from`; null when there is none (degenerate, or zoomed far out). */
export function gestureView(op: ViewGesture, from: ViewState): ViewState | null {
  if (!from.deep) {
    const v =
      op.op === 'zoom'
        ? zoomAbout(from.float, op.fx, op.fy, op.factor)
        : op.op === 'pan'
          ? panBy(from.float, op.dx, op.dy)
          : zoomToRect(from.float, op.r[0], op.r[1], op.r[2], op.r[3]);
    if (!v) return null;
    if (!(Math.max(v.uMax - v.uMin, v.vMax - v.vMin) <= 1e6)) return null; // zoomed far out: nothing more to see
    if (!float64Exhausted(v)) return { float: v, deep: null };
  }
  // past float64: the same gesture in exact decimals
  const d0 = from.deep ?? deepFromFloatView(from.float);
  const d =
    op.op === 'zoom'
      ? deepZoomAbout(d0, op.fx, op.fy, op.factor)
      : op.op === 'pan'
        ? deepPanBy(d0, op.dx, op.dy)
        : deepZoomToRect(d0, op.r[0], op.r[1], op.r[2], op.r[3]);
  if (!d) return null;
  return { float: approxFloat(d), deep: isDeep(d) ? d : null }; // not deep: zoomed out of the deep, float64 again
}

/** The status while the reference orbit is computed; with `n`, how far a long one is (n of up to m steps). */
export function referenceStatus(deep: DeepView, n?: number): string {
  const head = `width ${widthText(deep)}: computing the reference orbit (${deepBits(deep)} bits)…`;
  return n === undefined ? head : `${head} ${n} of up to ${deep.m} steps (${Math.floor((100 * n) / deep.m)} %)`;
}

/** The status while the coarse preview of a deep view is drawn and every pixel is still to come. */
export function deepPreviewStatus(deep: DeepView): string {
  return `width ${widthText(deep)}: a preview at 1/8 of the resolution; every pixel next, by perturbation from the reference orbit…`;
}

/** The start of the status of a finished deep view; `skipped` the share of the iterations jumped by linear approximation. */
export function deepDoneStatus(d: DeepView, ref: DeepReference, ms: number, skipped = 0): string {
  const jumped = d.bla === false ? '' : ` (${(100 * skipped).toFixed(1)} % of the iterations jumped by linear approximation)`;
  return `width ${widthText(d)}, past float64: perturbation from one reference orbit (${ref.bits}-bit fixed point, ${ref.length - 1} steps, ${Math.round(ms)} ms), every pixel a float64 delta from it${jumped}. `;
}
