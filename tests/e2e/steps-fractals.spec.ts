// #/fractals' step-through (lab 8): the escape procedure of 8.3 for one pixel on the kit's
// control set: a click (or Enter on a focused view) traces the pixel, Step / Back / Play walk
// z_0 … z_{k+1} drawn on the panel's overlay with the eps circle, the table lists i, z_i, |z_i| and
// the test against eps, the live region reads each step, and k is the image's k at that pixel.
// The expected k below are the procedure's (pixelCount of src/fractal/escape.ts at those pixels).
// ICG_SHOTS=1 also writes docs/screenshots/fractals-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { hashQuery } from './helpers.ts';

const panel = (page: Page, kind: string) => page.locator(`.fractal-panel[data-kind="${kind}"]`);
const done = async (page: Page) => {
  await expect(panel(page, 'mandelbrot')).toHaveAttribute('data-state', 'done');
  await expect(panel(page, 'julia')).toHaveAttribute('data-state', 'done');
};
const pos = (page: Page) => page.locator('#orbit-step-pos');
const live = (page: Page) => page.locator('#orbit-step-live');
const verdict = (page: Page) => page.locator('#orbit-verdict');
const rows = (page: Page) => page.locator('#orbit-table tbody tr');
/** The overlay canvas over a panel's image (the orbit is drawn there, never into the image). */
const overlay = (page: Page, kind: string) =>
  panel(page, kind)
    .locator('canvas.fb-overlay')
    .evaluate((c) => (c as HTMLCanvasElement).toDataURL());
const image = (page: Page, kind: string) =>
  panel(page, kind)
    .locator('canvas.fractal-canvas')
    .evaluate((c) => (c as HTMLCanvasElement).toDataURL());
/** Clicks pixel (x0, y0) of a view (y0 from the bottom row). */
async function clickPixel(page: Page, kind: string, x0: number, y0: number): Promise<void> {
  const canvas = panel(page, kind).locator('canvas.fractal-canvas');
  await canvas.scrollIntoViewIfNeeded();
  const box = (await canvas.boundingBox())!;
  await page.mouse.click(box.x + x0 + 0.5, box.y + box.height - y0 - 0.5);
}
/** The traced k and the image's k, once the image is done. */
async function ks(page: Page): Promise<[string | null, string | null]> {
  await expect(verdict(page)).toHaveAttribute('data-image-k', /^\d+$/);
  return [await verdict(page).getAttribute('data-k'), await verdict(page).getAttribute('data-image-k')];
}

