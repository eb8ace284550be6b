// The contract between the shell (router) and a page module.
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
  /** Shows a notice at the top of the page (problems with the hash, loaded files, …); the returned function removes it. */
  notice(text: string, kind?: 'info' | 'warn' | 'error'): () => void;
  /** Removes the notices. */
  clearNotices(): void;
  /** An AbortSignal that fires when the page is left. */
  readonly signal: AbortSignal;
  /** The page's heading and lead paragraph (a lab's about.json): the page kit puts them on top. */
  readonly header?: { heading: string; lead: string };
}

export interface PageModule {
  mount(root: HTMLElement, ctx: PageContext): void | Promise<void>;
  /** The page's URL-hash parameter schema (src/formats/params.ts); exported so tests can reach every key. */
  schema?: Record<string, unknown>;
}
