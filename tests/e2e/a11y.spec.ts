// Accessibility: axe-core (WCAG 2 A and AA, 2.1 AA and axe's best practices) on every page: home,
// the eight labs at their defaults, a walk in progress on each page that has one, and the Your
// code panel open. Any violation fails, with its rule, the elements and what axe says to fix.
// axe is injected from node_modules (no network); the app's CSP forbids an inline script, so the
// test context bypasses it (axe reads the page, it changes nothing).
import { createRequire } from 'node:module';
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { openYourCode, putCode } from './your-code-helpers.ts';

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21aa', 'best-practice'];

test.use({ bypassCSP: true });

interface Found {
  id: string;
  help: string;
  nodes: { target: string; summary: string }[];
}

/** The page's violations, each with the elements it names and axe's summary of the fix. */
async function violations(page: Page): Promise<Found[]> {
  await page.addScriptTag({ path: AXE });
  return page.evaluate(async (tags) => {
    const axe = (window as unknown as { axe: { run(c: Document, o: object): Promise<{ violations: unknown[] }> } }).axe;
    const r = await axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
    return (r.violations as { id: string; help: string; nodes: { target: string[]; failureSummary?: string }[] }[]).map((v) => ({
      id: v.id,
      help: v.help,
      nodes: v.nodes.map((n) => ({ target: n.target.join(' '), summary: (n.failureSummary ?? '').replace(/\s+/g, ' ') })),
    }));
  }, TAGS);
}

/** Opens `route`, waits until the page has drawn (its main content and no request in flight) and runs axe. */
async function expectNoViolations(page: Page, route: string, ready?: (page: Page) => Promise<void>): Promise<void> {
  await page.goto(route);
  await expect(page.locator('main .page').first()).toBeVisible();
  await page.waitForLoadState('networkidle');
  if (ready) await ready(page);
  expect(await violations(page), `axe on ${route}`).toEqual([]);
}

const PAGES: [string, string | null][] = [
  ['#/', null],
  ['#/vectors', '#vec-table, table'],
  ['#/line', '#line-canvas'],
  ['#/polygon', '#poly-canvas, canvas'],
  ['#/body', 'canvas'],
  ['#/projection', 'canvas'],
  ['#/bezier', 'canvas'],
  ['#/shading', 'canvas'],
  ['#/fractals', 'canvas'],
];

// each page at a desktop's width and a phone's (where wide content scrolls in its box)
const WIDTHS = [1280, 390];

for (const width of WIDTHS)
  for (const [route, shown] of PAGES)
    test(`axe finds no violation on ${route} at ${width} px`, async ({ page }) => {
      await page.setViewportSize({ width, height: 900 });
      await expectNoViolations(
        page,
        route,
        shown ? (pg) => expect(pg.locator(shown).filter({ visible: true }).first()).toBeVisible() : undefined,
      );
    });

// a walk in progress on every page that has one (the current step's row, the live region, the tables)
const WALKS: [string, string][] = [
  ['#/vectors?bstep=3', 'bary-step'],
  ['#/vectors?estep=2', 'estep'],
  ['#/line?x1=10&y1=10&x2=16&y2=13&step=3', 'line-step'],
  ['#/polygon?step=120', 'poly-step'],
  ['#/polygon?tstep=2', 'poly-test-step'],
  ['#/body?step=2', 'body-step'],
  ['#/projection?step=3', 'proj-step'],
  ['#/bezier?t=0.5&level=1', 'bezier-step'],
  ['#/shading?stage=2', 'shading-step'],
  ['#/fractals?orbit=m:300,240&ostep=3', 'orbit-step'],
];

for (const width of WIDTHS)
  for (const [route] of WALKS)
    test(`axe finds no violation during a walk: ${route} at ${width} px`, async ({ page }) => {
      await page.setViewportSize({ width, height: 900 });
      await expectNoViolations(page, route, async (pg) => {
        await expect(
          pg
            .locator('.step-through [id$="-pos"]')
            .filter({ hasText: / of \d+$/ })
            .first(),
        ).toBeVisible();
      });
    });

for (const width of WIDTHS)
  test(`axe finds no violation with the Your code panel open (code longer than the editor) at ${width} px`, async ({ page }) => {
    await page.setViewportSize({ width, height: 900 });
    await page.goto('#/line');
    await openYourCode(page);
    // enough lines, and one long line, that the editor scrolls both ways
    const long = `// ${'a long comment '.repeat(20)}\n${'let x = 1;\n'.repeat(60)}`;
    await putCode(page, long);
    await page.waitForLoadState('networkidle');
    expect(await violations(page), 'axe on #/line with Your code open').toEqual([]);
  });

test('the skip link is the first Tab stop and moves the focus to the page’s main content', async ({ page }) => {
  for (const route of ['#/', '#/polygon']) {
    await page.goto('about:blank'); // a fresh document: nothing has the focus yet
    await page.goto(route);
    await expect(page.locator('main .page').first()).toBeVisible();
    await page.keyboard.press('Tab');
    const skip = page.locator('a.skip-link');
    await expect(skip).toBeFocused();
    await expect(skip).toHaveText('Skip to content');
    await expect(skip).toBeInViewport();
    await page.keyboard.press('Enter');
    await expect(page.locator('#main')).toBeFocused();
    expect(await page.evaluate(() => location.hash)).toBe(route); // the hash (the router's) is untouched
    // the next Tab goes to the page's first control, not back to the header's links
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => !!document.activeElement?.closest('main'))).toBe(true);
  }
});
