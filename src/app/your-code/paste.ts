// Paste mode of "Your code", for students who write the lab in C++, Python or Java: their program's
// output for the page's current input, read by the page's hook and compared with ours like Run.
import { h } from '../../ui/dom.ts';
import type { Outcome } from '../../check/types.ts';
import type { CodeHooks } from './types.ts';

/** `refused` is told when the pasted text cannot be read (the panel takes the last verdict away). */
export function pastePart(paste: NonNullable<CodeHooks['paste']>, compare: (o: Outcome) => void, refused?: () => void): HTMLElement {
  const area = h('textarea', {
    class: 'yc-paste-text mono',
    rows: 6,
    spellcheck: 'false',
    'aria-label': 'paste your program’s output',
    'data-testid': 'yc-paste',
  });
  const problem = h('p', { class: 'yc-problem', role: 'alert', hidden: true });
  const go = () => {
    const r = paste.parse(area.value);
    problem.hidden = !('error' in r);
    if ('error' in r) {
      problem.textContent = `Cannot read the output: ${r.error}`;
      refused?.();
      return;
    }
    compare(r);
  };
  return h(
    'details',
    { class: 'yc-paste' },
    h('summary', { text: 'Paste your program’s output (C++, Python, Java…)' }),
    h('p', { class: 'muted', text: paste.hint }),
    area,
    h('div', {}, h('button', { type: 'button', 'data-action': 'yc-compare', text: 'Compare with ours', onclick: go })),
    problem,
  );
}