test('#/fractals: a click traces the pixel; Step and Back walk the orbit, drawn on the overlay, the table and live region follow', async ({
  page,
}) => {
  await page.goto('#/fractals');
  await done(page);
  await expect(pos(page)).toHaveText('the whole orbit');
  await expect(page.locator('#orbit-step-next')).toBeDisabled(); // nothing traced yet
  // hovering rings the pixel a click would trace and says its k in the image
  const bare = await overlay(page, 'mandelbrot');
  const imageBefore = await image(page, 'mandelbrot');
  const box = (await panel(page, 'mandelbrot').locator('canvas.fractal-canvas').boundingBox())!;
  await page.mouse.move(box.x + 134.5, box.y + box.height - 322.5);
  await expect(page.locator('#orbit-hint')).toHaveText(
    'Under the cursor: Mandelbrot pixel (134, 322), k = 10 in the image. Click to trace it.',
  );
  await expect.poll(() => overlay(page, 'mandelbrot')).not.toBe(bare);
  // near the boundary: c = 2/480·134 − 1.5 + i·(2/480·322 − 1), k = 10
  await clickPixel(page, 'mandelbrot', 134, 322);
  await expect(page.locator('#orbit-point')).toContainText(
    'Traced: Mandelbrot pixel (134, 322): c = u0 + i·v0 ≈ −0.94 + 0.34i by formula (1)',
  );
  expect(await ks(page)).toEqual(['10', '10']);
  await expect(verdict(page)).toContainText('Verdict: escaped at k = 10: |z_11| = ');
  await expect(verdict(page)).toContainText('the image has the same k = 10 at this pixel');
  await expect.poll(async () => (await hashQuery(page)).get('orbit')).toBe('m:134,322');
  // the whole orbit (12 points) is listed and drawn; the fractal image itself is untouched
  await expect(rows(page)).toHaveCount(12);
  await expect(page.locator('#orbit-rows')).toHaveText('All 12 points z_0 … z_11. k = 10.');
  await page.mouse.move(10, 10); // off the view: no hover ring
  const whole = await overlay(page, 'mandelbrot');
  expect(whole).not.toBe(bare);
  await done(page);
  expect(await image(page, 'mandelbrot')).not.toBe(''); // (the Julia view re-rendered for the new c)
  await page.locator('#orbit-step-next').click();
  await expect(pos(page)).toHaveText('step 1 of 12');
  await expect(live(page)).toContainText('z_0 = 0 + 0i, |z_0| = 0: the start');
  await expect(rows(page)).toHaveCount(1);
  const first = await overlay(page, 'mandelbrot');
  expect(first).not.toBe(whole);
  await page.locator('#orbit-step-next').click();
  await expect(pos(page)).toHaveText('step 2 of 12');
  await expect(live(page)).toContainText('k = 0: z_1 = −0.941667 + 0.341667i, |z_1| = ');
  await expect(live(page)).toContainText('< eps: go on.');
  await expect(rows(page)).toHaveCount(2);
  await expect(page.locator('#orbit-table tr[aria-current=step] td').first()).toHaveText('1');
  await expect.poll(() => overlay(page, 'mandelbrot')).not.toBe(first);
  await page.locator('#orbit-step-prev').click();
  await expect(pos(page)).toHaveText('step 1 of 12');
  await expect(live(page)).toContainText('z_0 = 0 + 0i');
  // End: the last z, outside the eps circle: escaped, k = 10
  await page.locator('#orbit-step-next').focus();
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('step 12 of 12');
  await expect(live(page)).toContainText('k = 10: z_11 = ');
  await expect(live(page)).toContainText('≥ eps: escaped, k = 10.');
  await expect(page.locator('#orbit-table tr.current td').last()).toHaveText('yes');
  await expect(page.locator('#orbit-note')).toContainText('The eps circle |z| = 100 lies outside the view (it encloses the whole view).');
  await expect(page.locator('#orbit-note')).toContainText('lie outside the view');
  // the image's pixels are not drawn into: the canvas under the overlay is what it was
  await page.goto('#/fractals');
  await done(page);
  expect(await image(page, 'mandelbrot')).toBe(imageBefore);
});

test('#/fractals: the keys, Play pausing at the end, and k as the image has it inside the set and at k = 1', async ({ page }) => {
  // eps = 2: pixel (0, 0), c = −1.5 − i, has |z_1| = 1.80 < 2 and |z_2| = 2.02 ≥ 2: k = 1
  await page.goto('#/fractals?meps=2');
  await done(page);
  await clickPixel(page, 'mandelbrot', 0, 0);
  expect(await ks(page)).toEqual(['1', '1']);
  await expect(rows(page)).toHaveCount(3);
  await page.locator('#orbit-step-next').focus();
  await page.keyboard.press('.');
  await expect(pos(page)).toHaveText('step 1 of 3');
  await page.keyboard.press('ArrowRight');
  await expect(live(page)).toContainText('k = 0: z_1 = −1.5 − 1i, |z_1| = 1.80278 < eps: go on.');
  await page.keyboard.press('.');
  await expect(pos(page)).toHaveText('step 3 of 3');
  await expect(live(page)).toContainText('k = 1: z_2 = −0.25 + 2i, |z_2| = 2.01556 ≥ eps: escaped, k = 1.');
  await page.keyboard.press(',');
  await expect(pos(page)).toHaveText('step 2 of 3');
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page)).toHaveText('step 1 of 3');
  await page.keyboard.press('Escape');
  await expect(pos(page)).toHaveText('the whole orbit');
  await expect(page.locator('#orbit-now')).toHaveText('');
  // inside the set: c = −1.25 (pixel (60, 240)), k = m = 16, 18 points; Space plays to the end and pauses there
  await clickPixel(page, 'mandelbrot', 60, 240);
  expect(await ks(page)).toEqual(['16', '16']);
  await expect(verdict(page)).toContainText('did not escape in m = 16 iterations: k = m');
  await page.locator('#orbit-step-speed').fill('30');
  await page.locator('#orbit-step-next').focus();
  await page.keyboard.press(' ');
  await expect(page.locator('#orbit-step-play')).toHaveAttribute('aria-pressed', 'true');
  await expect(pos(page)).toHaveText('step 18 of 18');
  await expect(page.locator('#orbit-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#orbit-step-play')).toHaveText('Play');
  await expect(live(page)).toContainText('k = m = 16: did not escape in 16 iterations.');
  await page.keyboard.press('Home');
  await expect(pos(page)).toHaveText('step 1 of 18');
  // Space pauses a slow play where it is
  await page.locator('#orbit-step-speed').fill('1');
  await page.locator('#orbit-step-next').focus();
  await page.keyboard.press(' ');
  await expect(page.locator('#orbit-step-play')).toHaveText('Pause');
  await page.keyboard.press(' ');
  await expect(page.locator('#orbit-step-play')).toHaveText('Play');
  expect(await pos(page).textContent()).toMatch(/^step \d+ of 18$/);
  // a few more pixels of the default view (eps = 100): the traced k is always the image's
  await page.goto('#/fractals?meps=100');
  await done(page);
  for (const [x, y, k] of [
    [479, 479, '4'],
    [240, 400, '12'],
    [300, 240, '16'],
  ] as const) {
    await clickPixel(page, 'mandelbrot', x, y);
    await expect(page.locator('#orbit-point')).toContainText(`pixel (${x}, ${y})`);
    await done(page);
    expect(await ks(page)).toEqual([k, k]);
  }
});

