import type { Page } from '@playwright/test';
import { test, expect } from './fixtures.ts';
import { readFileSync, writeFileSync } from 'node:fs';

/** Types v into x + y + z = v of 1.4.2 and returns the solution once the page has drawn it (the next frame). */
async function solveWith(page: Page, v: string): Promise<string> {
  const out = page.locator('#solve-result');
  const before = await out.textContent();
  await page.locator('#eq03').fill(v);
  await expect(out).not.toHaveText(before!);
  return (await out.textContent())!;
}

test('a page keeps its work across reloads and visits; Reset brings back the assignment’s example', async ({ page }) => {
  await page.goto('#/vectors');
  await page.locator('#eq03').fill('7');
  await expect(page.locator('#solve-result')).not.toHaveText('[x y z] = [1 2 3]');
  const changed = await page.locator('#solve-result').textContent();
  // Leave, come back through a plain link without parameters: the work is restored.
  await page.goto('#/');
  await page.locator('nav a[data-route="vectors"]').click();
  await expect(page.locator('#solve-result')).toHaveText(changed!);
  await expect(page.locator('.notice.info')).toContainText('restored');
  // A fresh page load of the bare route restores it too (browser restart: same localStorage).
  await page.goto('about:blank');
  await page.goto('#/vectors');
  await expect(page.locator('#solve-result')).toHaveText(changed!);
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  await page.reload();
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
});

test('a shared link wins over the stored state and says so; the stored work is one click away', async ({ page }) => {
  await page.goto('#/vectors');
  const mine = await solveWith(page, '9');
  await page.goto('#/vectors?eq=2,0,0,2,0,2,0,4,0,0,2,6');
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  await expect(page.locator('.notice.info')).toContainText('link you opened');
  await page.getByRole('button', { name: 'Go back to my saved work' }).click();
  await expect(page.locator('#solve-result')).toHaveText(mine!);
});

test('export and import of a page’s state as a JSON file', async ({ page }, info) => {
  await page.goto('#/vectors');
  const mine = await solveWith(page, '8');
  const download = page.waitForEvent('download');
  await page.locator('button[data-action="export"]').click();
  const file = info.outputPath('state.json');
  await (await download).saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  expect(saved).toMatchObject({ app: 'icg-lab', route: 'vectors' });
  expect(saved.params.eq.split(',')[3]).toBe('8');
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(file);
  await expect(page.locator('#solve-result')).toHaveText(mine!);
  // A file for another page, or not JSON, is refused with a message.
  const bad = info.outputPath('bad.json');
  writeFileSync(bad, JSON.stringify({ ...saved, route: 'line' }));
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(bad);
  await expect(page.locator('.notice.error')).toContainText('#/line, not #/vectors');
  writeFileSync(bad, 'not json');
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(bad);
  await expect(page.locator('.notice.error').last()).toContainText('not JSON');
  await expect(page.locator('#solve-result')).toHaveText(mine!);
});

// Every state a link, an import, a reset or another tab replaced is kept in a
// short per-page history, “Earlier work” in the tools bar; storage that refuses a write is said once.
const earlier = (page: Page) => page.locator('details.earlier-work');
async function openEarlier(page: Page) {
  const d = earlier(page);
  if ((await d.getAttribute('open')) === null) await d.locator('summary').click();
  return d.locator('li');
}

test('two links in turn lose nothing: each replaced state is in “Earlier work”, restorable', async ({ page }) => {
  await page.goto('#/line');
  await page.locator('#line-x1').fill('77');
  await expect(page).toHaveURL(/x1=77/);
  await page.goto('about:blank');
  await page.goto('#/line?x1=11'); // a shared link, opened in this tab
  await expect(page.locator('#line-x1')).toHaveValue('11');
  await expect(page.locator('.notice.info')).toContainText('link you opened');
  await page.goto('#/line?x1=22'); // a second link: only the hash changes
  await expect(page.locator('#line-x1')).toHaveValue('22');
  await expect(page.locator('.notice.info')).toContainText('link you opened');
  let items = await openEarlier(page);
  await expect(items).toHaveCount(2);
  await expect(items.nth(0)).toContainText('x1=11');
  await expect(items.nth(0)).toContainText('replaced by a link');
  await expect(items.nth(1)).toContainText('x1=77');
  // “Go back” brings the state the last link replaced (the first link’s); nothing is dropped
  await page.getByRole('button', { name: 'Go back to my saved work' }).click();
  await expect(page.locator('#line-x1')).toHaveValue('11');
  items = await openEarlier(page);
  await expect(items).toHaveCount(2);
  await expect(items.nth(0)).toContainText('x1=22');
  await items.filter({ hasText: 'x1=77' }).getByRole('button', { name: 'Restore' }).click();
  await expect(page.locator('#line-x1')).toHaveValue('77');
  await page.reload();
  await expect(page.locator('#line-x1')).toHaveValue('77');
  await expect(page.locator('.notices')).not.toContainText('link you opened');
  items = await openEarlier(page);
  await expect(items).toHaveCount(2);
  await expect(items.filter({ hasText: 'x1=11' })).toHaveCount(1);
  await expect(items.filter({ hasText: 'x1=22' })).toHaveCount(1);
  await expect(page.locator('body')).not.toContainText(/NaN|Infinity|undefined|Invalid Date/);
});

