// #/projection at the edges of the doubles: an eye a hair off the vertical, eye and gaze 1e-12
// apart, a vertex exactly in the eye's plane.
import { test, expect } from './fixtures.ts';

const canvas = (page: import('@playwright/test').Page) =>
  page.evaluate(() => (document.querySelector('#proj-canvas') as HTMLCanvasElement).toDataURL());

test('eyes 3e-12 and 1e-11 off the vertical draw the same picture, and WebGL agrees with both', async ({ page }) => {
  const pictures: string[] = [];
  for (const x of ['3e-12', '1e-11']) {
    await page.goto(`#/projection?show=cube&eye=${x},0,3`);
    await expect(page.locator('#gl-distance')).toContainText('under half a pixel');
    await expect(page.locator('#alpha-note')).toBeEmpty(); // not on the vertical: α is the assignment's
    pictures.push(await canvas(page));
  }
  expect(pictures[0] === pictures[1], 'the two pictures are the same').toBe(true);
});

test('eye and gaze 1e-12 apart are a view, not "the same point"; H is shown as it is', async ({ page }) => {
  await page.goto('#/projection?eye=0.500000000001,0.25,1&gaze=0.5,0.25,1');
  await expect(page.locator('#H-value')).toHaveText('H = |O − G| = 9.9997788e-13');
  await expect(page.locator('#proj-message')).not.toContainText('same point');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test("a vertex exactly in the eye's plane is named so in the table, not projected to 1e16", async ({ page }) => {
  await page.goto('#/projection?eye=-3,0,4&gaze=-2,5,0&poly=20,-15,-9,-2,5,0,-1,5,0');
  const first = page.locator('#projected tr').filter({ hasText: '20, -15, -9' });
  await expect(first).toContainText("in the eye's plane");
  await expect(page.locator('#projected')).not.toContainText('e+16');
  await expect(page.locator('#gl-distance')).toContainText('over 2 vertices (under half a pixel); 1 not in front of the eye');
});
