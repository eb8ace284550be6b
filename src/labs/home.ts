// Home page: what ICG Lab is and a card per lab.
import { labs } from './index.ts';
import { h } from '../ui/dom.ts';
import { drawThumbnail } from '../ui/thumbnail.ts';
import type { PageContext } from './types.ts';

export function mount(root: HTMLElement, _ctx: PageContext): void {
  root.append(
    h('h1', { text: 'ICG Lab' }),
    h('p', {
      class: 'lead',
      text:
        'The eight lab assignments of Interactive Computer Graphics, worked by hand in the browser. ' +
        'Every picture is drawn by our own software rasterizer, pixel by pixel, from the assignment’s formulas; ' +
        'beside it WebGL draws the same thing the “OpenGL way”, so the two can be compared. ' +
        'The labs build on each other: the vectors and matrices of lab 1 carry every later one, lines and polygons (2, 3) become the faces of a body (4), which is viewed through a camera (5), flown along a curve (6) and shaded (7); lab 8 stands on its own.',
    }),
  );
  const cards = h('div', { class: 'cards' });
  for (const l of labs) {
    const pic = h('canvas', { 'aria-hidden': 'true' });
    drawThumbnail(pic, l.thumbnail);
    cards.append(
      h(
        'a',
        { class: 'card', href: `#/${l.id}`, 'data-lab': l.id },
        pic,
        h(
          'div',
          {},
          h('div', { class: 'num' }, `Lab ${l.lab}`),
          h('div', { class: 'title', text: l.title }),
          h('div', { class: 'sum', text: l.summary }),
        ),
      ),
    );
  }
  root.append(cards);
}
