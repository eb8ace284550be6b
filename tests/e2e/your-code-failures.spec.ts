// The Your code panel lists each distinct failure of a check (a line apiece, with Show this case),
// and a setPixel loop that never ends stops the check at its first case.
import { expect, test } from '@playwright/test';
import { checkCode } from './your-code-helpers.ts';

const LEFT_THROWS = `function line(x1, y1, x2, y2, setPixel) {
  if (x2 < x1) throw new Error('left-going lines are not done yet');
  for (let x = x1; x <= x2; x++) setPixel(x, y1 + Math.round(((y2 - y1) * (x - x1)) / Math.max(1, x2 - x1)));
}`;

test('a line() that throws on left-going lines shows the thrown error as another failure, shrunk, with Show this case', async ({
  page,
}) => {
  await page.goto('/#/line');
  const verdict = await checkCode(page, LEFT_THROWS);
  expect(verdict).toMatch(/cases passed; \d+ failed/);
  const others = page.getByTestId('yc-others');
  await expect(others).toContainText('Another failure, shrunk the same way');
  const row = others.locator('li').filter({ hasText: 'left-going lines are not done yet' });
  await expect(row).toHaveCount(1);
  await expect(row.locator('code')).toHaveText(/^line\(-?[01], -?[01], -?[01], -?[01], setPixel\)$/);
  await row.getByRole('button', { name: 'Show this case' }).click();
  await expect(page).toHaveURL(/#\/line/);
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 900 });
    await others.scrollIntoViewIfNeeded();
    await page.screenshot({ path: `/tmp/f21/others-${width}.png` });
  }
});

test('a setPixel loop that never ends stops the check at its first case', async ({ page }) => {
  await page.goto('/#/line');
  const verdict = await checkCode(page, 'function line(x1, y1, x2, y2, setPixel) {\n  for (;;) setPixel(x1, y1);\n}');
  expect(verdict).toBe(
    'Too many pixels: line(10, 10, 200, 100, setPixel) called setPixel more than 10000 times, so the check stopped there.',
  );
  await expect(page.getByTestId('yc-problem')).toContainText('called setPixel more than 10000 times');
});
