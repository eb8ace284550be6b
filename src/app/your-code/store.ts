// The student's code, kept in the browser per lab page and function (never in the link): what the
// editor shows again after a reload, and what Export state / Import state carry. Also the function
// the page's chooser shows. Writes report why the browser refused them; they never throw.
import { storageProblemText } from '../persist.ts';

const PREFIX = 'icg:code:';
/** Largest source kept (and imported) per function: a longer one is refused, never cut. */
export const MAX_CODE_CHARS = 200_000;

const key = (route: string, name: string) => `${PREFIX}${route}:${name}`;
function storage(): Storage | null {
  try {
    return typeof localStorage !== 'undefined' ? localStorage : null;
  } catch {
    return null;
  }
}

export function readStorage(k: string): string | null {
  try {
    return storage()?.getItem(k) ?? null;
  } catch {
    return null;
  }
}
/** Writes (or, with null, removes) one entry; returns why the browser refused, or null. */
export function writeStorage(k: string, value: string | null): string | null {
  try {
    const s = storage();
    if (!s) return null;
    if (value === null) s.removeItem(k);
    else s.setItem(k, value);
    return null;
  } catch (e) {
    return storageProblemText(e);
  }
}

/** Why `code` is too long to keep, or null. */
export function tooLong(code: string): string | null {
  const n = (x: number) => x.toLocaleString('en-US');
  return code.length > MAX_CODE_CHARS ? `it is ${n(code.length)} characters long, over the ${n(MAX_CODE_CHARS)} this browser keeps` : null;
}

/** The localStorage key of a function's code (another tab's write is heard by it). */
export const codeKey = key;

export function loadCode(route: string, name: string): string | null {
  return readStorage(key(route, name));
}

/** Keeps (or, with null, forgets) the code; returns why it was refused (too long, the browser refused), or null. */
export function saveCode(route: string, name: string, code: string | null): string | null {
  return (code !== null ? tooLong(code) : null) ?? writeStorage(key(route, name), code);
}

/** Every function's kept code of a page, { name: source } (empty when none). */
export function codesOf(route: string): Record<string, string> {
  const out: Record<string, string> = {};
  try {
    const s = storage();
    if (!s) return out;
    const pre = key(route, '');
    for (let i = 0; i < s.length; i++) {
      const k = s.key(i);
      if (k?.startsWith(pre)) out[k.slice(pre.length)] = s.getItem(k) ?? '';
    }
  } catch {
    /* storage blocked: nothing to export */
  }
  return out;
}

/** The function the page's chooser showed last (null: the first). */
export function loadChosen(route: string): string | null {
  return readStorage(`icg:code-chosen:${route}`);
}
export function saveChosen(route: string, name: string): void {
  writeStorage(`icg:code-chosen:${route}`, name); // without it the chooser opens on the first function
}
