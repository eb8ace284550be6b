// The panel's "Your code" button and the hint beside it while the panel is closed.
import { h } from '../../ui/dom.ts';

export function panelToggle(body: HTMLElement, hintText: string, onOpen: () => void): { toggle: HTMLElement; hint: HTMLElement } {
  const toggle = h('button', {
    type: 'button',
    class: 'yc-toggle',
    'aria-expanded': 'false',
    'aria-controls': body.id,
    'data-action': 'your-code',
    text: 'Your code',
  });
  const hint = h('span', { class: 'yc-hint muted', text: hintText });
  toggle.addEventListener('click', () => {
    const open = body.hidden;
    body.hidden = !open;
    hint.hidden = open;
    toggle.setAttribute('aria-expanded', String(open));
    if (open) onOpen();
  });
  return { toggle, hint };
}
