// The tools bar above every lab page: Reset to the assignment's example, Export state, Import
// state… and “Earlier work”, the page's history of replaced states, each restorable. The state
// file also carries the page's “Your code” sources; imported code goes into the editor and
// storage, and never runs until the student presses Run or Check.
import { h, clear, button } from '../ui/dom.ts';
import { stateFile, parseStateFile } from '../formats/state-file.ts';
import { codesOf, saveCode } from './your-code/store.ts';
import { loadHistory, summarize, REPLACED_TEXT, HISTORY_MAX, type Replaced } from './persist.ts';

export interface ToolsHost {
  reset(): void;
  /** Opens the page with this query; `why` names what replaced the state on screen. */
  go(query: URLSearchParams, why: Replaced): void;
  /** The page's defaults as a query (known once its module is loaded): the list shows what differs. */
  defaults(): URLSearchParams | undefined;
  say(text: string, kind: 'info' | 'warn' | 'error'): void;
}

export function pageTools(path: string, host: ToolsHost): HTMLElement {
  const file = h('input', { type: 'file', accept: '.json,application/json', class: 'visually-hidden', 'aria-label': 'import state file' });
  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    file.value = '';
    if (!f) return;
    if (f.size > 1_000_000) return host.say(`“${f.name}” is too large for a state file (over 1 MB).`, 'error');
    const r = parseStateFile(await f.text(), path);
    if (!r.ok) return host.say(`Cannot import “${f.name}”: ${r.error}.`, 'error');
    const names = Object.keys(r.code);
    for (const name of names) {
      const refused = saveCode(path, name, r.code[name]);
      if (refused) host.say(`The code of ${name} from “${f.name}” could not be kept (${refused}).`, 'error');
    }
    host.go(r.query, 'import');
    if (names.length)
      host.say(`Imported your code for ${names.join(', ')} into “Your code”; it runs only when you press Run or Check.`, 'info');
  });
  const exportState = () => {
    const q = new URLSearchParams(location.hash.includes('?') ? location.hash.slice(location.hash.indexOf('?') + 1) : '');
    const blob = new Blob([JSON.stringify(stateFile(path, q, codesOf(path)), null, 2) + '\n'], { type: 'application/json' });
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
    earlierWork(path, host),
  );
}

/** “Earlier work”: the page's history, newest first, each entry restorable (which keeps the current state in turn). */
function earlierWork(path: string, host: ToolsHost): HTMLDetailsElement {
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
    const base = host.defaults();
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
          button('Restore', () => host.go(new URLSearchParams(e.q), 'restore'), {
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

/** A history entry's time: the clock time today, the date and time before. */
function formatWhen(d: Date): string {
  const today = new Date().toDateString() === d.toDateString();
  return today
    ? d.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' })
    : d.toLocaleString([], { dateStyle: 'medium', timeStyle: 'short' });
}
