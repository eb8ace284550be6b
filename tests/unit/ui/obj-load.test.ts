// Reading a user's OBJ on a page (src/ui/obj-load.ts): every file, however small, is parsed and
// built in the Web Worker (a course model of 455 kB on the main thread stalled the page for up to
// a second), with a stand-in Worker that runs the worker's code (src/ui/obj-worker.ts) on the
// message it is posted; the notice with Cancel shows only for a file that takes a while.
import { describe, it, expect, afterEach, vi } from 'vitest';
import { loadObjBody } from '../../../src/ui/obj-load.ts';
import { buildObjBody, WORKER_ABOVE_CHARS } from '../../../src/formats/obj-build.ts';

const TET = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';

/** A Worker stand-in: records what it is made with and posted, and answers with buildObjBody a moment later. */
class FakeWorker {
  static made: FakeWorker[] = [];
  onmessage: ((e: MessageEvent) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  terminated = false;
  posted: { name: string; text: string } | null = null;
  constructor(readonly url: URL) {
    FakeWorker.made.push(this);
  }
  postMessage(m: { name: string; text: string }) {
    this.posted = m;
    setTimeout(() => this.onmessage?.({ data: buildObjBody(m.name, m.text) } as MessageEvent), 1);
  }
  terminate() {
    this.terminated = true;
  }
}

afterEach(() => {
  vi.unstubAllGlobals();
  FakeWorker.made = [];
});

describe('reading an OBJ on a page', () => {
  it('parses a small file in the worker too (nothing on the page’s thread), and ends the worker', async () => {
    vi.stubGlobal('Worker', FakeWorker);
    const shown: (unknown | null)[] = [];
    expect(TET.length).toBeLessThan(WORKER_ABOVE_CHARS);
    const r = await loadObjBody('tet.obj', TET, { signal: new AbortController().signal, busy: (el) => shown.push(el) });
    expect(FakeWorker.made).toHaveLength(1);
    expect(FakeWorker.made[0].url.pathname).toMatch(/obj-worker\.ts$/);
    expect(FakeWorker.made[0].posted).toEqual({ name: 'tet.obj', text: TET });
    expect(FakeWorker.made[0].terminated).toBe(true);
    expect(r.ok && r.body.faceCount).toBe(4);
    expect(shown.filter((x) => x !== null)).toEqual([]); // done at once: no "Reading … in the background" flashing by
  });

  it('gives a malformed file’s line from the worker', async () => {
    vi.stubGlobal('Worker', FakeWorker);
    const r = await loadObjBody('bad.obj', 'v 0 0 0\nf 1 2 3\n', { signal: new AbortController().signal, busy: () => {} });
    expect(r.ok).toBe(false);
    expect(!r.ok && 'line' in r && r.line).toBe(2);
  });

  it('reads on the calling thread only where there is no Worker (Node)', async () => {
    const r = await loadObjBody('tet.obj', TET, { signal: new AbortController().signal, busy: () => {} });
    expect(r.ok && r.body.faceCount).toBe(4);
  });
});
