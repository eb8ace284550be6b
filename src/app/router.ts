// Hash router: '#/<route>?<query>'. Mounts the lab page for a route, gives it a PageContext and
// cleans up when it is left. An error in a page shows a panel; the rest of the app keeps working.
import type { PageContext, PageModule } from './types.ts';
import { h, clear } from '../ui/dom.ts';
import { pageTools } from './tools.ts';
import { showErrorPanel } from './error-panel.ts';
import { restoreNotices } from './restore-notices.ts';
import {
  loadState,
  saveState,
  clearState,
  keepState,
  dropState,
  loadTabState,
  saveTabState,
  onStorageProblem,
  type Replaced,
} from './persist.ts';
import { defaults, writeParams, type Schema } from '../formats/params.ts';

import { parseHash, OWN, isOwnEntry, type Route } from './hash.ts';

export { parseHash } from './hash.ts';

export type Resolve = (path: string) => {
  title: string;
  load: () => Promise<PageModule>;
  help?: HTMLElement;
  header?: PageContext['header'];
};

export class Router {
  private current: {
    path: string;
    cleanups: (() => void)[];
    queryFns: ((q: URLSearchParams) => void)[];
    abort: AbortController;
    lastHash: string;
  } | null = null;
  private generation = 0;
  /** The notices of the page on screen, and whether it was told this visit that storage refuses its work. */
  private notices: HTMLElement | null = null;
  /** The element the page on screen is mounted into. */
  private root: HTMLElement | null = null;
  private storageTold = false;
  private storageProblem: string | null = null;
  /** Each lab page's defaults as a query (known once its module is loaded): the history list shows what differs. */
  private defaultQueries = new Map<string, URLSearchParams>();

  constructor(
    private outlet: HTMLElement,
    private resolve: Resolve,
    private onNavigate: (path: string) => void = () => {},
  ) {
    window.addEventListener('hashchange', () => this.sync());
    window.addEventListener('popstate', () => this.sync());
    onStorageProblem((why) => {
      this.storageProblem ??= why;
      this.tellStorageProblem();
    });
  }

  /** Once per page visit, visibly: the work cannot be kept (the page goes on working). */
  private tellStorageProblem(): void {
    if (this.storageTold || !this.notices || this.storageProblem === null) return;
    this.storageTold = true;
    this.notices.append(
      h('div', {
        class: 'notice warn storage-problem',
        role: 'alert',
        text: `Your work cannot be kept in this browser: ${this.storageProblem}. The page keeps working; “Export state” saves your input as a file.`,
      }),
    );
  }

  start(): void {
    this.sync();
  }

