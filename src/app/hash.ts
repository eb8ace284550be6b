// The app's addresses: '#/<route>?<query>', and the mark on the history entries the app made itself.
/** history.state of every entry this app made or adopted: going back to one is not "opening a link". */
export const OWN = { icgLab: 1 } as const;
export const isOwnEntry = () => (history.state as { icgLab?: unknown } | null)?.icgLab === 1;

export interface Route {
  path: string;
  query: URLSearchParams;
}

export function parseHash(hash: string): Route {
  const body = hash.replace(/^#/, '');
  const q = body.indexOf('?');
  const pathPart = (q >= 0 ? body.slice(0, q) : body).replace(/^\/+/, '').replace(/\/+$/, '');
  let query: URLSearchParams;
  try {
    query = new URLSearchParams(q >= 0 ? body.slice(q + 1) : '');
  } catch {
    query = new URLSearchParams();
  }
  return { path: pathPart, query };
}
