// The last OBJ file a page was given (dropped or picked), kept in IndexedDB so that a reload or a
// browser restart brings the user's body back (the hash only says e.g. `body=file`). One record
// per slot (a page uses its route as the slot). Files above MAX_STORED_OBJ_CHARS are not kept:
// saveLastObj then resolves 'too-large' and the page says so. Everything fails soft: without
// IndexedDB (private mode, Node, a blocked or broken database) save resolves 'unavailable', load
// resolves null, and nothing throws or rejects.
//
// Pages do not call it themselves: the body source (body-source.ts) keeps a file after it parsed
// and brings it back for a link that says `<key>=file`, with the page's route as the slot.

const DB_NAME = 'icg-lab';
const STORE = 'last-obj';
const VERSION = 1;
const DEFAULT_SLOT = 'obj';

/** Largest kept file, in characters of text (about bytes for OBJ files, which are ASCII). */
export const MAX_STORED_OBJ_CHARS = 16 * 1024 * 1024;

export interface StoredObj {
  name: string;
  text: string;
}

export type SaveResult = 'saved' | 'too-large' | 'unavailable';

let dbPromise: Promise<IDBDatabase | null> | null = null;

function factory(): IDBFactory | null {
  try {
    return typeof indexedDB !== 'undefined' && indexedDB ? indexedDB : null;
  } catch {
    return null; // a sandboxed frame may throw on access
  }
}

function open(): Promise<IDBDatabase | null> {
  if (dbPromise) return dbPromise;
  const f = factory();
  if (!f) return Promise.resolve(null);
  dbPromise = new Promise<IDBDatabase | null>((resolve) => {
    let req: IDBOpenDBRequest;
    try {
      req = f.open(DB_NAME, VERSION);
    } catch {
      resolve(null);
      return;
    }
    req.onupgradeneeded = () => {
      try {
        if (!req.result.objectStoreNames.contains(STORE)) req.result.createObjectStore(STORE);
      } catch {
        /* the open then fails and resolves null below */
      }
    };
    req.onsuccess = () => {
      const db = req.result;
      db.onversionchange = () => {
        db.close();
        dbPromise = null;
      };
      resolve(db);
    };
    req.onerror = () => resolve(null);
    req.onblocked = () => resolve(null);
  }).then((db) => {
    if (!db) dbPromise = null; // try again next time
    return db;
  });
  return dbPromise;
}

/** Runs one request in a transaction; resolves its result, or `fallback` on any failure. */
async function run<T>(mode: IDBTransactionMode, fn: (s: IDBObjectStore) => IDBRequest, fallback: T): Promise<T> {
  const db = await open();
  if (!db) return fallback;
  return new Promise<T>((resolve) => {
    try {
      const tx = db.transaction(STORE, mode);
      const req = fn(tx.objectStore(STORE));
      let value: T = fallback;
      req.onsuccess = () => {
        value = req.result as T;
      };
      tx.oncomplete = () => resolve(mode === 'readonly' ? value : (true as T));
      tx.onerror = () => resolve(fallback);
      tx.onabort = () => resolve(fallback);
    } catch {
      resolve(fallback);
    }
  });
}

const isStored = (v: unknown): v is StoredObj =>
  !!v && typeof v === 'object' && typeof (v as StoredObj).name === 'string' && typeof (v as StoredObj).text === 'string';

/** Keeps `text` as the slot's last OBJ file (replacing the one before). */
export async function saveLastObj(name: string, text: string, slot = DEFAULT_SLOT): Promise<SaveResult> {
  if (typeof name !== 'string' || typeof text !== 'string') return 'unavailable';
  if (text.length > MAX_STORED_OBJ_CHARS) {
    await clearLastObj(slot); // an older, smaller file must not come back in its place
    return 'too-large';
  }
  const ok = await run<boolean>('readwrite', (s) => s.put({ name: name.slice(0, 300), text, saved: Date.now() }, slot), false);
  return ok ? 'saved' : 'unavailable';
}

/** The slot's last OBJ file, or null (none kept, or no IndexedDB). */
export async function loadLastObj(slot = DEFAULT_SLOT): Promise<StoredObj | null> {
  const v = await run<unknown>('readonly', (s) => s.get(slot), null);
  return isStored(v) ? { name: v.name, text: v.text } : null;
}

/** Forgets the slot's file. */
export async function clearLastObj(slot = DEFAULT_SLOT): Promise<void> {
  await run<boolean>('readwrite', (s) => s.delete(slot), false);
}

/** A sentence for the page after saveLastObj. */
export function storeMessage(r: SaveResult, name: string): string {
  if (r === 'saved') return '';
  if (r === 'too-large')
    return `${name} is larger than ${MAX_STORED_OBJ_CHARS / 1048576} MB, so it is not kept: after a reload the page shows a bundled body.`;
  return 'This browser does not let the page keep files (IndexedDB is unavailable), so the body is not kept across reloads.';
}
