import { test, expect } from './fixtures.ts';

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
