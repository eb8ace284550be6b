// Reading a user's OBJ text on a page: small files at once, large ones in a Web Worker while the
// page shows "reading … [Cancel]" (the tab never freezes; Cancel or leaving the page stops the
// worker). Resolves the Body, a line-numbered error, or 'cancelled'.
import { h, button } from './dom.ts';
import { buildObjBody, WORKER_ABOVE_CHARS, type ObjBuild } from '../formats/obj-build.ts';

export type ObjLoad = ObjBuild | { ok: false; cancelled: true };

export interface ObjLoadOptions {
  /** Stops the worker (pass ctx.signal). */
  signal: AbortSignal;
  /** Shows the progress element (with its Cancel button) while a worker reads; null when done. */
  busy(el: HTMLElement | null): void;
}

const mb = (n: number) => `${(n / 1048576).toFixed(1)} MB`;

export function loadObjBody(name: string, text: string, opts: ObjLoadOptions): Promise<ObjLoad> {
  if (text.length <= WORKER_ABOVE_CHARS || typeof Worker === 'undefined') return Promise.resolve(buildObjBody(name, text));
  return new Promise<ObjLoad>((resolve) => {
    let w: Worker;
    try {
      w = new Worker(new URL('./obj-worker.ts', import.meta.url), { type: 'module' });
    } catch {
      resolve(buildObjBody(name, text));
      return;
    }
    const t0 = performance.now();
    const elapsed = h('span', { class: 'muted', text: '' });
    let done = false;
    const finish = (r: ObjLoad) => {
      if (done) return;
      done = true;
      clearInterval(timer);
      w.terminate();
      opts.signal.removeEventListener('abort', cancel);
      opts.busy(null);
      resolve(r);
    };
    const cancel = () => finish({ ok: false, cancelled: true });
    const timer = setInterval(() => {
      elapsed.textContent = ` ${((performance.now() - t0) / 1000).toFixed(0)} s`;
    }, 500);
    opts.signal.addEventListener('abort', cancel);
    w.onmessage = (e: MessageEvent<ObjBuild>) => finish(e.data);
    w.onerror = (e) => {
      e.preventDefault();
      finish({ ok: false, line: 0, error: 'the background reader failed' });
    };
    opts.busy(
      h(
        'div',
        { class: 'notice info obj-busy', role: 'status' },
        `Reading ${name} (${mb(text.length)}) in the background…`,
        elapsed,
        ' ',
        button('Cancel', cancel, { class: 'small', 'data-action': 'cancel-obj' }),
      ),
    );
    w.postMessage({ name, text });
  });
}
