// Web Worker entry: renders the tiles it is sent (the fast kernel, or perturbation for a deep view)
// and posts them back; also computes a deep view's reference orbit when asked (once per view, in
// BigInt: off the main thread). The buffers are transferred, not copied.
import { handleRequest, type TileRequest } from './tiles.ts';
import { deepReference, type DeepView } from './deep/view.ts';

/** Asks for the reference orbit of a deep view; answered with a ReferenceResult. */
export interface ReferenceRequest {
  type: 'reference';
  job: number;
  view: DeepView;
}
export interface ReferenceResult {
  type: 'reference';
  job: number;
  ref: ReturnType<typeof deepReference>;
  ms: number;
}
/** How far a long reference orbit is (at most every PROGRESS_MS). */
export interface ReferenceProgress {
  type: 'reference-progress';
  job: number;
  n: number;
  m: number;
}
const PROGRESS_MS = 250;

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<TileRequest | ReferenceRequest>) => void) | null;
  postMessage(msg: unknown, transfer: Transferable[]): void;
};

scope.onmessage = (e) => {
  const req = e.data;
  if (req.type === 'reference') {
    const t0 = performance.now();
    let told = t0;
    const ref = deepReference(req.view, (n, m) => {
      const t = performance.now();
      if (t - told < PROGRESS_MS) return;
      told = t;
      const msg: ReferenceProgress = { type: 'reference-progress', job: req.job, n, m };
      scope.postMessage(msg, []);
    });
    const res: ReferenceResult = { type: 'reference', job: req.job, ref, ms: performance.now() - t0 };
    scope.postMessage(res, ref.diff ? [ref.orbit.buffer, ref.excess.buffer, ref.diff.buffer] : [ref.orbit.buffer, ref.excess.buffer]);
    return;
  }
  const res = handleRequest(req);
  const transfer: Transferable[] = [res.counts.buffer];
  if (res.smooth) transfer.push(res.smooth.buffer);
  scope.postMessage(res, transfer);
};
