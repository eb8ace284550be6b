// Hash router: '#/<route>?<query>'. Mounts the lab page for a route, gives it a PageContext and
// cleans up when it is left. An error in a page shows a panel; the rest of the app keeps working.
import type { PageContext, PageModule } from '../labs/types.ts';
import { h, clear, button } from './dom.ts';
import { loadState, saveState, clearState, savePrevious, loadPrevious, stateFile, parseStateFile } from './persist.ts';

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

export type Resolve = (path: string) => { title: string; load: () => Promise<PageModule>; help?: HTMLElement };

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
    const restored = this.restore(route);
    if (restored) hash = location.hash;
    const gen = ++this.generation;
    const state = { path: route.path, cleanups: [] as (() => void)[], queryFns: [] as ((q: URLSearchParams) => void)[], abort: new AbortController(), lastHash: hash };
    this.current = state;
    clear(this.outlet);
    this.onNavigate(route.path);
    const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
    const root = h('div', { class: 'page' });
    const isLab = route.path !== '' && this.isLab(route.path);
    if (isLab) this.outlet.append(this.tools(route.path));
    this.outlet.append(notices, root);
    if (restored === 'stored') notices.append(h('div', { class: 'notice info', text: 'Your last work on this page was restored. “Reset to the assignment’s example” starts again from the assignment.' }));
    if (restored === 'link') {
      const undo = button('Go back to my saved work', () => {
        const prev = loadPrevious(route.path);
        if (prev !== null) this.go(route.path, new URLSearchParams(prev));
      }, { class: 'small' });
      notices.append(h('div', { class: 'notice info' }, 'This page shows the parameters of the link you opened; they replace your saved work on this page (kept one step back). ', undo));
    }
    const ctx: PageContext = {
      query: route.query,
      setQuery: (q, options) => {
        const next = `#/${route.path}${q.toString() ? '?' + q.toString() : ''}`;
        if (isLab) saveState(route.path, q.toString());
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
    const { title, load, help } = this.resolve(route.path);
    if (help) notices.before(help);
    document.title = `${title} · ICG Lab`;
    try {
      const mod = await load();
      if (gen !== this.generation) return;
      // The page's parameter names, for tests that feed garbage to every one of them.
      const schema = (mod as { schema?: Record<string, unknown> }).schema;
      if (schema) root.dataset.params = Object.keys(schema).join(',');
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

  /** Reloads the current page with its defaults (the assignment's example), forgetting stored work. */
  reset(): void {
    const path = this.current?.path ?? '';
    clearState(path);
    this.skipRestore = true;
    this.current = null;
    history.replaceState(null, '', `#/${path}`);
    this.sync();
  }

  private skipRestore = false;
  private isLab: (path: string) => boolean = () => false;
  /** Which routes are lab pages (they get the tools bar and persistence). */
  setLabRoutes(fn: (path: string) => boolean): void {
    this.isLab = fn;
  }

  /**
   * Before a lab page mounts: with no query in the URL, the stored work is put into it ('stored');
   * a link with a query wins over different stored work, which is kept one step back ('link').
   */
  private restore(route: Route): 'stored' | 'link' | null {
    if (!this.isLab(route.path)) return null;
    if (this.skipRestore) {
      this.skipRestore = false;
      return null;
    }
    const stored = loadState(route.path);
    const q = route.query.toString();
    if (q === '') {
      if (!stored) return null;
      history.replaceState(history.state, '', `#/${route.path}?${stored}`);
      route.query = new URLSearchParams(stored);
      return 'stored';
    }
    if (stored !== null && stored !== q) {
      savePrevious(route.path, stored);
      saveState(route.path, q);
      return 'link';
    }
    return null;
  }

  /** Opens a route with the given query (a fresh mount). */
  go(path: string, query: URLSearchParams): void {
    saveState(path, query.toString());
    this.skipRestore = true;
    this.current = null;
    history.replaceState(null, '', `#/${path}${query.toString() ? '?' + query.toString() : ''}`);
    this.sync();
  }

  /** Reset / export / import for a lab page. */
  private tools(path: string): HTMLElement {
    const file = h('input', { type: 'file', accept: '.json,application/json', class: 'visually-hidden', 'aria-label': 'import state file' });
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      file.value = '';
      if (!f) return;
      const notices = this.outlet.querySelector('.notices');
      const say = (text: string, kind: string) => notices?.append(h('div', { class: `notice ${kind}`, text }));
      if (f.size > 1_000_000) return say(`“${f.name}” is too large for a state file (over 1 MB).`, 'error');
      const r = parseStateFile(await f.text(), path);
      if (!r.ok) return say(`Cannot import “${f.name}”: ${r.error}.`, 'error');
      this.go(path, r.query);
    });
    const exportState = () => {
      const q = parseHash(location.hash).query;
      const blob = new Blob([JSON.stringify(stateFile(path, q), null, 2) + '\n'], { type: 'application/json' });
      const url = URL.createObjectURL(blob);
      const a = h('a', { href: url, download: `icg-${path}.json` });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    };
    return h(
      'div',
      { class: 'page-tools' },
      button('Reset to the assignment’s example', () => this.reset(), { class: 'small', 'data-action': 'reset' }),
      button('Export state', exportState, { class: 'small', 'data-action': 'export', title: 'save this page’s input as a JSON file' }),
      button('Import state…', () => file.click(), { class: 'small', 'data-action': 'import', title: 'load a JSON file saved with Export state' }),
      file,
    );
  }
}
