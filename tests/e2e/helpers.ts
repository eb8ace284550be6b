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

/** Presses Tab until `selector` has the focus (keyboard only, as a user would); fails after `max` presses. */
export async function tabTo(page: Page, selector: string, max = 200): Promise<void> {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((s) => !!document.activeElement?.matches(s), selector)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${selector}`);
}

/** Presses `key` `times` times. */
export async function press(page: Page, key: string, times: number): Promise<void> {
  for (let i = 0; i < times; i++) await page.keyboard.press(key);
}

/** The parameters of the page's link (the part of the hash after `?`). */
export const hashQuery = async (page: Page): Promise<URLSearchParams> =>
  new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? '');

/**
 * Waits one animation frame: the page kit saves a plain change (a drag's end) at its next frame,
 * which runs before this frame's callback, so the link then holds it.
 */
export const nextFrame = (page: Page): Promise<void> => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => r())));

/** What differs between the pages that take a dropped OBJ, for `expectDroppedObjKept`. */
export interface ObjDropPage {
  route: string;
  drop: string;
  status: string;
  message: string;
  loaded: string;
  bundled: string | null;
  key: string;
}

/**
 * A malformed OBJ names its line and the previous body stays; the dropped body survives a reload
 * (IndexedDB); Reset brings the bundled one back. Shared by #/body, #/projection and #/bezier.
 */
export async function expectDroppedObjKept(page: Page, pg: ObjDropPage): Promise<void> {
  await page.goto(`#/${pg.route}`);
  if (pg.route === 'projection') await page.locator('#show-select').selectOption('cube');
  await dropText(page, pg.drop, 'tet.obj', TET);
  await expect(page.locator(pg.status)).toContainText(pg.loaded);
  await expect.poll(async () => (await hashQuery(page)).get(pg.key)).toBe('file');
  await dropText(page, pg.drop, 'broken.obj', BROKEN);
  await expect(page.locator(pg.message)).toContainText('broken.obj: line 5: vertex index 9 is out of range');
  if (pg.route === 'projection')
    await expect(page.locator('#projected tr')).toHaveCount(5); // 4 vertices of the tetrahedron
  else await expect(page.locator(pg.status)).toContainText(pg.loaded);
  // a reload restores the dropped file from IndexedDB
  await page.waitForTimeout(300); // the save to IndexedDB is asynchronous
  await page.reload();
  await expect(page.locator(pg.status)).toContainText('tet.obj');
  await expect(page.locator(pg.status)).toContainText(
    pg.route === 'bezier' ? 'kept in this browser' : pg.route === 'body' ? '4 vertices' : 'kept in this browser',
  );
  if (pg.route === 'projection') await expect(page.locator('#projected tr')).toHaveCount(5);
  await expect(page.locator('body')).not.toContainText('NaN');
  // Reset to the assignment's example: the bundled default again
  await page.locator('button[data-action="reset"]').click();
  await expect.poll(async () => (await hashQuery(page)).get(pg.key)).not.toBe('file');
  if (pg.bundled) await expect(page.locator(pg.status)).toContainText(pg.bundled);
  else await expect(page.locator('#projected tr')).toHaveCount(5); // the default square: 4 vertices
  await expect(page.locator(pg.status)).not.toContainText('tet.obj');
}

/** The position readout ("step i of n") and the polite live region of the step-through `id` (src/app/step-through.ts). */
export const stepPos = (page: Page, id: string) => page.locator(`#${id}-pos`);
export const stepLive = (page: Page, id: string) => page.locator(`#${id}-live`);

/**
 * Each bad value of a step-through's link parameter is named in the kit's notice and ignored: the
 * page opens `url(bad)`, shows the notice `why` and then what `idle` checks (not walking).
 */
export async function expectBadStepLinks(
  page: Page,
  url: (bad: string) => string,
  cases: [bad: string, why: string][],
  idle: () => Promise<void>,
): Promise<void> {
  for (const [bad, why] of cases) {
    await page.goto(url(bad));
    await expect(page.locator('.notice', { hasText: why })).toBeVisible();
    await idle();
  }
}