  private sync(): void {
    const hash = location.hash || '#/';
    const route = parseHash(hash);
    if (this.current && this.current.path === route.path) {
      if (this.current.lastHash === hash) return;
      // A new address typed, pasted or clicked (not Back/Forward to this app's own entries) is a
      // link: the page is mounted again, so restore() keeps the work it replaces.
      if (this.isLab(route.path) && !isOwnEntry()) {
        void this.mount(route, hash);
        return;
      }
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
    this.notices = null;
    this.storageTold = false;
    this.storageProblem = null;
    const restored = this.restore(route);
    const replaced = this.replaced;
    if (restored) hash = location.hash;
    if (this.isLab(route.path)) history.replaceState(OWN, '', location.href); // this entry is the tab's own from now on
    const gen = ++this.generation;
    const state = {
      path: route.path,
      cleanups: [] as (() => void)[],
      queryFns: [] as ((q: URLSearchParams) => void)[],
      abort: new AbortController(),
      lastHash: hash,
    };
    this.current = state;
    clear(this.outlet);
    this.onNavigate(route.path);
    const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
    this.notices = notices;
    const root = h('div', { class: 'page' });
    this.root = root;
    const isLab = route.path !== '' && this.isLab(route.path);
    const tools = isLab ? this.tools(route.path) : null;
    if (tools) this.outlet.append(tools.el);
    this.outlet.append(notices, root);
    const showEarlier = () => tools?.showEarlier();
    notices.append(...restoreNotices(restored, replaced, (q) => this.go(route.path, q, 'restore'), showEarlier));
    this.tellStorageProblem();
    const { title, load, help, header } = this.resolve(route.path);
    const ctx: PageContext = {
      header,
      query: route.query,
      setQuery: (q, options) => {
        const next = `#/${route.path}${q.toString() ? '?' + q.toString() : ''}`;
        if (isLab && gen === this.generation) this.save(route.path, q.toString());
        // A page being left (its clean-up saves a last change) keeps that change in storage; the
        // address is the next page's, so it is not rewritten back to the page left.
        if (state.abort.signal.aborted || next === location.hash) return;
        state.lastHash = next;
        if (options?.push) history.pushState(OWN, '', next);
        else history.replaceState(OWN, '', next);
      },
      onQueryChange: (fn) => state.queryFns.push(fn),
      onCleanup: (fn) => state.cleanups.push(fn),
      notice: (text, kind = 'warn') => {
        const el = h('div', { class: `notice ${kind}`, text });
        notices.append(el);
        return () => el.remove();
      },
      clearNotices: () => clear(notices),
      signal: state.abort.signal,
    };
    if (help) notices.before(help);
    document.title = `${title} · ICG Lab`;
    try {
      const mod = await load();
      if (gen !== this.generation) return;
      // The page's parameter names, for tests that feed garbage to every one of them.
      const schema = (mod as { schema?: Record<string, unknown> }).schema;
      if (schema) {
        root.dataset.params = Object.keys(schema).join(',');
        try {
          this.defaultQueries.set(route.path, writeParams(schema as Schema, defaults(schema as Schema)));
        } catch {
          /* the list then shows every parameter */
        }
      }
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
      this.fail(e);
    }
  }

  /** An error the page did not catch: its error panel, on the page on screen. */
  fail(e: unknown): void {
    if (this.root) this.showError(this.root, e);
  }

  showError(root: HTMLElement, e: unknown): void {
    showErrorPanel(root, e, () => this.reset());
  }

  /** Reloads the current page with its defaults (the assignment's example), forgetting stored work. */
  reset(): void {
    const path = this.current?.path ?? '';
    if (this.isLab(path)) {
      this.keepCurrent(path, 'reset');
      saveTabState(path, '');
    }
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

  /** The stored state the last restore() replaced (for the notice's button). */
  private replaced: string | null = null;

  /**
   * Before a lab page mounts: with no query in the URL, the stored work is put into it ('stored').
   * A query in the URL wins over different stored work, which goes into the page's history: when
   * the entry is this tab's own (a reload, Back) the stored work came from another tab ('other-tab',
   * or nothing to say when this tab wrote it), otherwise the address is a link ('link').
   */
  private restore(route: Route): 'stored' | 'link' | 'other-tab' | null {
    this.replaced = null;
    if (!this.isLab(route.path)) return null;
    if (this.skipRestore) {
      this.skipRestore = false;
      return null;
    }
    const stored = loadState(route.path);
    const mine = loadTabState(route.path);
    const q = route.query.toString();
    if (q === '') {
      if (!stored) {
        saveTabState(route.path, '');
        return null;
      }
      history.replaceState(OWN, '', `#/${route.path}?${stored}`);
      route.query = new URLSearchParams(stored);
      saveTabState(route.path, stored);
      return 'stored';
    }
    saveTabState(route.path, q);
    if (stored === null || stored === q) return null;
    const why: Replaced = !isOwnEntry() ? 'link' : stored !== mine ? 'other-tab' : 'restore';
    keepState(route.path, stored, why);
    saveState(route.path, q);
    this.replaced = stored;
    return why === 'restore' ? null : why;
  }

  /** Saves a page's work; work another tab saved since this tab's last write is kept in the history first. */
  private save(path: string, q: string): void {
    const stored = loadState(path);
    if (stored !== null && stored !== q && stored !== loadTabState(path)) keepState(path, stored, 'other-tab');
    saveState(path, q);
    saveTabState(path, q);
  }

  /** Keeps the page's current state (and stored work another tab saved, if different) before it is replaced. */
  private keepCurrent(path: string, why: Replaced): void {
    const stored = loadState(path);
    const shown = parseHash(location.hash).path === path ? parseHash(location.hash).query.toString() : stored;
    if (stored !== null && stored !== shown && stored !== loadTabState(path)) keepState(path, stored, 'other-tab');
    keepState(path, shown, why);
  }

  /**
   * Opens a lab page with the given query (a fresh mount). The state it replaces goes into the
   * page's history, `why` naming what replaced it; the query, if it was there, leaves the history.
   */
  go(path: string, query: URLSearchParams, why: Replaced = 'restore'): void {
    const q = query.toString();
    this.keepCurrent(path, why);
    dropState(path, q);
    saveState(path, q);
    saveTabState(path, q);
    this.skipRestore = true;
    this.current = null;
    history.replaceState(OWN, '', `#/${path}${q ? '?' + q : ''}`);
    this.sync();
  }

  /** Reset / export / import / earlier work for a lab page. */
  private tools(path: string): ReturnType<typeof pageTools> {
    return pageTools(path, {
      reset: () => this.reset(),
      go: (q, why) => this.go(path, q, why),
      defaults: () => this.defaultQueries.get(path),
      say: (text, kind) => this.notices?.append(h('div', { class: `notice ${kind}`, text })),
    });
  }
}
