// The "Your code" panel as a student uses it: every pixel counted, the call shown as the function
// gets it, an unreadable paste clearing the old verdict, the keyboard (Tab order, Ctrl+Enter, the
// chosen function kept) and no code ever lost (an import, another tab, a reset, too long a text,
// full storage: the replaced code is in "Earlier work" or still kept).
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures.ts';
import { check, editorText, openYourCode, putCode, run, RIGHT_LINE } from './your-code-helpers.ts';
import { writeFileSync } from 'node:fs';

test.use({ viewport: { width: 1280, height: 1400 } });

const earlierItems = async (page: Page) => {
  const d = page.locator('details.earlier-work');
  if ((await d.getAttribute('open')) === null) await d.locator('summary').click();
  return d.locator('li');
};

test('Run counts every pixel of a 251-pixel line, not the first 200', async ({ page }) => {
  await page.goto('#/line?x1=0&y1=0&x2=250&y2=0');
  await openYourCode(page);
  await putCode(page, RIGHT_LINE);
  expect(await run(page)).toContain('the same as ours');
  await expect(page.locator('[data-testid="yc-pixel-counts"]')).toHaveText('Ours 251 pixels, yours 251: 0 only ours, 0 only yours');
});

test('a failing case of over 200 pixels is counted whole; its JSON says “the first 200 of N”', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  // right, but one pixel too many on lines longer than 210 pixels: the shrunk case has over 200 pixels
  await putCode(page, RIGHT_LINE.replace('{\n  const dx', '{\n  if (Math.abs(x2 - x1) > 210) setPixel(x1, y1 + 1);\n  const dx'));
  expect(await check(page, 120_000)).toMatch(/failed/);
  const counts = page.locator('.yc-verdict [data-testid="yc-pixel-counts"]');
  await expect(counts).toContainText('0 only ours, 1 only yours');
  const text = (await counts.textContent()) ?? '';
  const [, ours, yours] = /Ours (\d+) pixels, yours (\d+)/.exec(text) ?? [];
  expect(Number(ours)).toBeGreaterThan(210);
  expect(Number(yours)).toBe(Number(ours) + 1);
  await page.locator('.yc-raw summary').click();
  await expect(page.locator('.yc-raw')).toContainText(`the first 200 of ${yours}`);
});

test('#/shading’s Run line shows the constants intensity gets (k_a 0.2), not the case’s hundredths', async ({ page }) => {
  await page.goto('#/shading');
  await openYourCode(page, 'intensity');
  const said = await run(page);
  expect(said).toContain('"ka":0.2');
  expect(said).toContain('"kd":0.6');
  expect(said).not.toContain('"ka":20');
});

test('an unreadable paste takes the previous verdict away', async ({ page }) => {
  await page.goto('#/line?x1=0&y1=0&x2=3&y2=1');
  await openYourCode(page);
  await page.locator('.yc-paste summary').click();
  await page.locator('[data-testid="yc-paste"]').fill('0 0\n1 0\n2 1\n3 1\n');
  await page.locator('button[data-action="yc-compare"]').click();
  await expect(page.locator('[data-testid="yc-run"]')).toContainText('the same as ours');
  await page.locator('[data-testid="yc-paste"]').fill('zero zero\n');
  await page.locator('button[data-action="yc-compare"]').click();
  await expect(page.locator('.yc-paste .yc-problem')).toContainText('Cannot read the output');
  await expect(page.locator('[data-testid="yc-run"]')).toHaveCount(0);
  await expect(page.locator('[data-testid="yc-out"]')).toBeEmpty();
});

test('keyboard: Run and Check come after the editor; Ctrl+Enter runs; the chosen function survives a reload', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(page, RIGHT_LINE);
  await page.keyboard.press('Escape');
  await page.keyboard.press('Tab');
  await expect(page.locator('button[data-action="yc-run"]')).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(page.locator('button[data-action="yc-check"]')).toBeFocused();
  // Ctrl+Enter in the editor runs the code and inserts nothing
  await page.locator('.your-code .cm-content').click();
  await page.keyboard.press('Control+Enter');
  await expect(page.locator('[data-testid="yc-run"]')).toContainText('the same as ours');
  expect(await editorText(page)).toBe(RIGHT_LINE);
  await page.locator('[data-testid="yc-out"]').evaluate((el) => (el.textContent = ''));
  await page.keyboard.press('Meta+Enter');
  await expect(page.locator('[data-testid="yc-run"]')).toContainText('the same as ours');

  await page.goto('#/polygon');
  await openYourCode(page, 'fillPolygon');
  await expect.poll(() => editorText(page)).toContain('function fillPolygon');
  await page.reload();
  await openYourCode(page);
  await expect(page.locator('select[data-action="yc-function"]')).toHaveValue('fillPolygon');
  await expect.poll(() => editorText(page)).toContain('function fillPolygon');
});

