// The exported state file of a page ("Save state…" / "Open state…"): small JSON a student can hand
// in or load again, holding the page's route and its link parameters as text.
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
  if (
    !o ||
    typeof o !== 'object' ||
    o.app !== 'icg-lab' ||
    typeof o.route !== 'string' ||
    typeof o.params !== 'object' ||
    o.params === null
  )
    return { ok: false, error: 'the file is not an ICG Lab state file (it needs "app": "icg-lab", "route" and "params")' };
  if (o.route !== route) return { ok: false, error: `the file is for the page #/${o.route}, not #/${route}` };
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(o.params)) {
    if (typeof v !== 'string' && typeof v !== 'number' && typeof v !== 'boolean')
      return { ok: false, error: `parameter "${k}" is not a plain value` };
    q.set(k, String(v));
  }
  return { ok: true, query: q };
}
