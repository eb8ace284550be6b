// The lines the student's code printed with console.log, shown under Run's and Check's result: the
// first ones only (the sandbox program keeps at most CONSOLE_LINES of them).
import { h } from '../../ui/dom.ts';

/** The Console block, or nothing when the code printed nothing. */
export function consoleView(lines: string[]): HTMLElement[] {
  if (!lines.length) return [];
  return [
    h(
      'div',
      { class: 'yc-console', 'data-testid': 'yc-console' },
      h('p', { class: 'yc-console-head', text: 'Console: the first lines your code printed' }),
      h('pre', { class: 'mono', tabindex: '0', 'aria-label': 'console output', text: lines.join('\n') }),
    ),
  ];
}