test('Import with code keeps the code it replaces in Earlier work, restorable', async ({ page }, info) => {
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(page, '// mine before the import\n' + RIGHT_LINE);
  const file = info.outputPath('state.json');
  writeFileSync(file, JSON.stringify({ app: 'icg-lab', version: 1, route: 'line', params: {}, code: { line: '// imported\n' } }));
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(file);
  await expect(page.locator('button[data-action="your-code"]')).toHaveAttribute('aria-expanded', 'false');
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe('// imported\n');
  const items = await earlierItems(page);
  const mine = items.filter({ hasText: '// mine before the import' });
  await expect(mine).toHaveCount(1);
  await expect(mine).toContainText('replaced by an import');
  await mine.getByRole('button', { name: /Restore/ }).click();
  await expect.poll(() => editorText(page)).toBe('// mine before the import\n' + RIGHT_LINE);
  // the imported code is kept in turn
  await expect((await earlierItems(page)).filter({ hasText: '// imported' })).toHaveCount(1);
  await page.reload();
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe('// mine before the import\n' + RIGHT_LINE);
});

test('Reset to starter keeps the replaced code in Earlier work', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  const starter = await editorText(page);
  await putCode(page, '// mine before the reset\n');
  await page.locator('button[data-action="yc-reset"]').click();
  await expect.poll(() => editorText(page)).toBe(starter);
  const mine = (await earlierItems(page)).filter({ hasText: '// mine before the reset' });
  await expect(mine).toContainText('replaced by Reset to starter');
  await mine.getByRole('button', { name: /Restore/ }).click();
  await expect.poll(() => editorText(page)).toBe('// mine before the reset\n');
});

test('two tabs: code typed in one reaches the other’s editor, and one character in the second overwrites nothing', async ({ context }) => {
  const a = await context.newPage(),
    b = await context.newPage();
  await a.goto('#/line');
  await b.goto('#/line');
  await openYourCode(a);
  await openYourCode(b);
  await putCode(a, '// written in tab A\n');
  await expect.poll(() => editorText(b)).toBe('// written in tab A\n');
  await expect(b.locator('.notice', { hasText: 'another tab' })).toBeVisible();
  await b.locator('.your-code .cm-content').click();
  await b.keyboard.press('ControlOrMeta+End');
  await b.keyboard.type('x');
  await expect.poll(() => editorText(a)).toBe('// written in tab A\nx');
  await a.reload();
  await openYourCode(a);
  await expect.poll(() => editorText(a)).toBe('// written in tab A\nx');
});

test('code over 200,000 characters is refused with a notice, the editor keeps it and storage the last kept', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(page, '// short\n');
  const long = '// long\n' + 'x'.repeat(200_000);
  await page.locator('.your-code .cm-content').click();
  await page.keyboard.press('ControlOrMeta+End');
  await page.keyboard.insertText(long);
  // the count is the editor's whole text: '// short\n' and the long text
  await expect(page.locator('.notice', { hasText: 'over the 200,000' })).toContainText('it is 200,017 characters long');
  expect(await page.evaluate(() => localStorage.getItem('icg:code:line:line'))).toBe('// short\n');
});

test('storage full: the kept code is the last good one, never the empty edit on the way; the page says so', async ({ page }) => {
  await page.addInitScript(() => {
    const set = Storage.prototype.setItem;
    Storage.prototype.setItem = function (this: Storage, k: string, v: string) {
      if (this === window.localStorage && v.length > 2000) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return set.call(this, k, v);
    };
  });
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(page, RIGHT_LINE); // select all, Delete (an empty editor), then the text: all kept
  const big = '// too big for the full storage ' + 'x'.repeat(3000) + '\n'; // one line: the editor shows it whole
  await putCode(page, big);
  expect(await page.evaluate(() => localStorage.getItem('icg:code:line:line'))).toBe(RIGHT_LINE);
  await expect(page.locator('.notice', { hasText: 'full' })).toBeVisible();
  await expect(page.locator('.notice', { hasText: 'full' })).toContainText('last kept');
  await page.reload();
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe(RIGHT_LINE);
});
