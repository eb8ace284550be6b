// Keeping the student's code without ever losing a version: what an import, a reset, another tab,
// an emptied editor or a restore replaces goes into the page's code history first (shown in
// "Earlier work" beside the page's states, each restorable); a version that cannot be kept first is
// not replaced. The editor's text is kept by one keeper per function (codeKeeper), which knows what
// this tab last read or wrote, so that another tab's newer code is told apart from its own.
import { loadCode, saveCode, writeStorage, readStorage, tooLong } from './store.ts';

/** How many replaced versions a page keeps (newest first, each function's text once). */
const CODE_HISTORY_MAX = 20;

export type CodeReplaced = 'import' | 'reset' | 'other-tab' | 'restore' | 'cleared';
export const CODE_REPLACED_TEXT: Record<CodeReplaced, string> = {
  import: 'replaced by an import',
  reset: 'replaced by Reset to starter',
  'other-tab': 'saved in another tab',
  restore: 'replaced by restoring earlier work',
  cleared: 'replaced by an emptied editor',
};
export interface CodeEntry {
  /** The function's name ("line"). */
  name: string;
  code: string;
  /** When it was replaced (ms since 1970). */
  t: number;
  why: CodeReplaced;
}

const historyKey = (route: string) => `icg:code-history:${route}`;
const blank = (s: string | null) => s === null || s.trim() === '';

export function loadCodeHistory(route: string): CodeEntry[] {
  try {
    const j = JSON.parse(readStorage(historyKey(route)) ?? '[]') as unknown;
    if (!Array.isArray(j)) return [];
    return j
      .filter(
        (e): e is CodeEntry =>
          !!e &&
          typeof e === 'object' &&
          typeof e.name === 'string' &&
          typeof e.code === 'string' &&
          typeof e.t === 'number' &&
          e.t >= 0 &&
          e.t <= 8.64e15 &&
          typeof e.why === 'string' &&
          Object.hasOwn(CODE_REPLACED_TEXT, e.why),
      )
      .map((e) => ({ name: e.name, code: e.code, t: e.t, why: e.why }))
      .slice(0, CODE_HISTORY_MAX);
  } catch {
    return []; // a damaged list is read as empty; the next write replaces it
  }
}

const listeners = new Set<(route: string) => void>();
/** Who hears that a page's code history or kept code changed in this tab (the Earlier work list, the panel). */
export function onCodeHistory(fn: (route: string) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}
const restored = new Set<(route: string, name: string, code: string) => void>();
/** Who hears that earlier code was restored into storage (the panel shows it in its editor). */
export function onCodeRestored(fn: (route: string, name: string, code: string) => void): () => void {
  restored.add(fn);
  return () => restored.delete(fn);
}

/**
 * Writes the history; when the storage is full the oldest entries give way, but never the newest
 * one. Returns why the browser refused, or null.
 */
function saveCodeHistory(route: string, list: CodeEntry[]): string | null {
  let l = list.slice(0, CODE_HISTORY_MAX);
  for (;;) {
    const refused = writeStorage(historyKey(route), l.length ? JSON.stringify(l) : null);
    if (!refused || l.length <= 1) {
      for (const fn of listeners) fn(route);
      return refused;
    }
    l = l.slice(0, -1);
  }
}

/** Keeps a version of a function's code in the page's history (the same text once, newest first); returns why not, or null. */
export function keepCode(route: string, name: string, code: string, why: CodeReplaced, now = Date.now()): string | null {
  const list = loadCodeHistory(route).filter((e) => !(e.name === name && e.code === code));
  list.unshift({ name, code, t: now, why });
  return saveCodeHistory(route, list);
}
function dropCode(route: string, name: string, code: string): void {
  const list = loadCodeHistory(route);
  const rest = list.filter((e) => !(e.name === name && e.code === code));
  if (rest.length < list.length) saveCodeHistory(route, rest);
}

/** An earlier version back as the kept code; the code it replaces is kept in turn. Returns why not, or null. */
export function restoreCode(route: string, e: CodeEntry): string | null {
  const stored = loadCode(route, e.name);
  if (!blank(stored) && stored !== e.code) {
    const refused = keepCode(route, e.name, stored!, 'restore');
    if (refused) return refused;
  }
  const refused = saveCode(route, e.name, e.code);
  if (refused) return refused;
  dropCode(route, e.name, e.code);
  for (const fn of restored) fn(route, e.name, e.code);
  return null;
}

/** An import's code into storage, each function's replaced code kept first; the sentences of what was refused. */
export function importCode(route: string, code: Record<string, string>): string[] {
  const problems: string[] = [];
  for (const [name, text] of Object.entries(code)) {
    const stored = loadCode(route, name);
    const refused = (!blank(stored) && stored !== text ? keepCode(route, name, stored!, 'import') : null) ?? saveCode(route, name, text);
    if (refused) problems.push(`the code of ${name} could not be kept (${refused})`);
  }
  return problems;
}

export interface CodeKeeper {
  /** What this tab last read from storage or wrote to it (null: nothing kept, the starter). */
  readonly kept: string | null;
  /** Keeps the editor's text; returns why it was not kept (too long, storage refused), or null. */
  save(text: string): string | null;
  /** Another tab's write that the editor now shows: this tab's own from now on. */
  heard(value: string | null): void;
  /** Replaces the editor's `text` by `code` (null: the starter), keeping `text` first; returns why not, or null. */
  replace(text: string, code: string | null, why: CodeReplaced): string | null;
}

export function codeKeeper(route: string, name: string, starter: string): CodeKeeper {
  let kept = loadCode(route, name);
  let good = blank(kept) ? null : kept; // the last version with something in it, for a refused write
  /** Another tab's write since this tab's last read or write: kept before it is replaced. */
  const keepOthers = (text: string): string | null => {
    const stored = loadCode(route, name);
    return stored !== null && stored !== kept && stored !== text && !blank(stored) ? keepCode(route, name, stored, 'other-tab') : null;
  };
  return {
    get kept() {
      return kept;
    },
    save(text) {
      const long = tooLong(text);
      if (long) return long;
      const stored = loadCode(route, name);
      const first =
        keepOthers(text) ?? (blank(text) && !blank(stored) && stored !== text ? keepCode(route, name, stored!, 'cleared') : null);
      if (first) return first;
      const refused = saveCode(route, name, text);
      if (refused) {
        // an emptied editor on the way to a text too large for the storage: the last good version comes back
        if (good !== null && blank(loadCode(route, name)) && !saveCode(route, name, good)) {
          kept = good;
          dropCode(route, name, good);
        }
        return refused;
      }
      kept = text;
      if (!blank(text)) good = text;
      return null;
    },
    heard(value) {
      kept = value;
      if (!blank(value)) good = value;
    },
    replace(text, code, why) {
      const refused =
        keepOthers(text) ??
        (!blank(text) && text !== starter && text !== code ? keepCode(route, name, text, why) : null) ??
        saveCode(route, name, code);
      if (refused) return refused;
      kept = code;
      if (!blank(code)) good = code;
      return null;
    },
  };
}
