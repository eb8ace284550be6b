// The tools bar above every lab page: Reset to the assignment's example, Export state, Import
// state… and “Earlier work”, the page's history of replaced states and of replaced “Your code”
// versions, each restorable. The state file also carries the page's “Your code” sources; imported
// code goes into the editor and storage (the code it replaces into Earlier work), and never runs
// until the student presses Run or Check.
import { h, clear, button } from '../ui/dom.ts';
import { download } from '../ui/download.ts';
import { stateFile, parseStateFile } from '../formats/state-file.ts';
import { codesOf } from './your-code/store.ts';
import { importCode, loadCodeHistory, onCodeHistory, restoreCode, CODE_REPLACED_TEXT, type CodeEntry } from './your-code/keep.ts';
import { loadHistory, summarize, REPLACED_TEXT, HISTORY_MAX, type Replaced } from './persist.ts';

export interface ToolsHost {
  reset(): void;
  /** Opens the page with this query; `why` names what replaced the state on screen. */
  go(query: URLSearchParams, why: Replaced): void;
  /** The page's defaults as a query (known once its module is loaded): the list shows what differs. */
  defaults(): URLSearchParams | undefined;
  say(text: string, kind: 'info' | 'warn' | 'error'): void;
}

/** The tools bar; `showEarlier` opens its “Earlier work” and focuses it (the restore notices' button). */
export function pageTools(path: string, host: ToolsHost): { el: HTMLElement; showEarlier(): void } {
  const file = h('input', { type: 'file', accept: '.json,application/json', class: 'visually-hidden', 'aria-label': 'import state file' });
  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    file.value = '';
    if (!f) return;
    if (f.size > 1_000_000) return host.say(`“${f.name}” is too large for a state file (over 1 MB).`, 'error');
    const r = parseStateFile(await f.text(), path);
    if (!r.ok) return host.say(`Cannot import “${f.name}”: ${r.error}.`, 'error');
    const names = Object.keys(r.code);
    const problems = importCode(path, r.code);
    host.go(r.query, 'import');
    for (const p of problems) host.say(`From “${f.name}”: ${p}.`, 'error');
    if (names.length)
      host.say(`Imported your code for ${names.join(', ')} into “Your code”; it runs only when you press Run or Check.`, 'info');
  });
  const exportState = () => {
    const q = new URLSearchParams(location.hash.includes('?') ? location.hash.slice(location.hash.indexOf('?') + 1) : '');
    download(`icg-${path}.json`, JSON.stringify(stateFile(path, q, codesOf(path)), null, 2) + '\n', 'application/json');
  };
  const earlier = earlierWork(path, host);
  const el = h(
    'div',
    { class: 'page-tools' },
    button('Reset to the assignment’s example', () => host.reset(), { class: 'small', 'data-action': 'reset' }),
    button('Export state', exportState, {
      class: 'small',
      'data-action': 'export',
      title: 'save this page’s input (and your code) as a JSON file',
    }),
    button('Import state…', () => file.click(), {
      class: 'small',
      'data-action': 'import',
      title: 'load a JSON file saved with Export state',
    }),
    file,
    earlier.el,
  );
  return { el, showEarlier: earlier.show };
}

/** “Earlier work”: the page's states and code versions, newest first, each restorable (which keeps the current one in turn). */
function earlierWork(path: string, host: ToolsHost): { el: HTMLDetailsElement; show(): void } {
  const summary = h('summary', { class: 'small', 'data-action': 'history' });
  const body = h('div', { class: 'earlier-work-list' });
  const d = h('details', { class: 'earlier-work' }, summary, body);
  const fill = () => {
    const states = loadHistory(path);
    const codes = loadCodeHistory(path);
    summary.textContent = `Earlier work (${states.length + codes.length})`;
    if (!d.open) return;
    clear(body);
    if (states.length + codes.length === 0) {
      body.append(
        h('p', {
          class: 'muted',
          text: `Nothing yet. When a link, an import, a reset or another tab replaces this page’s work or your code, it is kept here (the last ${HISTORY_MAX} of each).`,
        }),
      );
      return;
    }
    const base = host.defaults();
    const rows: { t: number; li: HTMLLIElement }[] = [];
    for (const e of states) {
      const why = REPLACED_TEXT[e.why];
      const title = e.q.length > 400 ? e.q.slice(0, 399) + '…' : e.q;
      const again = () => host.go(new URLSearchParams(e.q), 'restore');
      rows.push({ t: e.t, li: row(e.t, why, summarize(e.q, base), title, again, `Restore the work ${why}`) });
    }
    for (const e of codes) {
      const why = `your code of ${e.name}, ${CODE_REPLACED_TEXT[e.why]}`;
      rows.push({ t: e.t, li: row(e.t, why, codeSummary(e), e.code.slice(0, 400), () => restore(e), `Restore ${why}`) });
    }
    rows.sort((a, b) => b.t - a.t);
    body.append(h('ol', {}, ...rows.map((r) => r.li)));
  };
  const restore = (e: CodeEntry) => {
    const refused = restoreCode(path, e);
    if (refused) host.say(`Your code of ${e.name} could not be restored (${refused}).`, 'error');
    else host.say(`Your code of ${e.name} is the restored version now; the code it replaced is in Earlier work.`, 'info');
  };
  d.addEventListener('toggle', fill);
  const off = onCodeHistory((route) => {
    if (!d.isConnected)
      off(); // the page was left
    else if (route === path) fill();
  });
  fill();
  const show = () => {
    d.open = true;
    summary.focus();
  };
  return { el: d, show };
}

/** One entry of Earlier work: when, why, what (one line) and its Restore button. */
function row(t: number, why: string, what: string, title: string, again: () => void, label: string): HTMLLIElement {
  const when = t > 0 ? new Date(t) : null;
  return h(
    'li',
    {},
    when ? h('time', { datetime: when.toISOString(), text: formatWhen(when) }) : h('span', { text: 'earlier' }),
    ' · ',
    h('span', { class: 'muted', text: why }),
    ' · ',
    h('span', { class: 'mono', text: what, title }),
    ' ',
    button('Restore', again, { class: 'small', 'aria-label': `${label} ${when ? formatWhen(when) : 'earlier'}` }),
  );
}

/** A code version in one line: its first line with text, and how many lines it has. */
function codeSummary(e: CodeEntry): string {
  const lines = e.code.split('\n');
  const first = lines.find((l) => l.trim() !== '')?.trim() ?? '(empty)';
  return `${first.length > 60 ? first.slice(0, 59) + '…' : first} (${lines.length} ${lines.length === 1 ? 'line' : 'lines'})`;
}

/** A history entry's time: the clock time today, the date and time before. */
function formatWhen(d: Date): string {
  const today = new Date().toDateString() === d.toDateString();
  return today
    ? d.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' })
    : d.toLocaleString([], { dateStyle: 'medium', timeStyle: 'short' });
}
