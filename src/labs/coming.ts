// The page of a lab that is not built yet: says so, instead of a blank page.
import { h } from '../ui/dom.ts';
import type { LabEntry, PageModule } from './types.ts';

export function comingPage(lab: LabEntry): PageModule {
  return {
    mount(root) {
      root.append(
        h('h1', { text: `Lab ${lab.lab}: ${lab.title}` }),
        h(
          'div',
          { class: 'panel coming' },
          h('p', { text: `Coming: this lab is not built yet. ${lab.summary}` }),
          h('a', { href: '#/' }, 'Back to all labs'),
        ),
      );
    },
  };
}
