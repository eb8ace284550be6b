// The collapsible "About this lab" panel; formulas are rendered by the bundled KaTeX when it opens.
// Each lab's text is in its labs/<id>/lab.ts; the keyboard's keys are listed here, in one table.
import { h } from './dom.ts';

/** What the assignment asks, its formulas (LaTeX), what to try, and the mouse and field controls. */
export interface LabHelp {
  asks: string;
  formulas: { tex: string; note: string }[];
  tryThis: string[];
  controls: string[];
}

/** The keyboard of a page: where the keys work, then each key (or chord) and what it does. */
export interface LabKeys {
  focus: string;
  keys: [key: string, does: string][];
}

/** The "Keyboard" part of the panel: the focus sentence and a table of keys. */
function keyTable(keys: LabKeys): HTMLElement {
  return h(
    'div',
    { class: 'help-keys' },
    h('p', { text: keys.focus }),
    h(
      'table',
      { class: 'keys' },
      h(
        'tbody',
        {},
        ...keys.keys.map(([key, does]) => h('tr', {}, h('th', { scope: 'row' }, h('kbd', { text: key })), h('td', { text: does }))),
      ),
    ),
  );
}

export function helpPanel(title: string, help: LabHelp, keys?: LabKeys): HTMLDetailsElement {
  const formulas = h('div', { class: 'formulas' });
  const details = h(
    'details',
    { class: 'help' },
    h('summary', { text: `About this lab: ${title}` }),
    h(
      'div',
      { class: 'help-body' },
      h('p', { text: help.asks }),
      h('h3', { text: 'Formulas' }),
      formulas,
      h('h3', { text: 'Try this' }),
      h('ul', {}, ...help.tryThis.map((t) => h('li', { text: t }))),
      h('h3', { text: 'Controls' }),
      h('ul', {}, ...help.controls.map((t) => h('li', { text: t }))),
      keys ? h('h3', { text: 'Keyboard' }) : null,
      keys ? keyTable(keys) : null,
    ),
  );
  let rendered = false;
  details.addEventListener('toggle', async () => {
    if (!details.open || rendered) return;
    rendered = true;
    const [{ default: katex }] = await Promise.all([import('katex'), import('katex/dist/katex.min.css')]);
    for (const f of help.formulas) {
      const math = h('div', { class: 'formula-tex' });
      // Our own static LaTeX (never user text); KaTeX builds the DOM itself.
      katex.render(f.tex, math, { displayMode: true, throwOnError: false, output: 'html' });
      formulas.append(h('div', { class: 'formula' }, math, h('div', { class: 'formula-note muted', text: f.note })));
    }
  });
  return details;
}
