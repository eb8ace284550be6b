import { test, expect } from './fixtures.ts';

// Every page opened with garbage in every one of its hash parameters renders, says so in a notice,
// shows no NaN / Infinity and logs no console error (the fixture checks that).
const routes = ['vectors', 'line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals'];
const garbage = ['abc', '1e999', '-', '%00', 'NaN', '1,2,x', '<b>x</b>'];

for (const r of routes) {
  test(`#/${r} with garbage in every hash parameter`, async ({ page }) => {
    await page.goto(`#/${r}`);
    await expect(page.locator('main h1')).toBeVisible();
    const keys = ((await page.locator('.page').getAttribute('data-params')) ?? '').split(',').filter(Boolean);
    expect(keys.length, `#/${r} exports its parameter schema`).toBeGreaterThan(0);
    for (const [i, g] of garbage.entries()) {
      const q = keys.map((k) => `${k}=${encodeURIComponent(g)}`).join('&');
      await page.goto(`about:blank`);
      await page.goto(`#/${r}?${q}`);
      await expect(page.locator('main h1')).toBeVisible();
      await expect(page.locator('.error-panel')).toHaveCount(0);
      if (i === 0) await expect(page.locator('.notice').first()).toBeVisible();
      const text = await page.locator('.page').innerText(); // the notices may quote the garbage itself
      expect(text).not.toMatch(/\bNaN\b|\bInfinity\b|undefined/);
    }
  });
}
