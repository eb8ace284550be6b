// Hash router: '#/<route>?<query>'. Mounts the lab page for a route, gives it a PageContext and
// cleans up when it is left. An error in a page shows a panel; the rest of the app keeps working.
import type { PageContext, PageModule } from '../labs/types.ts';
import { h, clear } from './dom.ts';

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

export type Resolve = (path: string) => { title: string; load: () => Promise<PageModule> };

export class Router {
  private current: { path: string; cleanups: (() => void)[]; queryFns: ((q: URLSearchParams) => void)[]; abort: AbortController; lastHash: string } | null = null;
  private generation = 0;

  constructor(
    private outlet: HTMLElement,
    private resolve: Resolve,
    private onNavigate: (path: string) => void = () => {},
  ) {
    window.addEventListener('hashchange', () => this.sync());
    window.addEventListener('popstate', () => this.sync());
  }

  start(): void {
    this.sync();
  }

  private sync(): void {
    const hash = location.hash || '#/';
    const route = parseHash(hash);
    if (this.current && this.current.path === route.path) {
      if (this.current.lastHash === hash) return;
      this.current.lastHash = hash;
      // A page that listens gets the new query; one that does not is mounted again from it.
      if (this.current.queryFns.length > 0) {
        for (const fn of this.current.queryFns) this.safe(() => fn(route.query));
        return;
      }
    }
    void this.mount(route, hash);
  }

  private leave(): void {
    if (!this.current) return;
    this.current.abort.abort();
    for (const fn of this.current.cleanups.splice(0).reverse()) {
      try {
        fn();
      } catch (e) {
        console.warn('clean-up failed', e);
      }
    }
    this.current = null;
  }

  private async mount(route: Route, hash: string): Promise<void> {
    this.leave();
    const gen = ++this.generation;
    const state = { path: route.path, cleanups: [] as (() => void)[], queryFns: [] as ((q: URLSearchParams) => void)[], abort: new AbortController(), lastHash: hash };
    this.current = state;
    clear(this.outlet);
    this.onNavigate(route.path);
    const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
    const root = h('div', { class: 'page' });
    this.outlet.append(notices, root);
    const ctx: PageContext = {
      query: route.query,
      setQuery: (q, options) => {
        const next = `#/${route.path}${q.toString() ? '?' + q.toString() : ''}`;
        if (next === location.hash) return;
        state.lastHash = next;
        if (options?.push) history.pushState(null, '', next);
        else history.replaceState(history.state, '', next);
      },
      onQueryChange: (fn) => state.queryFns.push(fn),
      onCleanup: (fn) => state.cleanups.push(fn),
      notice: (text, kind = 'warn') => {
        notices.append(h('div', { class: `notice ${kind}`, text }));
      },
      clearNotices: () => clear(notices),
      signal: state.abort.signal,
    };
    const { title, load } = this.resolve(route.path);
    document.title = `${title} · ICG Lab`;
    try {
      const mod = await load();
      if (gen !== this.generation) return;
      await mod.mount(root, ctx);
    } catch (e) {
      if (gen !== this.generation) return;
      this.showError(root, e);
    }
  }

  /** Runs a page callback; an exception becomes the error panel instead of a dead page. */
  safe(fn: () => void): void {
    try {
      fn();
    } catch (e) {
      const root = this.outlet.querySelector('.page') as HTMLElement | null;
      if (root) this.showError(root, e);
    }
  }

  showError(root: HTMLElement, e: unknown): void {
    const msg = e instanceof Error ? e.message : String(e);
    clear(root);
    root.append(
      h(
        'div',
        { class: 'error-panel', role: 'alert' },
        h('h2', { text: 'This page ran into a problem' }),
        h('p', { class: 'error-message', text: msg }),
        h(
          'p',
          {},
          h('a', { href: `#/${this.current?.path ?? ''}`, onclick: (ev: Event) => { ev.preventDefault(); this.reset(); } }, 'Reset this page'),
          ' · ',
          h('a', { href: '#/' }, 'Home'),
        ),
      ),
    );
  }

  /** Reloads the current page with its defaults (an empty query). */
  reset(): void {
    const path = this.current?.path ?? '';
    this.current = null;
    history.replaceState(null, '', `#/${path}`);
    this.sync();
  }
}
