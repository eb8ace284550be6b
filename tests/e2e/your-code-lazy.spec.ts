// "Your code" loads its editor (CodeMirror) and its runner (fast-check) only when the panel is first
// opened: a page whose panel stays closed never requests them; while they load the panel says so,
// and a failed load says what went wrong, keeps the student's code and can be tried again.
import { test, expect } from './fixtures.ts';
import type { Page, Route } from '@playwright/test';
import { check, editorText, openYourCode, putCode, run } from './your-code-helpers.ts';

const EDITOR_CHUNK = /\/assets\/code-editor-[\w-]+\.js$/;
const RUNNER_CHUNK = /\/assets\/runner-[\w-]+\.js$/;

/** Every script the page requests, by address. */
function scripts(page: Page): string[] {
  const seen: string[] = [];
  page.on('request', (r) => {
    if (r.resourceType() === 'script') seen.push(r.url());
  });
  return seen;
}

/** Two endpoints only: a line that fails on any case with a pixel between them. */
const ENDS_ONLY = 'function line(x1, y1, x2, y2, setPixel) {\n  setPixel(x1, y1);\n  setPixel(x2, y2);\n}\n';

test('the editor and the runner are requested only when the panel is opened; then it works', async ({ page }) => {
  const seen = scripts(page);
  // hold the editor's chunk back until the loading state has been seen
  let release: () => void = () => {};
  const held = new Promise<void>((res) => (release = res));
  await page.route(EDITOR_CHUNK, async (route: Route) => {
    await held;
    await route.continue();
  });
  await page.goto('#/line');
  await expect(page.locator('#line-count')).toContainText('191 pixels');
  await page.waitForLoadState('networkidle');
  expect(seen.some((u) => /\/assets\/index-[\w-]+\.js$/.test(u))).toBe(true); // the count sees the page's scripts
  expect(seen.filter((u) => EDITOR_CHUNK.test(u) || RUNNER_CHUNK.test(u))).toEqual([]);
  await expect(page.locator('.your-code .cm-content')).toHaveCount(0);

  await page.locator('button[data-action="your-code"]').click();
  await expect(page.locator('[data-testid="yc-loading"]')).toHaveText('Loading the editor…');
  await expect(page.locator('button[data-action="yc-check"]')).toBeDisabled();
  await expect(page.locator('button[data-action="yc-run"]')).toBeDisabled();
  await page.locator('.your-code').screenshot({ path: test.info().outputPath('loading.png') });
  release();
  await expect(page.locator('.your-code .cm-content')).toBeVisible();
  await expect(page.locator('[data-testid="yc-loading"]')).toHaveCount(0);
  expect(seen.filter((u) => EDITOR_CHUNK.test(u))).toHaveLength(1);
  expect(seen.filter((u) => RUNNER_CHUNK.test(u))).toHaveLength(1);
  await expect(page.locator('.your-code .cm-content')).toBeFocused();
  await page.locator('.your-code').screenshot({ path: test.info().outputPath('opened.png') });

  await putCode(page, ENDS_ONLY);
  expect(await run(page)).toContain('Your result for line(10, 10, 200, 100, setPixel)');
  await expect(page.locator('[data-testid="yc-pixel-counts"]')).toContainText('189 only ours, 0 only yours');
  expect(await check(page)).toMatch(/^\d+ of 300 cases passed; \d+ failed/);
  await expect(page.locator('[data-testid="yc-case"]')).toHaveText(/^line\(/);

  // closing and opening again loads nothing more and keeps the text
  const count = seen.length;
  await page.locator('button[data-action="your-code"]').click();
  await page.locator('button[data-action="your-code"]').click();
  await expect.poll(() => editorText(page)).toBe(ENDS_ONLY);
  expect(seen.slice(count).filter((u) => EDITOR_CHUNK.test(u) || RUNNER_CHUNK.test(u))).toEqual([]);
});

test('a failed load says so, keeps the code, and Try again loads the editor with it', async ({ page, consoleErrors }) => {
  await page.goto('#/line');
  await page.evaluate((code) => localStorage.setItem('icg:code:line:line', code), '// kept\n' + ENDS_ONLY);
  await page.reload();
  await page.route(EDITOR_CHUNK, (route) => route.abort('internetdisconnected'));
  await page.locator('button[data-action="your-code"]').click();
  const failed = page.locator('[data-testid="yc-load-failed"]');
  await expect(failed).toContainText('The editor could not be loaded');
  await expect(failed).toContainText('Your code is kept in this browser');
  await expect(failed).not.toContainText('http');
  await expect(page.locator('button[data-action="yc-check"]')).toBeDisabled();
  await expect(page.locator('[data-testid="yc-live"]')).toContainText('could not be loaded');
  await page.locator('.your-code').screenshot({ path: test.info().outputPath('failed.png') });
  expect(await page.evaluate(() => localStorage.getItem('icg:code:line:line'))).toBe('// kept\n' + ENDS_ONLY);

  await page.unroute(EDITOR_CHUNK);
  await page.locator('button[data-action="yc-load-again"]').click();
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe('// kept\n' + ENDS_ONLY);
  await expect(failed).toHaveCount(0);
  await expect(page.locator('button[data-action="yc-check"]')).toBeEnabled();
  // the refused request is the only console error, and it is expected here
  const other = consoleErrors.filter((e) => !/Failed to load resource|net::ERR_INTERNET_DISCONNECTED|code-editor/.test(e));
  expect(other).toEqual([]);
  consoleErrors.length = 0;
});
