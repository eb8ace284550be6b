// The step-through control set (src/app/step-through.ts) on #/line and #/polygon: Step, Back,
// Play (pausing at the last step), the keys, the live region, #/line's table of the steps so far.
// ICG_SHOTS=1 also writes docs/screenshots/line-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { hashQuery, stepPos, stepLive, expectBadStepLinks } from './helpers.ts';

// 7 pixels: (10,10) (11,11) (12,11) (13,12) (14,12) (15,13) (16,13); d = 0, −6, 0, −6, …
const SHORT = '#/line?x1=10&y1=10&x2=16&y2=13&zoom=8';
const pos = stepPos,
  live = stepLive;
const rows = (page: Page) => page.locator('#line-step-table tbody tr');

test('#/line: Step and Back walk the pixels; the live region reads each step and the table grows', async ({ page }) => {
  await page.goto(SHORT);
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await expect(page.locator('#line-step-prev')).toBeEnabled();
  const said: string[] = [];
  await page.locator('#line-step-next').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 1 of 7');
  await expect(live(page, 'line-step')).toContainText('Pixel 1 of 7: (10, 10).');
  await expect(live(page, 'line-step')).toContainText('y steps');
  await expect(live(page, 'line-step')).toContainText('(11, 10) at d1 = 0.5 and (11, 11) at d2 = 0.5; next (11, 11)');
  said.push((await live(page, 'line-step').textContent())!);
  await expect(rows(page)).toHaveCount(1);
  await page.locator('#line-step-next').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 2 of 7');
  await expect(live(page, 'line-step')).toContainText('Pixel 2 of 7: (11, 11).');
  await expect(live(page, 'line-step')).toContainText('y stays');
  said.push((await live(page, 'line-step').textContent())!);
  await expect(rows(page)).toHaveCount(2);
  await expect(page.locator('#line-step-table tr.current')).toContainText('(11, 11)');
  await expect(page.locator('#line-step-table tr[aria-current=step] td').nth(3)).toHaveText('no');
  await page.locator('#line-step-next').click();
  await expect(rows(page)).toHaveCount(3);
  said.push((await live(page, 'line-step').textContent())!);
  expect(new Set(said).size).toBe(3); // a new sentence every step
  await page.locator('#line-step-prev').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 2 of 7');
  await expect(rows(page)).toHaveCount(2);
  await expect(page.locator('#line-step-now')).toContainText('Pixel 2 of 7: (11, 11).');
  // the whole line again; a changed end point leaves the walk too
  await page.locator('#line-step-all').click();
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await expect(page.locator('#line-step-table')).toBeHidden();
  await page.locator('#line-step-next').click();
  await page.locator('#line-x2').fill('20');
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await page.locator('#line-step-next').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 1 of 11');
});

test('#/line: the link keeps the walk’s pixel (step, 0 = V1): it reopens there, Step and Back update it, beyond the line it clamps', async ({
  page,
}) => {
  await page.goto(`${SHORT}&step=3`);
  await expect(pos(page, 'line-step')).toHaveText('pixel 4 of 7');
  await expect(page.locator('#line-step-now')).toContainText('Pixel 4 of 7: (13, 12).');
  await expect(rows(page)).toHaveCount(4);
  await page.locator('#line-step-next').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 5 of 7');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('4');
  await page.locator('#line-step-prev').click();
  await page.locator('#line-step-prev').click();
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('2');
  // the link reproduces the walk: a reload opens it at the same pixel
  await page.reload();
  await expect(pos(page, 'line-step')).toHaveText('pixel 3 of 7');
  await expect(live(page, 'line-step')).toContainText('Pixel 3 of 7: (12, 11).');
  // Play to the end: the link follows to the last pixel
  await page.locator('#line-step-speed').fill('30');
  await page.locator('#line-step-play').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 7 of 7');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('6');
  // leaving the walk, or a new end point, writes -1: not walking
  await page.locator('#line-step-all').click();
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('-1');
  await page.locator('#line-step-next').click();
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('0');
  await page.locator('#line-x2').fill('20');
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('-1');
  // a step past this line's last pixel (it depends on the end points) clamps to it
  await page.goto('#/line?x1=10&y1=10&x2=16&y2=13&step=300');
  await expect(pos(page, 'line-step')).toHaveText('pixel 7 of 7');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('6');
  await expect(page.locator('.notice', { hasText: 'bad parameter' })).toHaveCount(0);
  // a link pasted over the page (Back / Forward alike) moves the walk
  await page.evaluate(() => (location.hash = '#/line?x1=10&y1=10&x2=16&y2=13&step=1'));
  await expect(pos(page, 'line-step')).toHaveText('pixel 2 of 7');
  await page.evaluate(() => (location.hash = '#/line?x1=10&y1=10&x2=16&y2=13'));
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
});

