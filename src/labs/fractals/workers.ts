// The Web Workers that fill fractal tiles: one module worker per slot, at most 16.
import type { TileResult, TileWorker } from '../../fractal/index.ts';
import type { DeepView, DeepReference } from '../../fractal/deep/index.ts';
import type { ReferenceRequest, ReferenceResult, ReferenceProgress } from '../../fractal/worker.ts';

export function webWorker(onError?: (message: string) => void): TileWorker {
  const w = new Worker(new URL('../../fractal/worker.ts', import.meta.url), { type: 'module' });
  w.onerror = (e) => {
    e.preventDefault();
    onError?.(`a render worker failed (${e.message || 'it could not be loaded'}); reload the page`);
  };
  return {
    post: (req) => w.postMessage(req),
    onResult: (fn) => {
      w.onmessage = (e: MessageEvent<TileResult>) => fn(e.data);
    },
    terminate: () => w.terminate(),
  };
}

export function workerCount(): number {
  const n = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency : 2;
  return Math.max(1, Math.min(16, n || 2));
}

/** The worker that computes deep views' reference orbits (one at a time; a newer request wins). */
export interface ReferenceWorker {
  /** `progress(n, m)`: a long orbit's steps so far, a few times a second. */
  compute(view: DeepView, done: (ref: DeepReference, ms: number) => void, progress?: (n: number, m: number) => void): void;
  dispose(): void;
}

export function referenceWorker(): ReferenceWorker {
  let w: Worker | null = null;
  let job = 0;
  let pending: ((ref: DeepReference, ms: number) => void) | null = null;
  let onProgress: ((n: number, m: number) => void) | undefined;
  const start = () => {
    w = new Worker(new URL('../../fractal/worker.ts', import.meta.url), { type: 'module' });
    w.onmessage = (e: MessageEvent<ReferenceResult | ReferenceProgress>) => {
      if (e.data.job !== job || !pending) return;
      if (e.data.type === 'reference-progress') return onProgress?.(e.data.n, e.data.m);
      if (e.data.type !== 'reference') return;
      const fn = pending;
      pending = null;
      fn(e.data.ref, e.data.ms);
    };
  };
  return {
    compute(view, done, progress) {
      // a long orbit still being computed for an older view is abandoned: a fresh worker takes the new one
      if (pending && w) {
        w.terminate();
        w = null;
      }
      if (!w) start();
      pending = done;
      onProgress = progress;
      const req: ReferenceRequest = { type: 'reference', job: ++job, view };
      w!.postMessage(req);
    },
    dispose() {
      w?.terminate();
      w = null;
      pending = null;
    },
  };
}
