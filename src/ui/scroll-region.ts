// A box around a wide table that scrolls sideways inside itself when the table is wider than the
// page (a phone), so that the page does not. While it scrolls it is a named Tab stop (a region),
// so the keyboard can scroll it too; where the table fits (a desktop) it is a plain box, no stop.
import { h } from './dom.ts';

/** Wraps `content` in a box that scrolls sideways when needed (see the file's comment). */
export function scrollRegion(content: HTMLElement, label: string): HTMLDivElement {
  const box = h('div', { class: 'scroll-region' }, content);
  const update = () => {
    const scrolls = box.scrollWidth > box.clientWidth + 1;
    if (scrolls === box.hasAttribute('tabindex')) return;
    if (scrolls) {
      box.tabIndex = 0;
      box.setAttribute('role', 'region');
      box.setAttribute('aria-label', label);
    } else for (const a of ['tabindex', 'role', 'aria-label']) box.removeAttribute(a);
  };
  if (typeof ResizeObserver === 'function') {
    const ro = new ResizeObserver(update);
    ro.observe(box);
    ro.observe(content);
  }
  return box;
}
