// An unknown route.
import { h } from '../ui/dom.ts';
import type { PageContext } from './types.ts';

export function mount(root: HTMLElement, _ctx: PageContext): void {
  const path = location.hash.replace(/^#\/?/, '').split('?')[0];
  root.append(
    h('h1', { text: 'Page not found' }),
    h('div', { class: 'panel not-found' }, h('p', { text: `There is no page “${path}”.` }), h('a', { href: '#/' }, 'Go to the home page')),
  );
}
