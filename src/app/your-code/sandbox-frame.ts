// The page's side of the sandbox's wall: a hidden iframe made for one run or check, sandboxed
// (`allow-scripts` only: an opaque origin, so nothing in it can reach the app's storage, cookies or
// URLs as the app's) and loaded from public/sandbox.html, which has its own CSP (no network at all;
// code may be compiled there, never in the app). The frame starts and stops workers on request and
// relays their messages; only strings cross, in both directions, and the page reads them as data.
import { MAX_ANSWER_CHARS } from './sandbox-source.ts';

/** The file of the sandbox frame, beside index.html (the app's base is './'). */
const FRAME_FILE = 'sandbox.html';

/** One worker in the frame. */
export interface FrameWorker {
  send(message: string): void;
  stop(): void;
}

export interface SandboxFrame {
  /** Starts a worker (it runs the frame's program); its messages go to onMessage, its end to onGone. */
  start(onMessage: (message: string) => void, onGone: (why: string) => void): FrameWorker;
  /** Removes the frame: every worker in it ends. */
  dispose(): void;
}

type FromFrame = { t: 'ready'; w: 0 } | { t: 'msg'; w: number; m: string } | { t: 'gone'; w: number; why: string };

function readFrame(data: unknown): FromFrame | null {
  if (typeof data !== 'string' || data.length > MAX_ANSWER_CHARS + 1000) return null;
  let d: unknown;
  try {
    d = JSON.parse(data);
  } catch {
    return null;
  }
  if (!d || typeof d !== 'object') return null;
  const r = d as Record<string, unknown>;
  if (typeof r.w !== 'number') return null;
  if (r.t === 'ready') return { t: 'ready', w: 0 };
  if (r.t === 'msg' && typeof r.m === 'string') return { t: 'msg', w: r.w, m: r.m };
  if (r.t === 'gone') return { t: 'gone', w: r.w, why: typeof r.why === 'string' ? r.why.slice(0, 300) : 'it ended' };
  return null;
}

/** Bytes every worker of the frame gets before its first request (Pyodide's runtime), copied into each. */
export type FrameFiles = Record<string, ArrayBuffer | string>;

/** Makes the frame; `program` is the workers' script (src/app/your-code/sandbox-source.ts), handed in as text. */
export function sandboxFrame(program: string, doc: Document = document, files: FrameFiles | null = null): SandboxFrame {
  const frame = doc.createElement('iframe');
  frame.setAttribute('sandbox', 'allow-scripts');
  frame.setAttribute('aria-hidden', 'true');
  frame.tabIndex = -1;
  frame.hidden = true;
  frame.title = 'the sandbox of your code';
  frame.className = 'yc-sandbox-frame';
  const view = doc.defaultView!;
  const workers = new Map<number, { onMessage: (m: string) => void; onGone: (why: string) => void }>();
  let ready = false;
  let disposed = false;
  let nextWorker = 1;
  const queue: string[] = []; // what was asked before the frame was ready

  const post = (o: object) => {
    const text = JSON.stringify(o);
    if (ready) frame.contentWindow?.postMessage(text, '*');
    else queue.push(text);
  };
  const onMessage = (e: MessageEvent) => {
    if (disposed || e.source !== frame.contentWindow) return;
    const m = readFrame(e.data);
    if (!m) return;
    if (m.t === 'ready') {
      if (ready) return;
      ready = true;
      frame.contentWindow!.postMessage(JSON.stringify({ t: 'program', w: 0, src: program }), '*');
      if (files) frame.contentWindow!.postMessage({ t: 'files', files }, '*');
      for (const text of queue.splice(0)) frame.contentWindow!.postMessage(text, '*');
      return;
    }
    const w = workers.get(m.w);
    if (!w) return;
    if (m.t === 'msg') w.onMessage(m.m);
    else {
      workers.delete(m.w);
      w.onGone(m.why);
    }
  };
  view.addEventListener('message', onMessage);
  frame.src = new URL(FRAME_FILE, doc.baseURI).href;
  doc.body.append(frame);

  return {
    start(onMsg, onGone) {
      const w = nextWorker++;
      if (disposed) {
        queueMicrotask(() => onGone('the sandbox was closed'));
        return { send() {}, stop() {} };
      }
      workers.set(w, { onMessage: onMsg, onGone });
      post({ t: 'start', w });
      return {
        send: (message) => workers.has(w) && post({ t: 'send', w, m: message }),
        stop: () => {
          if (workers.delete(w) && !disposed) post({ t: 'stop', w });
        },
      };
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      view.removeEventListener('message', onMessage);
      workers.clear();
      frame.remove();
    },
  };
}
