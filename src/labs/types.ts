// What a lab page module exports and what the app shell gives it.
export interface PageContext {
  /** The route's query (the part of the hash after '?'). */
  readonly query: URLSearchParams;
  /**
   * Writes the page's parameters into the hash. By default the history entry is replaced;
   * `push` adds one, so Back/Forward walk the states (the fractal explorer uses it).
   */
  setQuery(query: URLSearchParams, options?: { push?: boolean }): void;
  /** Called when the query of this route changes from outside (Back/Forward, an edited URL). */
  onQueryChange(fn: (query: URLSearchParams) => void): void;
  /** Registers clean-up for when the page is left (listeners, workers, animation frames). */
  onCleanup(fn: () => void): void;
  /** Shows a notice at the top of the page (problems with the hash, loaded files, …). */
  notice(text: string, kind?: 'info' | 'warn' | 'error'): void;
  /** Removes the notices. */
  clearNotices(): void;
  /** An AbortSignal that fires when the page is left. */
  readonly signal: AbortSignal;
}

export interface PageModule {
  mount(root: HTMLElement, ctx: PageContext): void | Promise<void>;
  /** The page's URL-hash parameter schema (src/ui/params.ts); exported so tests can reach every key. */
  schema?: Record<string, unknown>;
}

export interface LabEntry {
  /** Route name: #/<id>. */
  id: string;
  /** The assignment's number, 1–8. */
  lab: number;
  title: string;
  summary: string;
  /** Lazily loaded page. */
  load: () => Promise<PageModule>;
}
