// Python on the Your code panel: Pyodide from the app's own origin, in the same sandbox as
// JavaScript, a right and a wrong line() on #/line, the code kept per language.
import { test, expect } from './fixtures.ts';
import { check, editorText, openYourCode, putCode } from './your-code-helpers.ts';
import type { Page } from '@playwright/test';
import { RIGHT_LINE } from '../python-line.ts';

/** Presses Run and returns the sentence about the result (each Run starts Pyodide in a fresh worker: seconds). */
async function run(page: Page): Promise<string> {
  await page.locator('button[data-action="yc-run"]').click();
  const line = page.locator('[data-testid="yc-run"], .yc-out .yc-problem').first();
  await expect(line).toBeVisible({ timeout: 120_000 });
  return (await line.textContent()) ?? '';
}

test.use({ viewport: { width: 1280, height: 1400 } });

/** The same, one pixel short. */
const SHORT_LINE = RIGHT_LINE.replace('range(dx + 1)', 'range(dx)').replace('range(dy + 1)', 'range(dy)');

test('a right and a wrong Python line() on #/line, nothing fetched from elsewhere, the code kept per language', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(180_000);
  const origin = new URL(baseURL!).origin;
  const requests: string[] = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto('#/line');
  await openYourCode(page);
  const js = await editorText(page);
  expect(js).toContain('function line');

  await page.locator('select[data-action="yc-language"]').selectOption('python');
  await expect.poll(() => editorText(page)).toContain('def line(x1, y1, x2, y2, setPixel):');
  await expect(page.locator('.yc-signature')).toContainText('Python');

  await putCode(page, RIGHT_LINE);
  expect(await check(page, 120_000)).toContain('300 of 300 cases passed');
  expect(await run(page)).toContain('the same as ours');

  await putCode(page, SHORT_LINE);
  expect(await check(page, 120_000)).toMatch(/^\d+ of 300 cases passed; \d+ failed/);
  // shrunk: the smallest failing line is a single point, whose only pixel is missing
  await expect(page.locator('[data-testid="yc-case"]')).toContainText('line(0, 0, 0, 0');

  // each language keeps its own code, and the page remembers the language
  await page.locator('select[data-action="yc-language"]').selectOption('js');
  await expect.poll(() => editorText(page)).toBe(js);
  await page.locator('select[data-action="yc-language"]').selectOption('python');
  await expect.poll(() => editorText(page)).toBe(SHORT_LINE);
  await page.reload();
  await openYourCode(page);
  await expect(page.locator('select[data-action="yc-language"]')).toHaveValue('python');
  await expect.poll(() => editorText(page)).toBe(SHORT_LINE);

  const away = requests.filter((u) => !u.startsWith(origin + '/') && !u.startsWith('blob:') && !u.startsWith('data:'));
  expect(away).toEqual([]);
  expect(requests.some((u) => u.startsWith(`${origin}/pyodide/pyodide.asm.wasm`))).toBe(true);
});

test('a Python error names its line; an endless loop runs out of time; print goes to the console', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('#/line');
  await openYourCode(page);
  await page.locator('select[data-action="yc-language"]').selectOption('python');
  await putCode(page, 'def line(x1, y1, x2, y2, setPixel):\n    print("hello")\n    return 1 / 0\n');
  expect(await run(page)).toContain('ZeroDivisionError');
  await expect(page.locator('.yc-out')).toContainText('line 3');
  await expect(page.locator('.yc-out')).toContainText('hello');
  await putCode(page, 'def line(x1, y1, x2, y2, setPixel):\n    while True:\n        setPixel(x1, y1)\n');
  expect(await check(page, 120_000)).toMatch(/Too many pixels|setPixel/);
});

test('Earlier work restores Python code into Python, the JavaScript left as it was', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  const js = await editorText(page);
  await page.locator('select[data-action="yc-language"]').selectOption('python');
  await putCode(page, '# mine before the reset\n');
  await page.locator('button[data-action="yc-reset"]').click();
  await expect.poll(() => editorText(page)).toContain('def line(');
  await page.locator('select[data-action="yc-language"]').selectOption('js');
  await expect.poll(() => editorText(page)).toBe(js);
  const d = page.locator('details.earlier-work');
  if ((await d.getAttribute('open')) === null) await d.locator('summary').click();
  await d
    .locator('li')
    .filter({ hasText: '# mine before the reset' })
    .getByRole('button', { name: /Restore/ })
    .click();
  await expect(page.locator('select[data-action="yc-language"]')).toHaveValue('python');
  await expect.poll(() => editorText(page)).toBe('# mine before the reset\n');
  await page.locator('select[data-action="yc-language"]').selectOption('js');
  await expect.poll(() => editorText(page)).toBe(js);
});
