// The student's code, kept in the browser per lab page and function (never in the link): what the
// editor shows again after a reload, and what Export state / Import state carry.
const PREFIX = 'icg:code:';
/** Largest source kept (and imported) per function. */
export const MAX_CODE_CHARS = 200_000;

const key = (route: string, name: string) => `${PREFIX}${route}:${name}`;
function storage(): Storage | null {
  try {
    return typeof localStorage !== 'undefined' ? localStorage : null;
  } catch {
    return null;
  }
}

export function loadCode(route: string, name: string): string | null {
  try {
    return storage()?.getItem(key(route, name)) ?? null;
  } catch {
    return null;
  }
}

/** Keeps (or, with null, forgets) the code; returns why the browser refused, or null. */
export function saveCode(route: string, name: string, code: string | null): string | null {
  try {
    const s = storage();
    if (!s) return null;
    if (code === null) s.removeItem(key(route, name));
    else s.setItem(key(route, name), code.slice(0, MAX_CODE_CHARS));
    return null;
  } catch (e) {
    return e instanceof Error ? `${e.name}: ${e.message}` : String(e);
  }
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
