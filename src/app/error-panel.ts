// The panel a page shows instead of itself when it fails: the message, "Reset this page" and Home.
import { h, clear } from '../ui/dom.ts';

export function showErrorPanel(root: HTMLElement, e: unknown, reset: () => void): void {
  const msg = e instanceof Error ? e.message : String(e);
  const resetLink = h('a', { href: location.hash || '#/' }, 'Reset this page');
  resetLink.addEventListener('click', (ev) => {
    ev.preventDefault();
    reset();
  });
  clear(root);
  root.append(
    h(
      'div',
      { class: 'error-panel', role: 'alert' },
      h('h2', { text: 'This page ran into a problem' }),
      h('p', { class: 'error-message', text: msg }),
      h('p', {}, resetLink, ' · ', h('a', { href: '#/' }, 'Home')),
    ),
  );
}