test('#/line: a bad step in the link is named in a notice and ignored (the whole line)', async ({ page }) => {
  await expectBadStepLinks(
    page,
    (bad) => `${SHORT}&step=${bad}`,
    [
      ['abc', 'step: "abc" is not a number; using the default'],
      ['400', 'step: 400 is above 399; using the default'],
      ['2.5', 'step: 2.5 is not a whole number; using the default'],
    ],
    async () => {
      await expect(pos(page, 'line-step')).toHaveText('the whole line');
      await expect(page.locator('#line-canvas')).toBeVisible();
    },
  );
});

test('#/line: the keys of the step-through (→ ← . , Home End Escape, Space)', async ({ page }) => {
  await page.goto(SHORT);
  await page.locator('#line-step-next').focus();
  await page.keyboard.press('ArrowRight');
  await expect(pos(page, 'line-step')).toHaveText('pixel 1 of 7');
  await page.keyboard.press('.');
  await page.keyboard.press('.');
  await expect(pos(page, 'line-step')).toHaveText('pixel 3 of 7');
  await page.keyboard.press(',');
  await expect(pos(page, 'line-step')).toHaveText('pixel 2 of 7');
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page, 'line-step')).toHaveText('pixel 1 of 7');
  await page.keyboard.press('End');
  await expect(pos(page, 'line-step')).toHaveText('pixel 7 of 7');
  await expect(live(page, 'line-step')).toContainText('Pixel 7 of 7: (16, 13), the last one.');
  await expect(rows(page)).toHaveCount(7);
  await page.keyboard.press('Home');
  await expect(pos(page, 'line-step')).toHaveText('pixel 1 of 7');
  await page.keyboard.press('Escape');
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  // Space plays and pauses, once per press (a long line at 1 step per second: it is still playing)
  await page.goto('#/line?x1=10&y1=10&x2=200&y2=100');
  await page.locator('#line-step-speed').fill('1');
  await page.locator('#line-step-prev').focus();
  await page.keyboard.press(' ');
  await expect(page.locator('#line-step-play')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#line-step-play')).toHaveText('Pause');
  await page.keyboard.press(' ');
  await expect(page.locator('#line-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#line-step-play')).toHaveText('Play');
  const at = (await pos(page, 'line-step').textContent())!;
  expect(at).toMatch(/^pixel \d+ of 191$/);
  await page.keyboard.press(' '); // leaving the page while it plays stops it (no error after)
  await page.goto('#/polygon');
  await expect(page.locator('#poly-step-play')).toBeVisible();
});

/** Waits `n` animation frames (Play steps on frames: at 30 steps per second a step comes every second frame). */
const frames = (page: Page, n: number) =>
  page.evaluate(
    (n) =>
      new Promise<void>((done) =>
        (function f(k: number) {
          if (k <= 0) done();
          else requestAnimationFrame(() => f(k - 1));
        })(n),
      ),
    n,
  );

test('#/line: Escape, or the “whole line” button, during Play stops Play: the walk does not start again at pixel 1', async ({ page }) => {
  await page.goto('#/line?x1=10&y1=10&x2=200&y2=100'); // 191 pixels
  await page.locator('#line-step-speed').fill('30');
  for (const leave of ['Escape', 'button']) {
    await page.locator('#line-step-play').click();
    await expect(pos(page, 'line-step')).toHaveText(/^pixel \d+ of 191$/);
    if (leave === 'Escape') {
      await page.locator('#line-step-next').focus();
      await page.keyboard.press('Escape');
    } else await page.locator('#line-step-all').click();
    await expect(page.locator('#line-step-play')).toHaveAttribute('aria-pressed', 'false');
    await expect(page.locator('#line-step-play')).toHaveText('Play');
    await frames(page, 20); // ten steps' time at 30 per second: still the whole line
    await expect(pos(page, 'line-step')).toHaveText('the whole line');
    await expect(page.locator('#line-step-table')).toBeHidden();
    await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('-1');
  }
});

