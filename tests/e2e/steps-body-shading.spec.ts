// The step-throughs of #/body (4.12 plane by plane for a convex body, the parity ray's crossings
// otherwise) and #/shading (a frame's stages: rear faces, triangles in order, the z-buffer) on the
// kit's control set: Step, Back, Play (pausing at the last step), the keys, the live region.
// ICG_SHOTS=1 also writes docs/screenshots/body-steps.png and shading-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';

const pos = (page: Page, id: string) => page.locator(`#${id}-pos`);
const live = (page: Page, id: string) => page.locator(`#${id}-live`);
/** Our image's pixels (the canvas, without the overlay and whatever the page's scroll covers). */
const pixels = (page: Page) => page.locator('#shading-ours').evaluate((c) => (c as HTMLCanvasElement).toDataURL());

test('#/body, convex cube: Step and Back walk the 12 planes, VR_i at V coloured, the row highlighted', async ({ page }) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('12 faces');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await expect(page.locator('#body-step-now')).toBeHidden();
  await expect(page.locator('#planes tr.current')).toHaveCount(0);
  await page.locator('#body-step-next').click();
  await expect(pos(page, 'body-step')).toHaveText('step 1 of 12');
  await expect(live(page, 'body-step')).toHaveText('Plane 1 of 12 (face 1 3 2): VR_1 = -0.5 < 0, V is below this plane.');
  await expect(page.locator('#body-step-now')).toHaveAttribute('data-sign', '-1');
  await expect(page.locator('#planes tr[aria-current=step]')).toContainText('1 3 2');
  const first = await live(page, 'body-step').textContent();
  await page.locator('#body-step-next').click();
  await expect(pos(page, 'body-step')).toHaveText('step 2 of 12');
  await expect(live(page, 'body-step')).not.toHaveText(first!);
  await expect(page.locator('#planes tr.current td').first()).toHaveText('2');
  await page.locator('#body-step-prev').click();
  await expect(page.locator('#planes tr.current td').first()).toHaveText('1');
  // V outside: a positive VR_i, red; the last plane says the verdict
  await page.locator('#vx').fill('2');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await page.locator('#body-step-next').focus();
  await page.keyboard.press('End');
  await expect(pos(page, 'body-step')).toHaveText('step 12 of 12');
  await expect(live(page, 'body-step')).toContainText('the last plane: some VR_i > 0: V is OUTSIDE (4.13)');
  await expect(page.locator('#planes-page')).toContainText('faces 1–12');
  let positive = 0;
  for (let i = 0; i < 12; i++) {
    await page.keyboard.press(i === 0 ? 'Home' : 'ArrowRight');
    await expect(pos(page, 'body-step')).toHaveText(`step ${i + 1} of 12`);
    if ((await page.locator('#body-step-now').getAttribute('data-sign')) === '1') positive++;
  }
  expect(positive).toBe(2); // x = 2 is above the two triangles of the face x = 1
  await page.keyboard.press('Escape');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await expect(page.locator('#planes tr.current')).toHaveCount(0);
});

