import { test, expect } from './fixtures.ts';
import { readFileSync, writeFileSync } from 'node:fs';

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
  await page.locator('#eq03').fill('9');
  const mine = await page.locator('#solve-result').textContent();
  await page.goto('#/vectors?eq=2,0,0,2,0,2,0,4,0,0,2,6');
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  await expect(page.locator('.notice.info')).toContainText('link you opened');
  await page.getByRole('button', { name: 'Go back to my saved work' }).click();
  await expect(page.locator('#solve-result')).toHaveText(mine!);
});

test('export and import of a page’s state as a JSON file', async ({ page }, info) => {
  await page.goto('#/vectors');
  await page.locator('#eq03').fill('8');
  const mine = await page.locator('#solve-result').textContent();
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
