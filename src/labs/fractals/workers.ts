// The Web Workers that fill fractal tiles: one module worker per slot, at most 16.
import type { TileResult, TileWorker } from '../../fractal/index.ts';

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
