// Each page's work (its URL-hash query) kept in localStorage across reloads and browser restarts,
// and a short history per page of every state a link, an import, a reset or another tab replaced
// ("Earlier work"), so that nothing typed is ever lost. Writes that the browser refuses (storage
// full or blocked) are reported through onStorageProblem; the page keeps working.
const PREFIX = 'icg-lab:v1:';
/** How many earlier states a page keeps (newest first, each query once). */
export const HISTORY_MAX = 20;

/** Why a state went into the history: the one-line reason the list shows. */
export type Replaced = 'link' | 'import' | 'reset' | 'other-tab' | 'restore' | 'earlier';
export const REPLACED_TEXT: Record<Replaced, string> = {
  link: 'replaced by a link',
  import: 'replaced by an import',
  reset: 'replaced by a reset',
  'other-tab': 'saved in another tab',
  restore: 'replaced by restoring earlier work',
  earlier: 'kept from before',
};
export interface HistoryEntry {
  /** The page's query, as the URL carries it. */
  q: string;
  /** When it was replaced (ms since 1970); 0 when not known (kept by an older version). */
  t: number;
  why: Replaced;
}

let problem: (why: string) => void = () => {};
/** Who hears that a write was refused (the router shows it once per page visit). */
export function onStorageProblem(fn: (why: string) => void): void {
  problem = fn;
}

/** A sentence for a refused storage access: what the student can understand of the browser's error. */
export function storageProblemText(e: unknown): string {
  const name = e instanceof Error || (typeof e === 'object' && e !== null && 'name' in e) ? String((e as { name: unknown }).name) : '';
  if (name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED')
    return 'the browser’s storage for this site is full (QuotaExceededError)';
  if (name === 'SecurityError') return 'the browser blocks storage for this site (SecurityError: cookies and site data may be disabled)';
  const msg = e instanceof Error ? e.message : String(e);
  return `the browser refused to store it (${name ? name + ': ' : ''}${msg})`;
}

/** localStorage, or why it cannot be used (null storage and no error: there is none, as in Node). */
function local(): { s: Storage | null; error?: unknown } {
  try {
    return { s: typeof localStorage !== 'undefined' ? localStorage : null };
  } catch (e) {
    return { s: null, error: e }; // storage disabled (private mode, sandbox, blocked cookies)
  }
}
function session(): Storage | null {
  try {
    return typeof sessionStorage !== 'undefined' ? sessionStorage : null;
  } catch {
    return null;
  }
}
function read(key: string): string | null {
  try {
    return local().s?.getItem(key) ?? null;
  } catch {
    return null;
  }
}
/** Every localStorage write goes through here: a refusal is reported, never thrown. */
function write(key: string, value: string | null): boolean {
  const { s, error } = local();
  if (!s) {
    if (error !== undefined) problem(storageProblemText(error));
    return false;
  }
  try {
    if (value === null) s.removeItem(key);
    else s.setItem(key, value);
    return true;
  } catch (e) {
    problem(storageProblemText(e));
    return false;
  }
}

export function loadState(route: string): string | null {
  return read(PREFIX + route);
}
export function saveState(route: string, query: string): boolean {
  return write(PREFIX + route, query);
}
export function clearState(route: string): void {
  write(PREFIX + route, null);
}

/** The page's earlier states, newest first. The one-slot "previous" of older versions is read too. */
export function loadHistory(route: string): HistoryEntry[] {
  let list: HistoryEntry[] = [];
  try {
    const j = JSON.parse(read(PREFIX + 'history:' + route) ?? '[]') as unknown;
    if (Array.isArray(j))
      list = j
        .filter(
          (e): e is HistoryEntry =>
            !!e &&
            typeof e === 'object' &&
            typeof e.q === 'string' &&
            typeof e.t === 'number' &&
            e.t >= 0 &&
            e.t <= 8.64e15 &&
            typeof e.why === 'string' &&
            Object.hasOwn(REPLACED_TEXT, e.why),
        )
        .map((e) => ({ q: e.q, t: e.t, why: e.why }));
  } catch {
    /* a damaged list is read as empty; the next write replaces it */
  }
  const old = read(PREFIX + 'previous:' + route);
  if (old !== null && old !== '' && !list.some((e) => e.q === old)) list.push({ q: old, t: 0, why: 'earlier' });
  return list.slice(0, HISTORY_MAX);
}
function saveHistory(route: string, list: HistoryEntry[]): void {
  if (write(PREFIX + 'history:' + route, JSON.stringify(list.slice(0, HISTORY_MAX)))) write(PREFIX + 'previous:' + route, null);
}

/**
 * Keeps a state that is about to be replaced: first in the page's history, the same query only
 * once, at most HISTORY_MAX entries. The defaults (an empty query) are not kept: Reset brings them.
 */
export function keepState(route: string, query: string | null, why: Replaced, now = Date.now()): void {
  if (query === null || query === '') return;
  const list = loadHistory(route).filter((e) => e.q !== query);
  list.unshift({ q: query, t: now, why });
  saveHistory(route, list);
}
/** Takes a state out of the history (it is the page's state again). */
export function dropState(route: string, query: string): void {
  const list = loadHistory(route);
  if (list.some((e) => e.q === query))
    saveHistory(
      route,
      list.filter((e) => e.q !== query),
    );
}

/** The query this browser tab last wrote for a page (sessionStorage: per tab, survives a reload). */
export function loadTabState(route: string): string | null {
  try {
    return session()?.getItem(PREFIX + 'tab:' + route) ?? null;
  } catch {
    return null;
  }
}
export function saveTabState(route: string, query: string): void {
  try {
    session()?.setItem(PREFIX + 'tab:' + route, query);
  } catch {
    /* without it another tab's save is still kept, only labelled less precisely */
  }
}

/**
 * A state in one line: the parameters that differ from `base` (the page's defaults, when known),
 * values shortened ("x1=77, algo=float"); the defaults themselves read "the assignment’s example".
 */
export function summarize(query: string, base?: URLSearchParams, max = 70): string {
  let parts: string[];
  try {
    parts = [...new URLSearchParams(query).entries()]
      .filter(([k, v]) => base?.get(k) !== v)
      .map(([k, v]) => `${k}=${v.length > 24 ? v.slice(0, 23) + '…' : v}`);
  } catch {
    parts = [query];
  }
  let out = '';
  for (const p of parts) {
    const next = out ? `${out}, ${p}` : p;
    if (next.length > max) return (out || p.slice(0, max - 1)) + ', …';
    out = next;
  }
  return out || 'the assignment’s example';
}