test('#/body, torus: the parity ray and its crossings, counted; Play pauses at the last one', async ({ page }) => {
  await page.goto('#/body?body=torus&test=1,0,0');
  await expect(page.locator('#body-status')).toContainText('1024 faces');
  await expect(page.locator('#body-step-now')).toBeHidden();
  const canvas = page.locator('#body-canvas');
  const before = await canvas.screenshot();
  await page.locator('#body-step-next').click();
  await expect(pos(page, 'body-step')).toHaveText(/^step 1 of \d+$/);
  await expect(live(page, 'body-step')).toContainText('The ray from V along d = (');
  await expect(live(page, 'body-step')).toContainText('crossings counted: 0');
  const n = Number((await pos(page, 'body-step').textContent())!.match(/of (\d+)/)![1]) - 1;
  expect(n % 2).toBe(1); // V = (1, 0, 0) is in the tube: an odd count
  // the ray is drawn over the body (on the overlay, over the same pixels)
  await expect.poll(async () => Buffer.compare(await page.locator('.body-page .fb-stack').screenshot(), before)).not.toBe(0);
  await page.keyboard.press('ArrowRight'); // the focus is still on Step
  await expect(live(page, 'body-step')).toContainText(`Crossing 1 of ${n}: face `);
  await expect(live(page, 'body-step')).toContainText('count 1 (odd)');
  await page.locator('#body-step-speed').fill('30');
  await page.locator('#body-step-play').click();
  await expect(pos(page, 'body-step')).toHaveText(`step ${n + 1} of ${n + 1}`);
  await expect(page.locator('#body-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(live(page, 'body-step')).toContainText(`${n} crossing${n > 1 ? 's' : ''}, odd, so V is INSIDE the body.`);
  // below the ring, beside the hole: the ray passes through the tube, two crossings, even, outside
  for (const [id, x] of [
    ['vx', '-1.46'],
    ['vy', '-0.49'],
    ['vz', '-0.44'],
  ])
    await page.locator(`#${id}`).fill(x);
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', 'outside');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await page.locator('#body-step-next').focus();
  await page.keyboard.press('.');
  await expect(pos(page, 'body-step')).toHaveText('step 1 of 3');
  await page.keyboard.press('.');
  await expect(live(page, 'body-step')).toContainText('Crossing 1 of 2');
  await page.keyboard.press('.');
  await expect(live(page, 'body-step')).toContainText('count 2 (even). That is all: 2 crossings, even, so V is OUTSIDE the body.');
  await page.keyboard.press(',');
  await expect(live(page, 'body-step')).toContainText('count 1 (odd)');
  await page.keyboard.press('.');
  if (process.env.ICG_SHOTS) await page.screenshot({ path: 'docs/screenshots/body-steps.png' });
  // Space plays and pauses
  await page.locator('#body-step-speed').fill('1');
  await page.locator('#body-step-prev').focus();
  await page.keyboard.press(' ');
  await expect(page.locator('#body-step-play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  await expect(page.locator('#body-step-play')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('Escape');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
});

test('#/shading: the rear faces first, then the triangles in order with the z-buffer, the face under the pointer', async ({ page }) => {
  await page.goto('#/shading?body=icosphere&gl=0');
  await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
  await expect(page.locator('#shading-depth-figure')).toBeHidden();
  const whole = await pixels(page);
  await page.locator('#shading-step-next').click();
  await expect(pos(page, 'shading-step')).toHaveText(/^stage 1 of \d+$/);
  const n = Number((await pos(page, 'shading-step').textContent())!.match(/of (\d+)/)![1]);
  expect(n).toBeLessThanOrEqual(200);
  await expect(live(page, 'shading-step')).toContainText(/Stage 1: \d+ of \d+ faces are rear faces by the angle test \(red\)/);
  expect(await pixels(page)).not.toBe(whole);
  await page.keyboard.press('ArrowRight');
  await expect(live(page, 'shading-step')).toContainText(/^Stage 2: triangles 1–\d+ of \d+ drawn/);
  await expect(page.locator('#shading-depth-figure')).toBeVisible();
  await expect(page.locator('#shading-step-face')).toContainText('the last triangle drawn: face ');
  await expect(page.locator('#shading-step-face')).toContainText('(7.1) cos α = ');
  await expect(page.locator('#shading-step-face')).toContainText('(7.7) I = I_a k_a + I_i k_d (L·N)');
  const first = (await live(page, 'shading-step').textContent())!;
  await page.keyboard.press('.');
  await expect(live(page, 'shading-step')).not.toHaveText(first);
  await page.keyboard.press(',');
  await expect(live(page, 'shading-step')).toHaveText(first);
  await page.keyboard.press('End');
  await expect(pos(page, 'shading-step')).toHaveText(`stage ${n} of ${n}`);
  await expect(live(page, 'shading-step')).toContainText(': the whole frame.');
  expect(await pixels(page)).toBe(whole); // the last stage is the frame itself
  // half-way: hover the middle of the image, a face drawn there
  for (let i = 0; i < Math.floor(n / 2); i++) await page.keyboard.press('ArrowLeft');
  const box = (await page.locator('#shading-ours').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator('#shading-step-face')).toContainText('under the pointer: face ');
  await expect(page.locator('#shading-step-face')).toContainText('→ front;');
  if (process.env.ICG_SHOTS) {
    await page.evaluate(() => window.scrollTo(0, 0)); // the sticky header at the top of the full page
    await page.screenshot({ path: 'docs/screenshots/shading-steps.png', fullPage: true });
  }
  await page.mouse.move(box.x + box.width + 300, box.y - 20); // off the image (a hover there shows more)
  await page.locator('#shading-step-next').focus();
  await page.keyboard.press('Escape');
  await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
  await expect(page.locator('#shading-depth-figure')).toBeHidden();
  await expect.poll(() => pixels(page)).toBe(whole);
  // Play pauses at the last stage; Space plays and pauses
  await page.locator('#shading-step-speed').fill('30');
  await page.locator('#shading-step-play').click();
  await expect(pos(page, 'shading-step')).toHaveText(`stage ${n} of ${n}`, { timeout: 30_000 });
  await expect(page.locator('#shading-step-play')).toHaveAttribute('aria-pressed', 'false');
  await page.locator('#shading-step-speed').fill('1');
  await page.locator('#shading-step-prev').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press(' ');
  await expect(page.locator('#shading-step-play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  await expect(page.locator('#shading-step-play')).toHaveAttribute('aria-pressed', 'false');
  // a changed eye leaves the walk
  await page.keyboard.press('.');
  await page.locator('#shading-eye-x').fill('2.5');
  await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
});
