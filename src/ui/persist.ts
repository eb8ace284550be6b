// Each page's work (its URL-hash query) kept in localStorage across reloads and browser restarts.
// A shared link wins over the stored state; the stored state it replaces is kept one step back.
const PREFIX = 'icg-lab:v1:';

function storage(): Storage | null {
  try {
    return typeof localStorage !== 'undefined' ? localStorage : null;
  } catch {
    return null; // storage disabled (private mode, sandbox): the page still works, nothing is kept
  }
}

export function loadState(route: string): string | null {
  return storage()?.getItem(PREFIX + route) ?? null;
}
export function saveState(route: string, query: string): void {
  try {
    storage()?.setItem(PREFIX + route, query);
  } catch {
    /* quota exceeded: keep working without saving */
  }
}
export function clearState(route: string): void {
  storage()?.removeItem(PREFIX + route);
}
export function loadPrevious(route: string): string | null {
  return storage()?.getItem(PREFIX + 'previous:' + route) ?? null;
}
export function savePrevious(route: string, query: string): void {
  try {
    storage()?.setItem(PREFIX + 'previous:' + route, query);
  } catch {
    /* ignore */
  }
}

/** The exported state file: small JSON a student can hand in or load again. */
export interface StateFile {
  app: 'icg-lab';
  version: 1;
  route: string;
  params: Record<string, string>;
}

export function stateFile(route: string, query: URLSearchParams): StateFile {
  return { app: 'icg-lab', version: 1, route, params: Object.fromEntries(query.entries()) };
}

export function parseStateFile(text: string, route: string): { ok: true; query: URLSearchParams } | { ok: false; error: string } {
  let j: unknown;
  try {
    j = JSON.parse(text);
  } catch (e) {
    return { ok: false, error: `the file is not JSON (${(e as Error).message})` };
  }
  const o = j as Partial<StateFile>;
  if (!o || typeof o !== 'object' || o.app !== 'icg-lab' || typeof o.route !== 'string' || typeof o.params !== 'object' || o.params === null)
    return { ok: false, error: 'the file is not an ICG Lab state file (it needs "app": "icg-lab", "route" and "params")' };
  if (o.route !== route) return { ok: false, error: `the file is for the page #/${o.route}, not #/${route}` };
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(o.params)) {
    if (typeof v !== 'string' && typeof v !== 'number' && typeof v !== 'boolean') return { ok: false, error: `parameter "${k}" is not a plain value` };
    q.set(k, String(v));
  }
  return { ok: true, query: q };
}