test('#/fractals: Julia’s orbit of the pixel’s z_0, by click and by Enter on the centre; a view change ends the trace; the link keeps it', async ({
  page,
}) => {
  await page.goto('#/fractals');
  await done(page);
  const bare = await overlay(page, 'julia');
  // pixel (100, 240): z_0 = 2/400·100 − 1 + i·(2.4/480·240 − 1.2) = −0.5 + 0i, c = 0.32 + 0.043i: k = 10
  await clickPixel(page, 'julia', 100, 240);
  await expect(page.locator('#orbit-point')).toContainText(
    'Traced: Julia pixel (100, 240): z_0 = u0 + i·v0 = −0.5 + 0i by formula (1), c = 0.32 + 0.043i',
  );
  expect(await ks(page)).toEqual(['10', '10']);
  await expect(page.locator('#c-re')).toHaveValue('0.32'); // a click on Julia does not pick c
  await expect.poll(() => overlay(page, 'julia')).not.toBe(bare);
  await page.locator('#orbit-step-next').click();
  await expect(live(page)).toContainText('z_0 = −0.5 + 0i, |z_0| = 0.5: the start (z_0 = the pixel’s point).');
  await page.locator('#orbit-step-next').click();
  await expect(live(page)).toContainText('k = 0: z_1 = 0.57 + 0.043i');
  // the link holds the traced pixel and the step: reloading it traces it again, at the same step
  await expect.poll(async () => (await hashQuery(page)).get('orbit')).toBe('j:100,240');
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('1');
  await page.reload();
  await done(page);
  await expect(page.locator('#orbit-point')).toContainText('Traced: Julia pixel (100, 240)');
  await expect(pos(page)).toHaveText('step 2 of 12');
  await expect(live(page)).toContainText('k = 0: z_1 = 0.57 + 0.043i');
  await page.locator('#orbit-step-all').click();
  await expect(pos(page)).toHaveText('the whole orbit');
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('-1');
  // keyboard: Tab to the Julia view and Enter traces its centre (200, 240): z_0 = 0, inside, k = 16
  await panel(page, 'julia').locator('canvas.fractal-canvas').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#orbit-point')).toContainText('Traced: Julia pixel (200, 240)');
  expect(await ks(page)).toEqual(['16', '16']);
  // a zoom of the traced view: its pixel is another point now, the trace ends
  await page.keyboard.press('+');
  await expect(page.locator('#orbit-point')).toHaveText('No pixel traced yet.');
  await expect(page.locator('#orbit-step-next')).toBeDisabled();
  await expect.poll(async () => (await hashQuery(page)).get('orbit') ?? '').toBe('');
  // a bad orbit= in a link is ignored
  await page.goto('#/fractals?orbit=x:1,2');
  await done(page);
  await expect(page.locator('#orbit-point')).toHaveText('No pixel traced yet.');
});

