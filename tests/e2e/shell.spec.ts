import { test, expect } from './fixtures.ts';
import { labs } from '../../src/labs/index.ts';

const routes = ['vectors', 'line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals'];

test('the home page lists the eight labs with a picture each', async ({ page }) => {
  await page.goto('#/');
  const cards = page.locator('a.card');
  await expect(cards).toHaveCount(8);
  for (const r of routes) await expect(page.locator(`a.card[data-lab="${r}"] canvas`)).toBeVisible();
  await expect(page.locator('a.card[data-lab="vectors"]')).toContainText('Lab 1');
});

for (const r of routes) {
  test(`#/${r} loads with no console error`, async ({ page }) => {
    await page.goto(`#/${r}`);
    await expect(page.locator('main h1')).toBeVisible();
    await expect(page.locator('main h1')).not.toHaveText('Page not found');
    await expect(page.locator('.error-panel')).toHaveCount(0);
  });
}

test('an unknown route shows a not-found page with a link home', async ({ page }) => {
  await page.goto('#/nowhere');
  await expect(page.locator('main h1')).toHaveText('Page not found');
  await page.locator('.not-found a').click();
  await expect(page.locator('a.card')).toHaveCount(8);
});

test('clicking a card opens the lab; Back returns home', async ({ page }) => {
  await page.goto('#/');
  await page.locator('a.card[data-lab="vectors"]').click();
  await expect(page).toHaveURL(/#\/vectors/);
  await expect(page.locator('main h1')).toContainText('Lab 1');
  await page.goBack();
  await expect(page.locator('a.card')).toHaveCount(8);
});

test('each lab page has an “About this lab” panel whose formulas render with the bundled KaTeX', async ({ page }) => {
  await page.goto('#/vectors');
  const help = page.locator('details.help');
  await expect(help).toHaveCount(1);
  await help.locator('summary').click();
  await expect(help.locator('.katex').first()).toBeVisible();
  expect(await help.locator('.formula').count()).toBeGreaterThanOrEqual(3);
  await expect(help).toContainText('Try this');
  await expect(help).toContainText('Controls');
});

test('the help panel of every lab lists its keys from its lab.ts, and the lead no longer repeats them', async ({ page }) => {
  for (const l of labs) {
    await page.goto(`#/${l.id}`);
    const help = page.locator('details.help');
    await help.locator('summary').click();
    await expect(help.locator('h3', { hasText: 'Keyboard' })).toBeVisible();
    const rows = help.locator('table.keys tr');
    await expect(rows, l.id).toHaveCount(l.keys.keys.length);
    for (const [i, [key, does]] of l.keys.keys.entries()) {
      await expect(rows.nth(i).locator('kbd'), l.id).toHaveText(key);
      await expect(rows.nth(i).locator('td'), l.id).toHaveText(does);
    }
    await expect(help.locator('.help-keys > p')).toHaveText(l.keys.focus);
    await expect(page.locator('p.lead')).not.toContainText('Shift + arrows');
    await expect(page.locator('p.lead')).not.toContainText('Shift+arrows');
  }
});

test('every card on the home page has its picture drawn (not just the background)', async ({ page }) => {
  await page.goto('#/');
  await expect(page.locator('a.card')).toHaveCount(8);
  const drawn = await page.evaluate(() =>
    Array.from(document.querySelectorAll<HTMLCanvasElement>('a.card canvas')).map((c) => {
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let other = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] !== 0x0f || d[i + 1] !== 0x14 || d[i + 2] !== 0x1b) other++;
      return [c.closest('a')!.getAttribute('data-lab'), other / (d.length / 4)] as const;
    }),
  );
  expect(drawn.map(([id]) => id)).toEqual(labs.map((l) => l.id));
  for (const [id, share] of drawn) expect(share, `${id}: share of drawn pixels`).toBeGreaterThan(0.02);
});
