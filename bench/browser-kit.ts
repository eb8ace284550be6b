// What the in-page benches (bench/*-browser-entry.ts) share: the lines they print, shown in the
// page's <pre id="out"> and handed to the Node runner (bench/browser-page.ts) as window.__bench.
const out = document.getElementById('out')!;
const lines: string[] = [];

export function log(s: string): void {
  lines.push(s);
  out.textContent = lines.join('\n');
}

export const median = (t: number[]): number => t.sort((a, b) => a - b)[Math.floor(t.length / 2)];
export const pause = (): Promise<unknown> => new Promise((r) => setTimeout(r, 0));

/** The bench is done: the runner reads the lines (and anything else in `extra`). */
export function finish(extra: Record<string, unknown> = {}): void {
  (window as unknown as { __bench: unknown }).__bench = { lines, ...extra };
}

/** The bench failed: the runner throws this error. */
export function fail(e: unknown): void {
  (window as unknown as { __bench: unknown }).__bench = { error: String(e) };
}
