// A Bezier curve kept sampled for a page that edits it (lab 6): the control points as one flat array,
// the samples at t = 0, step, …, 1 by the chosen method, and how far the three methods disagree.
// It is recomputed only when the points changed (invalidate), or the step or the method did.
import { BezierCurve, tValues, maxMethodDifference, flatPoints, type BezierMethod } from './bezier.ts';

/** What the samples depend on, read at each update (the page's parameters: the points may be edited in place). */
interface CurveInput {
  readonly pts: readonly (readonly number[])[];
  readonly step: number;
  readonly method: string;
}

export class CurveModel {
  readonly curve: BezierCurve;
  /** The values of t sampled. */
  params: Float64Array = new Float64Array(0);
  /** Curve samples, flat xyz. */
  samples: Float64Array<ArrayBuffer> = new Float64Array(0);
  /** Control points, flat xyz. */
  points: Float64Array = new Float64Array(0);
  /** Largest difference between the three methods. */
  difference = 0;
  private stale = true;
  private step = NaN;
  private method = '';

  constructor(private readonly p: CurveInput) {
    this.curve = new BezierCurve(p.pts);
  }

  /** The control points changed (in place or replaced). */
  invalidate(): void {
    this.stale = true;
  }

  /** Recomputes what changed since the last call; true when it did. */
  update(): boolean {
    const p = this.p;
    if (!this.stale && p.step === this.step && p.method === this.method) return false;
    if (p.step !== this.step) this.params = tValues(p.step);
    this.stale = false;
    this.step = p.step;
    this.method = p.method;
    this.curve.setPoints(p.pts);
    this.points = flatPoints(p.pts);
    if (this.samples.length !== this.params.length * 3) this.samples = new Float64Array(this.params.length * 3);
    this.curve.sample(this.params, p.method as BezierMethod, this.samples);
    this.difference = maxMethodDifference(this.curve, this.params);
    return true;
  }
}
