// The bars that stay on screen while the page scrolls (the nav, a step panel) cover what a
// scrollIntoView put at the top of the viewport: scroll such a target down out from under them.

/** How far down from the viewport's top sticky or fixed bars cover the page at x (CSS pixels). */
function coveredTop(x: number): number {
  let bottom = 0;
  for (let guard = 0; guard < 8; guard++) {
    let el = document.elementFromPoint(x, bottom + 1);
    while (el && !['sticky', 'fixed'].includes(getComputedStyle(el).position)) el = el.parentElement;
    const b = el ? el.getBoundingClientRect().bottom : 0;
    if (!el || b <= bottom) break;
    bottom = b;
  }
  return bottom;
}

/** Scrolls the window so that `el` (already scrolled into view) is not under a sticky bar. */
export function clearOfStickyBars(el: Element): void {
  const r = el.getBoundingClientRect();
  const covered = coveredTop(r.left + r.width / 2);
  if (r.top < covered) window.scrollBy(0, r.top - covered - 4);
}
