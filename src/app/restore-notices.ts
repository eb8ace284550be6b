// What the page says when it opens with other work than it showed last: stored work restored, a
// link that replaced the saved work, or another tab's newer work kept aside. Each offers the way back.
import { h, button } from '../ui/dom.ts';

export type Restored = 'stored' | 'link' | 'other-tab' | null;

export function restoreNotices(
  restored: Restored,
  replaced: string | null,
  restore: (q: URLSearchParams) => void,
  showEarlier: () => void,
): HTMLElement[] {
  if (restored === 'stored')
    return [
      h('div', {
        class: 'notice info',
        text: 'Your last work on this page was restored. “Reset to the assignment’s example” starts again from the assignment.',
      }),
    ];
  if (replaced === null || restored === null) return [];
  const back = () => restore(new URLSearchParams(replaced));
  const [text, label] =
    restored === 'link'
      ? [
          'This page shows the parameters of the link you opened; your work on this page before it is kept under “Earlier work”. ',
          'Go back to my saved work',
        ]
      : [
          'This tab shows its own work on this page; the work saved since in another tab is kept under “Earlier work”. ',
          'Use the other tab’s work',
        ];
  return [
    h(
      'div',
      { class: 'notice info' },
      text,
      button(label, back, { class: 'small' }),
      ' ',
      button('Earlier work…', showEarlier, { class: 'small' }),
    ),
  ];
}
