// The exported state file of a page ("Export state" / "Import state…"): small JSON a student can
// hand in or load again, holding the page's route, its link parameters as text and, when there is
// any, the code the student wrote in the "Your code" panel ({ function name: source }).
/** The exported state file: small JSON a student can hand in or load again. */
export interface StateFile {
  app: 'icg-lab';
  version: 1;
  route: string;
  params: Record<string, string>;
  /** The page's "Your code" sources by function name; absent in files without code (and older ones). */
  code?: Record<string, string>;
}

/** Largest source taken from a state file per function. */
const MAX_FILE_CODE_CHARS = 200_000;
// a function name, with .py for the Python code kept beside the JavaScript
const NAME = /^[A-Za-z_$][\w$]{0,63}(\.py)?$/;

export function stateFile(route: string, query: URLSearchParams, code?: Record<string, string>): StateFile {
  const f: StateFile = { app: 'icg-lab', version: 1, route, params: Object.fromEntries(query.entries()) };
  if (code && Object.keys(code).length) f.code = { ...code };
  return f;
}

export function parseStateFile(
  text: string,
  route: string,
): { ok: true; query: URLSearchParams; code: Record<string, string> } | { ok: false; error: string } {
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
  const code = parseCode(o.code);
  return typeof code === 'string' ? { ok: false, error: code } : { ok: true, query: q, code };
}

/** A state file's "code" ({} when absent), or what is wrong with it. */
function parseCode(c: unknown): Record<string, string> | string {
  const code: Record<string, string> = {};
  if (c === undefined) return code;
  if (!c || typeof c !== 'object' || Array.isArray(c)) return '"code" is not a list of { function name: source }';
  for (const [name, src] of Object.entries(c)) {
    if (!NAME.test(name)) return `"code" names a function "${name.slice(0, 40)}" that is not a JavaScript name`;
    if (typeof src !== 'string') return `the code of "${name}" is not text`;
    if (src.length > MAX_FILE_CODE_CHARS) return `the code of "${name}" is too long (over ${MAX_FILE_CODE_CHARS} characters)`;
    code[name] = src;
  }
  return code;
}
