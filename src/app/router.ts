// Hash router: '#/<route>?<query>'. Mounts the lab page for a route, gives it a PageContext and
// cleans up when it is left. An error in a page shows a panel; the rest of the app keeps working.
import type { PageContext, PageModule } from './types.ts';
import { h, clear, button } from '../ui/dom.ts';
import {
  loadState,
  saveState,
  clearState,
  keepState,
  dropState,
  loadHistory,
  loadTabState,
  saveTabState,
  onStorageProblem,
  summarize,
  REPLACED_TEXT,
  HISTORY_MAX,
  type Replaced,
} from './persist.ts';
import { stateFile, parseStateFile } from '../formats/state-file.ts';
import { defaults, writeParams, type Schema } from '../formats/params.ts';

/** history.state of every entry this app made or adopted: going back to one is not "opening a link". */
const OWN = { icgLab: 1 } as const;
const isOwnEntry = () => (history.state as { icgLab?: unknown } | null)?.icgLab === 1;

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
    const isLab = route.path !== '' && this.isLab(route.path);
    if (isLab) this.outlet.append(this.tools(route.path));
    this.outlet.append(notices, root);
    if (restored === 'stored')
      notices.append(
        h('div', {
          class: 'notice info',
          text: 'Your last work on this page was restored. “Reset to the assignment’s example” starts again from the assignment.',
        }),
      );
    const showEarlier = () => {
      const d = this.outlet.querySelector<HTMLDetailsElement>('details.earlier-work');
      if (d) {
        d.open = true;
        d.querySelector('summary')?.focus();
      }
    };
    const earlierBtn = () => button('Earlier work…', showEarlier, { class: 'small' });
    if (restored === 'link' && replaced !== null) {
      const undo = button('Go back to my saved work', () => this.go(route.path, new URLSearchParams(replaced), 'restore'), {
        class: 'small',
      });
      notices.append(
        h(
          'div',
          { class: 'notice info' },
          'This page shows the parameters of the link you opened; your work on this page before it is kept under “Earlier work”. ',
          undo,
          ' ',
          earlierBtn(),
        ),
      );
    }
    if (restored === 'other-tab' && replaced !== null) {
      const use = button('Use the other tab’s work', () => this.go(route.path, new URLSearchParams(replaced), 'restore'), {
        class: 'small',
      });
      notices.append(
        h(
          'div',
          { class: 'notice info' },
          'This tab shows its own work on this page; the work saved since in another tab is kept under “Earlier work”. ',
          use,
          ' ',
          earlierBtn(),
        ),
      );
    }
    this.tellStorageProblem();
    const ctx: PageContext = {
      query: route.query,
      setQuery: (q, options) => {
        const next = `#/${route.path}${q.toString() ? '?' + q.toString() : ''}`;
        if (isLab && gen === this.generation) this.save(route.path, q.toString());
        if (next === location.hash) return;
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
    const { title, load, help } = this.resolve(route.path);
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
          h(
            'a',
            {
              href: `#/${this.current?.path ?? ''}`,
              onclick: (ev: Event) => {
                ev.preventDefault();
                this.reset();
              },
            },
            'Reset this page',
          ),
          ' · ',
          h('a', { href: '#/' }, 'Home'),
        ),
      ),
    );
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

  /** “Earlier work”: the page's history, newest first, each entry restorable (which keeps the current state in turn). */
  private earlierWork(path: string): HTMLDetailsElement {
    const summary = h('summary', { class: 'small', 'data-action': 'history' });
    const body = h('div', { class: 'earlier-work-list' });
    const d = h('details', { class: 'earlier-work' }, summary, body);
    const fill = () => {
      const list = loadHistory(path);
      summary.textContent = `Earlier work (${list.length})`;
      if (!d.open) return;
      clear(body);
      if (list.length === 0) {
        body.append(
          h('p', {
            class: 'muted',
            text: `Nothing yet. When a link, an import, a reset or another tab replaces this page’s work, it is kept here (the last ${HISTORY_MAX}).`,
          }),
        );
        return;
      }
      const base = this.defaultQueries.get(path);
      const ol = h('ol', {});
      for (const e of list) {
        const when = e.t > 0 ? new Date(e.t) : null;
        ol.append(
          h(
            'li',
            {},
            when ? h('time', { datetime: when.toISOString(), text: formatWhen(when) }) : h('span', { text: 'earlier' }),
            ' · ',
            h('span', { class: 'muted', text: REPLACED_TEXT[e.why] }),
            ' · ',
            h('span', { class: 'mono', text: summarize(e.q, base), title: e.q.length > 400 ? e.q.slice(0, 399) + '…' : e.q }),
            ' ',
            button('Restore', () => this.go(path, new URLSearchParams(e.q), 'restore'), {
              class: 'small',
              'aria-label': `Restore the work ${REPLACED_TEXT[e.why]} ${when ? formatWhen(when) : 'earlier'}`,
            }),
          ),
        );
      }
      body.append(ol);
    };
    d.addEventListener('toggle', fill);
    fill();
    return d;
  }

  /** Reset / export / import for a lab page. */
  private tools(path: string): HTMLElement {
    const file = h('input', {
      type: 'file',
      accept: '.json,application/json',
      class: 'visually-hidden',
      'aria-label': 'import state file',
    });
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      file.value = '';
      if (!f) return;
      const notices = this.outlet.querySelector('.notices');
      const say = (text: string, kind: string) => notices?.append(h('div', { class: `notice ${kind}`, text }));
      if (f.size > 1_000_000) return say(`“${f.name}” is too large for a state file (over 1 MB).`, 'error');
      const r = parseStateFile(await f.text(), path);
      if (!r.ok) return say(`Cannot import “${f.name}”: ${r.error}.`, 'error');
      this.go(path, r.query, 'import');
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
      button('Import state…', () => file.click(), {
        class: 'small',
        'data-action': 'import',
        title: 'load a JSON file saved with Export state',
      }),
      file,
      this.earlierWork(path),
    );
  }
}

/** A history entry's time: the clock time today, the date and time before. */
function formatWhen(d: Date): string {
  const today = new Date().toDateString() === d.toDateString();
  return today
    ? d.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' })
    : d.toLocaleString([], { dateStyle: 'medium', timeStyle: 'short' });
}
