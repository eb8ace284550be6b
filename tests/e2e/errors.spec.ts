import { test as base, expect } from '@playwright/test';

// Not the shared fixture: this test provokes a failure on purpose (its console error is expected).
base('a page that fails to load shows an error panel with a reset; the rest of the app keeps working', async ({ page }) => {
  // Break the lazily loaded chunk of the lab 1 page, as a failed load or a bug in it would.
  await page.route(/assets\/page-[^/]*\.js$/, (r) => r.abort());
  await page.goto('#/vectors');
  const panel = page.locator('.error-panel');
  await expect(panel).toBeVisible();
  await expect(panel).toContainText('This page ran into a problem');
  await expect(panel.getByRole('link', { name: 'Reset this page' })).toBeVisible();
  await page.unroute(/assets\/page-[^/]*\.js$/);
  await panel.getByRole('link', { name: 'Home' }).click();
  await expect(page.locator('a.card')).toHaveCount(8);
  await page.locator('nav a[data-route="polygon"]').click();
  await expect(page.locator('main h1')).toContainText('Lab 3');
});
