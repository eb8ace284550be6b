// src/ui/obj-store.ts against a small in-memory IndexedDB (the real one is exercised by the
// dropped-OBJ tests of tests/e2e/body, projection and bezier.spec.ts) and without any: it fails
// soft, never throws or rejects.
import { describe, it, expect, vi, afterEach } from 'vitest';

type Store = Map<unknown, unknown>;
/** Just enough of IndexedDB for obj-store: open (with upgrade), one store, put / get / delete. */
function fakeIndexedDB(mode: 'ok' | 'open-error' | 'open-throws' | 'tx-throws' = 'ok') {
  const stores = new Map<string, Store>();
  const db = {
    objectStoreNames: { contains: (n: string) => stores.has(n) },
    createObjectStore: (n: string) => {
      stores.set(n, new Map());
    },
    onversionchange: null as unknown,
    close() {},
    transaction(name: string) {
      if (mode === 'tx-throws') throw new Error('InvalidStateError');
      const m = stores.get(name)!;
      const tx: Record<string, unknown> & { oncomplete?: () => void } = {};
      const req = (fn: () => unknown) => {
        const r: { result?: unknown; onsuccess?: () => void } = {};
        queueMicrotask(() => {
          r.result = fn();
          r.onsuccess?.();
          queueMicrotask(() => tx.oncomplete?.());
        });
        return r;
      };
      tx.objectStore = () => ({
        put: (v: unknown, k: unknown) =>
          req(() => {
            m.set(k, structuredClone(v));
            return k;
          }),
        get: (k: unknown) => req(() => m.get(k)),
        delete: (k: unknown) =>
          req(() => {
            m.delete(k);
          }),
      });
      return tx;
    },
  };
  return {
    stores,
    open() {
      if (mode === 'open-throws') throw new Error('SecurityError');
      const r: { result?: unknown; error?: unknown; onsuccess?: () => void; onerror?: () => void; onupgradeneeded?: () => void } = {};
      setTimeout(() => {
        if (mode === 'open-error') {
          r.error = new Error('denied');
          r.onerror?.();
          return;
        }
        r.result = db;
        if (!stores.size) r.onupgradeneeded?.();
        r.onsuccess?.();
      });
      return r;
    },
  };
}

async function fresh(idb?: unknown) {
  vi.resetModules();
  vi.unstubAllGlobals();
  if (idb !== undefined) vi.stubGlobal('indexedDB', idb);
  return import('../../../src/ui/obj-store.ts');
}
afterEach(() => vi.unstubAllGlobals());

describe('obj-store', () => {
  it('without IndexedDB: save says unavailable, load gives null, nothing throws', async () => {
    const s = await fresh();
    expect(await s.saveLastObj('a.obj', 'v 0 0 0')).toBe('unavailable');
    expect(await s.loadLastObj()).toBeNull();
    await expect(s.clearLastObj()).resolves.toBeUndefined();
    expect(s.storeMessage('unavailable', 'a.obj')).toMatch(/not kept/);
  });
  it('keeps the last file per slot; a later save replaces it; clear forgets it', async () => {
    const idb = fakeIndexedDB();
    const s = await fresh(idb);
    expect(await s.loadLastObj('body')).toBeNull();
    expect(await s.saveLastObj('a.obj', 'v 1 2 3\n', 'body')).toBe('saved');
    expect(await s.saveLastObj('b.obj', 'v 4 5 6\n', 'bezier')).toBe('saved');
    expect(await s.loadLastObj('body')).toEqual({ name: 'a.obj', text: 'v 1 2 3\n' });
    expect(await s.saveLastObj('c.obj', 'v 7 8 9\n', 'body')).toBe('saved');
    expect(await s.loadLastObj('body')).toEqual({ name: 'c.obj', text: 'v 7 8 9\n' });
    expect(await s.loadLastObj('bezier')).toEqual({ name: 'b.obj', text: 'v 4 5 6\n' });
    await s.clearLastObj('body');
    expect(await s.loadLastObj('body')).toBeNull();
    expect(await s.loadLastObj('bezier')).not.toBeNull();
    expect(s.storeMessage('saved', 'x')).toBe('');
  });
  it('a file above the limit is not kept, and the older one of that slot is forgotten', async () => {
    const s = await fresh(fakeIndexedDB());
    await s.saveLastObj('small.obj', 'v 0 0 0\n');
    const big = 'v 0 0 0\n'.repeat(Math.ceil((s.MAX_STORED_OBJ_CHARS + 1) / 8));
    expect(await s.saveLastObj('big.obj', big)).toBe('too-large');
    expect(await s.loadLastObj()).toBeNull();
    expect(s.storeMessage('too-large', 'big.obj')).toMatch(/big\.obj is larger than 16 MB/);
  });
  it('a record that is not a stored file reads as none', async () => {
    const idb = fakeIndexedDB();
    const s = await fresh(idb);
    await s.saveLastObj('a.obj', 'x');
    idb.stores.get('last-obj')!.set('obj', { name: 3, text: null });
    expect(await s.loadLastObj()).toBeNull();
  });
  it.each(['open-error', 'open-throws', 'tx-throws'] as const)('a broken database (%s) fails soft', async (mode) => {
    const s = await fresh(fakeIndexedDB(mode));
    expect(await s.saveLastObj('a.obj', 'v 0 0 0')).toBe('unavailable');
    expect(await s.loadLastObj()).toBeNull();
    await expect(s.clearLastObj()).resolves.toBeUndefined();
  });
});