test('#/line: Play walks to the last pixel and pauses there; the float procedure shows its D', async ({ page }) => {
  await page.goto(SHORT);
  await page.locator('#line-step-speed').fill('30');
  await page.locator('#line-step-play').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 7 of 7');
  await expect(page.locator('#line-step-play')).toHaveText('Play');
  await expect(page.locator('#line-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(rows(page)).toHaveCount(7);
  await expect(page.locator('#line-step-next')).toHaveAttribute('aria-disabled', 'true');
  // Play at the end starts again from the first pixel
  await page.locator('#line-step-play').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 7 of 7');
  await page.locator('#line-algo').selectOption('float');
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await page.locator('#line-step-next').click();
  await expect(page.locator('#line-step-table thead')).toContainText('D before');
  await expect(page.locator('#line-step-now')).toContainText('Pixel 1 of 7: (10, 10). D = 0, not > 0: y stays');
  await page.locator('#line-step-next').click();
  // D = m − ½ = 0 does not step where the integer tie rule does: the float procedure's own choice
  await expect(page.locator('#line-step-now')).toContainText('Pixel 2 of 7: (11, 10). D = 0.5 > 0, y steps; D after = 0.');
});

test('#/line: the current pixel, its candidates and d1, d2 on the zoomed canvas', async ({ page }) => {
  await page.goto('#/line?x1=10&y1=10&x2=40&y2=22&zoom=16&grid=1');
  for (let i = 0; i < 6; i++) await page.locator('#line-step-next').click();
  await expect(pos(page, 'line-step')).toHaveText('pixel 6 of 31');
  await expect(page.locator('#line-step-now')).toContainText('Pixel 6 of 31: (15, 12).');
  if (process.env.ICG_SHOTS) await page.screenshot({ path: 'docs/screenshots/line-steps.png' });
  // around pixel (15, 12) and its candidates (16, 12), (16, 13): the marks are there while stepping, gone without
  const r = (await page.locator('#line-canvas').boundingBox())!;
  const clip = { x: r.x + 13 * 16, y: r.y + (250 - 15) * 16, width: 96, height: 64 };
  expect(clip.y).toBeGreaterThan(0); // the step brought the pixel on screen, below the panel
  const marked = await page.screenshot({ clip });
  await page.locator('#line-step-all').click();
  await expect(pos(page, 'line-step')).toHaveText('the whole line');
  await expect.poll(async () => Buffer.compare(await page.screenshot({ clip }), marked)).not.toBe(0);
});

test('#/polygon: the same controls walk the scanlines, with each edge’s intersection as L or D', async ({ page }) => {
  await page.goto('#/polygon?pts=10,10,10,20,20,10'); // scanlines y = 10 … 19
  await expect(page.locator('#poly-step-play')).toBeVisible();
  await expect(page.locator('#poly-step-speed')).toBeVisible();
  await page.locator('#poly-step-next').click();
  await expect(pos(page, 'poly-step')).toHaveText('scanline 1 of 10');
  await expect(page.locator('#poly-step')).toContainText('y = 10:');
  await expect(live(page, 'poly-step')).toContainText('y = 10:');
  await expect(page.locator('#poly-step-edges li')).toHaveCount(3);
  await expect(page.locator('#poly-step-edges')).toContainText('left edge → L (step 13), the largest: L');
  await expect(page.locator('#poly-step-edges')).toContainText('right edge → D (step 14), the smallest: D');
  await expect(page.locator('#poly-step-edges')).toContainText('horizontal, skipped (step 11)');
  await page.locator('#poly-step-next').click();
  await expect(live(page, 'poly-step')).toContainText('y = 11:');
  await page.locator('#poly-step-prev').click();
  await expect(pos(page, 'poly-step')).toHaveText('scanline 1 of 10');
  // the keys
  await page.locator('#poly-step-next').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('.');
  await expect(pos(page, 'poly-step')).toHaveText('scanline 3 of 10');
  await page.keyboard.press(',');
  await expect(page.locator('#poly-step')).toContainText('y = 11:');
  await page.keyboard.press('End');
  await expect(page.locator('#poly-step')).toContainText('y = 19:');
  await page.keyboard.press('Home');
  await expect(pos(page, 'poly-step')).toHaveText('scanline 1 of 10');
  await page.keyboard.press('Escape');
  await expect(page.locator('#poly-step')).toContainText('all scanlines filled');
  await expect(page.locator('#poly-step-edges')).toBeHidden();
  // Play to the last scanline, where it pauses
  await page.locator('#poly-step-speed').fill('30');
  await page.locator('#poly-step-next').focus();
  await page.keyboard.press(' ');
  await expect(pos(page, 'poly-step')).toHaveText('scanline 10 of 10');
  await expect(page.locator('#poly-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page).toHaveURL(/step=19/);
  // the canvas keys of the walk still move the same walk
  await page.locator('#poly-canvas').focus();
  await page.keyboard.press('[');
  await expect(pos(page, 'poly-step')).toHaveText('scanline 9 of 10');
});
