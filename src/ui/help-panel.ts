// The collapsible "About this lab" panel; formulas are rendered by the bundled KaTeX when it opens.
import { h } from './dom.ts';
import type { LabHelp } from '../labs/help.ts';

export function helpPanel(title: string, help: LabHelp): HTMLDetailsElement {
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