test('#/fractals: a link’s orbit= traces its pixel; on a wider view the eps circle crosses it and the escape is drawn', async ({
  page,
}) => {
  // c = −0.458333 + 0.641667i near the top of the set, eps = 2: k = 10
  await page.goto('#/fractals?mu=-2.5,1.5&mv=-2,2&meps=2&orbit=m:245,317');
  await done(page);
  await expect(page.locator('#orbit-point')).toContainText('Traced: Mandelbrot pixel (245, 317)');
  expect(await ks(page)).toEqual(['10', '10']);
  await expect(page.locator('#orbit-note')).toContainText('The dashed circle is |z| = eps = 2.');
  const whole = await overlay(page, 'mandelbrot');
  await page.locator('#orbit-step-next').focus();
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('step 12 of 12');
  await expect(page.locator('#orbit-now')).toHaveAttribute('data-outside', 'true');
  await expect.poll(() => overlay(page, 'mandelbrot')).not.toBe(whole);
  if (process.env.ICG_SHOTS) {
    // the two views and the step-through panel under them, in one window (the overlay covers the window)
    await page.setViewportSize({ width: 1280, height: 1700 });
    await page.evaluate(() => window.scrollTo(0, 0));
    const clip = await page.evaluate(() => {
      const a = document.querySelector('.fractal-row')!.getBoundingClientRect();
      const b = document.querySelector('#fractal-orbit')!.getBoundingClientRect();
      return { x: 0, y: a.top + scrollY - 8, width: Math.max(a.right, b.right) + 16, height: b.bottom - a.top + 16 };
    });
    await page.screenshot({ path: 'docs/screenshots/fractals-steps.png', fullPage: true, clip });
  }
});

test('#/fractals: past float64 the orbit is the exact one of the pixel’s exact point', async ({ page }) => {
  // width 1e-30 about i: pixel (40, 120) is c = −2.5e-31 + (1 + 2.5e-31)i (fractals-deep.spec.ts)
  await page.goto('#/fractals?mre=0&mim=1&mw=1e-30&mm=300&meps=2&msize=160x160&jm=40&jsize=100x100&orbit=m:40,120');
  await expect(panel(page, 'mandelbrot')).toHaveAttribute('data-state', 'done', { timeout: 60_000 });
  await expect(page.locator('#orbit-point')).toContainText(
    'Traced: Mandelbrot pixel (40, 120): c = -2.5e-31 + 1.00000000000000000000000000000025i (exact, past float64)',
  );
  await expect(page.locator('#orbit-note')).toContainText('computed exactly (BigInt fixed point)');
  expect(await ks(page)).toEqual(['81', '81']); // the image's perturbation agrees with the exact orbit here
  await page.locator('#orbit-step-next').click();
  await page.locator('#orbit-step-next').click();
  await expect(live(page)).toContainText('k = 0: z_1 = −2.5e-31 + 1i');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('#/fractals: the link keeps the orbit’s step (ostep, 0 = z_0): it reopens there, past the orbit it clamps, a bad one is named', async ({
  page,
}) => {
  // Mandelbrot pixel (134, 322): k = 10, 12 points
  await page.goto('#/fractals?orbit=m:134,322&ostep=3');
  await done(page);
  await expect(pos(page)).toHaveText('step 4 of 12');
  await expect(live(page)).toContainText('k = 2: z_3 = ');
  await expect(rows(page)).toHaveCount(4);
  await page.locator('#orbit-step-next').click();
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('4');
  // Back / Forward between steps of the same orbit move the walk
  await page.evaluate(() => (location.hash = location.hash.replace(/ostep=\d+/, 'ostep=0')));
  await expect(pos(page)).toHaveText('step 1 of 12');
  // an old link (no ostep) opens the whole orbit; a step past the orbit's end clamps to its last z
  await page.goto('#/fractals?orbit=m:134,322');
  await done(page);
  await expect(page.locator('#orbit-point')).toContainText('Traced: Mandelbrot pixel (134, 322)');
  await expect(pos(page)).toHaveText('the whole orbit');
  await page.goto('#/fractals?orbit=m:134,322&ostep=500');
  await done(page);
  await expect(pos(page)).toHaveText('step 12 of 12');
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('11');
  await expect(page.locator('.notice', { hasText: 'bad parameter' })).toHaveCount(0);
  // a new pixel starts at the whole orbit
  await clickPixel(page, 'mandelbrot', 60, 240);
  await expect(pos(page)).toHaveText('the whole orbit');
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('-1');
  // a step without a traced pixel is dropped; a bad one is named and ignored
  await page.goto('#/fractals?ostep=3');
  await done(page);
  await expect(pos(page)).toHaveText('the whole orbit');
  await expect.poll(async () => (await hashQuery(page)).get('ostep')).toBe('-1');
  await page.goto('#/fractals?orbit=m:134,322&ostep=two');
  await expect(page.locator('.notice', { hasText: 'ostep: "two" is not a number; using the default' })).toBeVisible();
  await done(page);
  await expect(pos(page)).toHaveText('the whole orbit');
});