test('Import state and Reset keep the work they replace in “Earlier work”', async ({ page }, info) => {
  await page.goto('#/vectors');
  const eight = await solveWith(page, '8');
  const download = page.waitForEvent('download');
  await page.locator('button[data-action="export"]').click();
  const file = info.outputPath('state.json');
  await (await download).saveAs(file);
  const five = await solveWith(page, '5');
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(file);
  await expect(page.locator('#solve-result')).toHaveText(eight!);
  let items = await openEarlier(page);
  await expect(items).toHaveCount(1);
  await expect(items.first()).toContainText('replaced by an import');
  await expect(items.first()).toContainText('eq=1,1,1,5');
  await items.first().getByRole('button', { name: 'Restore' }).click();
  await expect(page.locator('#solve-result')).toHaveText(five!);
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  items = await openEarlier(page);
  await expect(items.first()).toContainText('replaced by a reset');
  await items.first().getByRole('button', { name: 'Restore' }).click();
  await expect(page.locator('#solve-result')).toHaveText(five!);
});

test('two tabs on one page: a reload is not “a link”, and neither tab’s work is lost', async ({ context }) => {
  const a = await context.newPage(),
    b = await context.newPage();
  await a.goto('#/vectors');
  const seven = await solveWith(a, '7');
  await b.goto('#/vectors'); // restores 7 from storage
  await expect(b.locator('#solve-result')).toHaveText(seven!);
  const nine = await solveWith(b, '9');
  await a.reload();
  await expect(a.locator('#solve-result')).toHaveText(seven!); // the tab's own work, from its URL
  await expect(a.locator('.notices')).not.toContainText('link you opened');
  await expect(a.locator('.notice.info')).toContainText('another tab');
  let items = await openEarlier(a);
  await expect(items.first()).toContainText('eq=1,1,1,9');
  await expect(items.first()).toContainText('another tab');
  // B edits again, then A edits: B's newer work is kept before A's write replaces it
  await b.locator('#eq03').fill('10');
  // localStorage reaches another tab's process a moment later; a person edits after that
  await expect.poll(() => a.evaluate(() => localStorage.getItem('icg-lab:v1:vectors') ?? '')).toContain('1%2C1%2C1%2C10');
  await a.locator('#eq03').fill('6');
  // A writes in its next frame (and first keeps B's newer work); B reloads once it can see that write
  await expect.poll(() => b.evaluate(() => localStorage.getItem('icg-lab:v1:vectors') ?? '')).toContain('1%2C1%2C1%2C6');
  await b.reload();
  await expect(b.locator('#solve-result')).not.toHaveText(seven!);
  await expect(b.locator('.notices')).not.toContainText('link you opened');
  items = await openEarlier(b);
  await expect(items.filter({ hasText: 'eq=1,1,1,10' })).toHaveCount(1);
  await expect(items.filter({ hasText: 'eq=1,1,1,9' })).toHaveCount(1);
  expect(nine).not.toBe(seven);
});

for (const [what, init, reason] of [
  [
    'full',
    () => {
      const set = Storage.prototype.setItem;
      Storage.prototype.setItem = function (this: Storage, k: string, v: string) {
        if (this === window.localStorage) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        return set.call(this, k, v);
      };
    },
    'full',
  ],
  [
    'blocked',
    () => {
      Object.defineProperty(window, 'localStorage', {
        get() {
          throw new DOMException('The operation is insecure.', 'SecurityError');
        },
      });
    },
    'blocks',
  ],
] as const) {
  test(`storage ${what}: an edit that cannot be saved says so once, and the page keeps working`, async ({ page }) => {
    await page.addInitScript(init);
    await page.goto('#/vectors');
    await page.locator('#eq03').fill('7');
    const warn = page.locator('.notice', { hasText: 'Your work cannot be kept in this browser: ' });
    await expect(warn).toHaveCount(1);
    await expect(warn).toContainText(reason);
    await expect(warn).toBeVisible();
    await page.locator('#eq03').fill('8');
    await expect(page.locator('#solve-result')).not.toHaveText('[x y z] = [1 2 3]');
    await expect(page).toHaveURL(/eq=1%2C1%2C1%2C8|eq=1,1,1,8/);
    await expect(warn).toHaveCount(1);
  });
}
