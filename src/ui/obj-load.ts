// Reading a user's OBJ text on a page: always in a Web Worker (even a course model of a few hundred
// kB stalls the page's thread for a second on a busy machine), so the tab never freezes; a file
// above WORKER_ABOVE_CHARS shows "reading … [Cancel]" at once, a smaller one only if it is still
// being read after NOTICE_AFTER_MS. Cancel or leaving the page stops the worker. Resolves the Body,
// a line-numbered error, or 'cancelled'. Only where there is no Worker (Node) is it read here.
import { h, button } from './dom.ts';
import { buildObjBody, WORKER_ABOVE_CHARS, type ObjBuild } from '../formats/obj-build.ts';

export type ObjLoad = ObjBuild | { ok: false; cancelled: true };

export interface ObjLoadOptions {
  /** Stops the worker (pass ctx.signal). */
  signal: AbortSignal;
  /** Shows the progress element (with its Cancel button) while a worker reads; null when done. */
  busy(el: HTMLElement | null): void;
}

const mb = (n: number) => (n >= 1048576 ? `${(n / 1048576).toFixed(1)} MB` : `${Math.ceil(n / 1024)} kB`);
/** A small file's reading notice waits this long (most are read by then: no notice flashes by). */
const NOTICE_AFTER_MS = 400;

export function loadObjBody(name: string, text: string, opts: ObjLoadOptions): Promise<ObjLoad> {
  if (typeof Worker === 'undefined') return Promise.resolve(buildObjBody(name, text));
  return new Promise<ObjLoad>((resolve) => {
    let w: Worker;
    try {
      w = new Worker(new URL('./obj-worker.ts', import.meta.url), { type: 'module' });
    } catch {
      resolve(buildObjBody(name, text));
      return;
    }
    const t0 = performance.now();
    let done = false,
      shown = false,
      timer: ReturnType<typeof setInterval> | undefined;
    const finish = (r: ObjLoad) => {
      if (done) return;
      done = true;
      clearTimeout(later);
      clearInterval(timer);
      w.terminate();
      opts.signal.removeEventListener('abort', cancel);
      if (shown) opts.busy(null);
      resolve(r);
    };
    const cancel = () => finish({ ok: false, cancelled: true });
    const notice = () => {
      if (done) return;
      shown = true;
      const elapsed = h('span', { class: 'muted', text: '' });
      timer = setInterval(() => {
        elapsed.textContent = ` ${((performance.now() - t0) / 1000).toFixed(0)} s`;
      }, 500);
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
    };
    const later = text.length > WORKER_ABOVE_CHARS ? undefined : setTimeout(notice, NOTICE_AFTER_MS);
    opts.signal.addEventListener('abort', cancel);
    w.onmessage = (e: MessageEvent<ObjBuild>) => finish(e.data);
    w.onerror = (e) => {
      e.preventDefault();
      finish({ ok: false, line: 0, error: 'the background reader failed' });
    };
    if (later === undefined) notice();
    w.postMessage({ name, text });
  });
}
