// Helpers shared by several e2e specs.
import { expect, type Page } from '@playwright/test';

/** A small valid OBJ (a tetrahedron) and one whose line 5 names a vertex that does not exist. */
export const TET = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
export const BROKEN = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n';

/** Drops a text file on the element matching `selector`, as a user dragging it from the desktop. */
export async function dropText(page: Page, selector: string, name: string, text: string): Promise<void> {
  const dt = await page.evaluateHandle(
    ([n, t]) => {
      const d = new DataTransfer();
      d.items.add(new File([t], n, { type: 'text/plain' }));
      return d;
    },
    [name, text],
  );
  await page.dispatchEvent(selector, 'drop', { dataTransfer: dt });
}

/**
 * Presses Tab through the page: every focusable control must be reached, each with a visible
 * focus ring (on the element, or on what wraps a hidden file input / a canvas in its stack).
 */
export async function expectTabReachesEveryControl(page: Page, opts: { atLeast: number; extraTabs: number }): Promise<void> {
  const total = await page.evaluate(() => {
    const all = Array.from(document.querySelectorAll<HTMLElement>('input, select, button, textarea, a[href], summary, [tabindex]')).filter(
      (el) => !(el as HTMLButtonElement).disabled && el.tabIndex >= 0 && (el.getClientRects().length > 0 || el.matches('input[type=file]')),
    );
    all.forEach((el, i) => el.setAttribute('data-tab-i', String(i)));
    return all.length;
  });
  expect(total).toBeGreaterThan(opts.atLeast);
  const seen = new Set<string>();
  const noRing: string[] = [];
  for (let i = 0; i < total + opts.extraTabs && seen.size < total; i++) {
    await page.keyboard.press('Tab');
    const r = await page.evaluate(() => {
      const el = document.activeElement as HTMLElement | null;
      if (!el || !el.hasAttribute('data-tab-i')) return null;
      const ringed = [el, el.parentElement].some(
        (x) => x && getComputedStyle(x).outlineStyle !== 'none' && parseFloat(getComputedStyle(x).outlineWidth) >= 1,
      );
      return { i: el.getAttribute('data-tab-i')!, ringed, what: el.outerHTML.slice(0, 80) };
    });
    if (!r) continue;
    seen.add(r.i);
    if (!r.ringed) noRing.push(r.what);
  }
  expect(noRing, 'focused without a visible ring').toEqual([]);
  const missed = await page.evaluate(
    (seen) =>
      Array.from(document.querySelectorAll('[data-tab-i]'))
        .filter((el) => !seen.includes(el.getAttribute('data-tab-i')!))
        .map((el) => el.outerHTML.slice(0, 80)),
    [...seen],
  );
  expect(missed, 'controls Tab never reached').toEqual([]);
}
