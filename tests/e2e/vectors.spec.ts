import { test, expect } from './fixtures.ts';
import { expectTabReachesEveryControl } from './helpers.ts';

test('lab 1 shows the assignment answers, ours agreeing with gl-matrix', async ({ page }) => {
  await page.goto('#/vectors');
  const row = (k: string) => page.locator(`tr[data-key="${k}"]`);
  await expect(row('v1').locator('td.ours')).toHaveText('(1  7  -5)');
  await expect(row('s').locator('td.ours')).toHaveText('32');
  await expect(row('v2').locator('td.ours')).toHaveText('(38  -14  -12)');
  await expect(row('v4').locator('td.ours')).toHaveText('(-38  14  12)');
  for (const k of ['v1', 's', 'v2', 'v3', 'v4', 'M1', 'M2', 'M3']) await expect(row(k).locator('td').last()).toHaveText('✓');
  await expect(page.locator('#solve-result')).toHaveText('[x y z] = [1 2 3]');
  await expect(page.locator('#bary-t')).toHaveText('t1 = 0.2, t2 = 0.3, t3 = 0.5');
});

test('typing a singular system shows the message, and the link keeps the input', async ({ page }) => {
  await page.goto('#/vectors');
  // Make the second equation twice the first, with a different right-hand side: no solution.
  const set = async (id: string, v: string) => {
    await page.locator(`#${id}`).fill(v);
  };
  await set('eq10', '2');
  await set('eq11', '2');
  await set('eq12', '2');
  await set('eq13', '5');
  await expect(page.locator('#solve-result')).toContainText('no solution');
  await set('eq13', '12');
  await expect(page.locator('#solve-result')).toContainText('infinitely many');
  await page.reload();
  await expect(page.locator('#solve-result')).toContainText('infinitely many');
});

test('a bad value in a field is marked and ignored; a bad hash parameter falls back with a notice', async ({ page }) => {
  await page.goto('#/vectors?a=1,2,oops&eq=1,2');
  await expect(page.locator('.notice')).toHaveCount(2);
  await expect(page.locator('tr[data-key="v1"] td.ours')).toHaveText('(1  7  -5)');
  await page.locator('#a0').fill('abc');
  await expect(page.locator('#a0')).toHaveClass(/invalid/);
  await expect(page.locator('tr[data-key="v1"] td.ours')).toHaveText('(1  7  -5)');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('a degenerate triangle says so', async ({ page }) => {
  await page.goto('#/vectors?tri=0,0,0,1,1,1,2,2,2,1,1,1');
  await expect(page.locator('#bary-result')).toContainText('degenerate');
});

test('huge inputs never show NaN or Infinity: links beyond ±1e6 are refused, fields marked, overflowing results say so', async ({
  page,
}) => {
  await page.goto('#/vectors?a=1e308,1e308,1e308');
  await expect(page.locator('.notice').first()).toContainText('a: "1e308,1e308,1e308" has a number beyond ±1e6; using the default');
  await expect(page.locator('tr[data-key="v1"] td.ours')).toHaveText('(1  7  -5)');
  for (const id of ['a0', 'A00', 'eq00', 'triA0']) {
    await page.locator(`#${id}`).fill('-1e308');
    await expect(page.locator(`#${id}`)).toHaveClass(/invalid/);
    await expect(page.locator(`#${id}`)).toHaveAttribute('title', 'must be in [-1e6, 1e6]');
  }
  await expect(page.locator('body')).not.toContainText(/NaN|Infinity|undefined/);
  // within range, a tiny B still overflows A · B⁻¹ (1e6 · 1e306): the cell says so instead of "Infinity"
  await page.goto('about:blank');
  await page.goto('#/vectors?A=1e6,0,0,0,1,0,0,0,1&B=1e-306,0,0,0,1e-306,0,0,0,1e-306');
  await expect(page.locator('tr[data-key="M3"] td.ours')).toContainText('too large');
  await expect(page.locator('tr[data-key="M3"] td').last()).toHaveText('–');
  await expect(page.locator('body')).not.toContainText(/NaN|Infinity|undefined/);
});

test('a decimal comma in a field is a decimal point: "3,5" is 3.5', async ({ page }) => {
  await page.goto('#/vectors');
  await page.locator('#a0').fill('3,5');
  await expect(page.locator('#a0')).not.toHaveClass(/invalid/);
  await expect(page).toHaveURL(/a=3\.5(%2C|,)/);
  await page.locator('#eq03').fill('6,5');
  await expect(page.locator('#solve-result')).not.toHaveText('[x y z] = [1 2 3]');
  await page.locator('#a1').fill('1,2,3');
  await expect(page.locator('#a1')).toHaveClass(/invalid/);
});

// --- keyboard and accessibility
test.describe('keyboard', () => {
  test.use({ viewport: { width: 1280, height: 1400 } });
  test('#/vectors: Tab reaches every control of the page, each with a visible focus', async ({ page }) => {
    await page.goto('#/vectors');
    await page.locator('main h1, h1').first().waitFor();
    await expectTabReachesEveryControl(page, { atLeast: 5, extraTabs: 10 });
  });
});
