// The step-throughs of #/projection (T1 … T5 applied one at a time, then P) and #/bezier (de
// Casteljau's construction at t, the weight functions' plot): Step, Back, Play (pausing at the
// last step), the keys, the live region and each page's own display.
// ICG_SHOTS=1 also writes docs/screenshots/projection-steps.png and bezier-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { hashQuery, stepPos, stepLive, expectBadStepLinks } from './helpers.ts';

const pos = stepPos,
  live = stepLive;
const shot = (page: Page) => page.locator('#proj-canvas').screenshot();
const current = (page: Page) => page.locator('#proj-step-mats .proj-step-mat.current');

test('#/projection: Step and Back apply T1 … T5 and P one at a time, the matrix highlighted, the view moving', async ({ page }) => {
  await page.goto('#/projection');
  await expect(pos(page, 'proj-step')).toHaveText('not stepping');
  await expect(page.locator('#proj-step-mats')).toBeHidden();
  const idle = await shot(page);
  await page.locator('#proj-step-next').click();
  await expect(pos(page, 'proj-step')).toHaveText('step 1 of 7');
  await expect(live(page, 'proj-step')).toContainText('Step 1 of 7, world');
  await expect(page.locator('#proj-step-mats')).toBeVisible();
  await expect(current(page)).toHaveCount(0);
  await expect(page.locator('#proj-canvas')).toHaveAttribute('data-step', '0');
  const said = [(await live(page, 'proj-step').textContent())!];
  const pictures = [await shot(page)];
  expect(pictures[0].equals(idle)).toBe(false); // the walk's observer, not the eye's picture
  for (const [k, name] of ['T1', 'T2', 'T3', 'T4', 'T5', 'P'].entries()) {
    await page.locator('#proj-step-next').click();
    await expect(pos(page, 'proj-step')).toHaveText(`step ${k + 2} of 7`);
    await expect(live(page, 'proj-step')).toContainText(`Step ${k + 2} of 7, ${name}`);
    await expect(current(page)).toHaveAttribute('data-name', name);
    await expect(page.locator('#proj-step-mats [aria-current=step]')).toHaveAttribute('data-name', name);
    await expect(page.locator('#proj-step-mats .proj-step-mat.applied')).toHaveCount(k);
    said.push((await live(page, 'proj-step').textContent())!);
    // the animation ends on the step's own picture; wait until two shots agree and it differs from the last step's
    await expect.poll(async () => (await shot(page)).equals(await shot(page)) && !(await shot(page)).equals(pictures[k])).toBe(true);
    pictures.push(await shot(page));
  }
  expect(new Set(said).size).toBe(7);
  await expect(live(page, 'proj-step')).toContainText('G at (0, 0, 3.317)'); // at P, G is on the plane z = H
  await page.locator('#proj-step-prev').click();
  await expect(pos(page, 'proj-step')).toHaveText('step 6 of 7');
  await expect(current(page)).toHaveAttribute('data-name', 'T5');
  await expect(live(page, 'proj-step')).toContainText('G at (0, 0, 3.317)'); // in eye coordinates
  await page.locator('#proj-step-all').click();
  await expect(pos(page, 'proj-step')).toHaveText('not stepping');
  await expect(page.locator('#proj-step-mats')).toBeHidden();
  await expect.poll(async () => (await shot(page)).equals(idle)).toBe(true); // the eye's picture again
});

test('#/projection: the keys and Play (pausing at P)', async ({ page }) => {
  await page.goto('#/projection?show=cube');
  await page.locator('#proj-step-next').focus();
  await page.keyboard.press('ArrowRight');
  await expect(pos(page, 'proj-step')).toHaveText('step 1 of 7');
  await page.keyboard.press('.');
  await page.keyboard.press('.');
  await expect(pos(page, 'proj-step')).toHaveText('step 3 of 7');
  await expect(current(page)).toHaveAttribute('data-name', 'T2');
  await page.keyboard.press(',');
  await expect(pos(page, 'proj-step')).toHaveText('step 2 of 7');
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page, 'proj-step')).toHaveText('step 1 of 7');
  await page.keyboard.press('End');
  await expect(pos(page, 'proj-step')).toHaveText('step 7 of 7');
  await expect(live(page, 'proj-step')).toContainText('Step 7 of 7, P');
  await page.keyboard.press('Home');
  await expect(pos(page, 'proj-step')).toHaveText('step 1 of 7');
  await page.keyboard.press('Escape');
  await expect(pos(page, 'proj-step')).toHaveText('not stepping');
  // Space plays from T5 (one step a second); Play runs to P and pauses there
  await page.locator('#proj-step-speed').fill('1');
  await page.locator('#proj-step-prev').focus();
  await page.keyboard.press('End');
  await page.keyboard.press(',');
  await expect(pos(page, 'proj-step')).toHaveText('step 6 of 7');
  await page.keyboard.press(' ');
  await expect(page.locator('#proj-step-play')).toHaveAttribute('aria-pressed', 'true');
  await expect(pos(page, 'proj-step')).toHaveText('step 7 of 7');
  await expect(page.locator('#proj-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#proj-step-play')).toHaveText('Play');
  // the eye moves while walking: the walk stays at its step with the new matrices
  await page.locator('#proj-step-prev').click();
  const before = (await page.locator('#proj-step-mats [data-name=T2] td').first().textContent())!;
  await page.locator('#eyex').fill('2');
  await page.locator('#eyex').press('Enter');
  await expect(pos(page, 'proj-step')).toHaveText('step 6 of 7');
  await expect(page.locator('#proj-step-mats [data-name=T2] td').first()).not.toHaveText(before);
  if (process.env.ICG_SHOTS) {
    await page.locator('#eyex').fill('1');
    await page.locator('#eyex').press('Enter');
    await page.locator('#proj-step-next').click(); // P: the plane z = H and the rays
    await page.waitForTimeout(400); // the animation's end (only for the picture)
    await page.locator('.proj-page .views').screenshot({ path: 'docs/screenshots/projection-steps.png' });
  }
});

test('#/projection: the link keeps the step (0 the world, 1 … 5 after T1 … T5, 6 P): it reopens there, Step and Back update it', async ({
  page,
}) => {
  await page.goto('#/projection?step=3');
  await expect(pos(page, 'proj-step')).toHaveText('step 4 of 7');
  await expect(current(page)).toHaveAttribute('data-name', 'T3');
  await expect(page.locator('#proj-canvas')).toHaveAttribute('data-step', '3');
  await expect(page.locator('#proj-step-mats')).toBeVisible();
  await expect(live(page, 'proj-step')).toContainText('Step 4 of 7, T3: T3 (5.4), the rotation about y');
  await page.locator('#proj-step-next').click();
  await expect(current(page)).toHaveAttribute('data-name', 'T4');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('4');
  await page.locator('#proj-step-prev').click();
  await page.locator('#proj-step-prev').click();
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('2');
  await page.reload();
  await expect(pos(page, 'proj-step')).toHaveText('step 3 of 7');
  await expect(current(page)).toHaveAttribute('data-name', 'T2');
  // with a body too (it loads after the page): the walk opens once it is there
  await page.goto('#/projection?show=cube&step=6');
  await expect(pos(page, 'proj-step')).toHaveText('step 7 of 7');
  await expect(current(page)).toHaveAttribute('data-name', 'P');
  await page.locator('#proj-step-all').click();
  await expect(pos(page, 'proj-step')).toHaveText('not stepping');
  await expect.poll(async () => (await hashQuery(page)).get('step')).toBe('-1');
  // a link moved over the page moves the walk
  await page.evaluate(() => (location.hash = '#/projection?show=cube&step=1'));
  await expect(current(page)).toHaveAttribute('data-name', 'T1');
});

test('#/projection: a bad step in the link is named in a notice and ignored', async ({ page }) => {
  await expectBadStepLinks(
    page,
    (bad) => `#/projection?step=${bad}`,
    [
      ['7', 'step: 7 is above 6; using the default'],
      ['T2', 'step: "T2" is not a number; using the default'],
    ],
    async () => {
      await expect(pos(page, 'proj-step')).toHaveText('not stepping');
      await expect(page.locator('#proj-step-mats')).toBeHidden();
    },
  );
});

// four control points; at t = 0.5: level 1 (−4, 0, 1) (0, 4, 2) (4, 0, 1), level 2 (−2, 2, 1.5) (2, 2, 1.5), p(t) = (0, 2, 1.5)
const CUBIC = '#/bezier?pts=-4,-4,0;-4,4,2;4,4,2;4,-4,0&t=0.5';
const top = (page: Page) => page.locator('#top-view').screenshot();

test("#/bezier: Step and Back walk de Casteljau's levels at t; the views draw them; t moves the construction", async ({ page }) => {
  await page.goto(CUBIC);
  await expect(pos(page, 'casteljau-step')).toHaveText('not stepping');
  const idle = await top(page);
  await page.locator('#casteljau-step-next').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 1 of 4');
  await expect(live(page, 'casteljau-step')).toContainText('Step 1 of 4 at t = 0.5: r⁰, the control polygon r_0 … r_3, 4 points.');
  await page.locator('#casteljau-step-next').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 2 of 4');
  await expect(live(page, 'casteljau-step')).toContainText('Step 2 of 4 at t = 0.5: r¹, 3 points r¹_k = (1 − t)·r⁰_k + t·r⁰_k+1: ');
  await expect(live(page, 'casteljau-step')).toContainText('(-4, 0, 1) (0, 4, 2) (4, 0, 1)');
  const level1 = await top(page);
  expect(level1.equals(idle)).toBe(false);
  await page.locator('#casteljau-step-next').click();
  await expect(live(page, 'casteljau-step')).toContainText('(-2, 2, 1.5) (2, 2, 1.5)');
  await page.locator('#casteljau-step-next').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 4 of 4');
  await expect(live(page, 'casteljau-step')).toContainText("Step 4 of 4 at t = 0.5: r³, one point: the curve's point p(t) = (0, 2, 1.5).");
  await expect(page.locator('#casteljau-now')).toContainText('p(t) = (0, 2, 1.5)');
  const last = await top(page);
  expect(last.equals(level1)).toBe(false);
  await page.locator('#casteljau-step-prev').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 3 of 4');
  // the walk's own t moves the construction: the walk stays at its level
  await page.locator('#casteljau-t').fill('0.25');
  await expect(page.locator('#casteljau-now')).toContainText('Step 3 of 4 at t = 0.25: r²');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 3 of 4');
  await page.locator('#casteljau-step-all').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('not stepping');
  await expect(page.locator('#casteljau-now')).toBeHidden();
});

test('#/bezier: the link keeps the level (0 the control polygon): it reopens there, Step and Back update it, past the degree it clamps', async ({
  page,
}) => {
  await page.goto(`${CUBIC}&level=2`);
  await expect(pos(page, 'casteljau-step')).toHaveText('step 3 of 4');
  await expect(page.locator('#casteljau-now')).toContainText('Step 3 of 4 at t = 0.5: r², 2 points');
  await expect(page.locator('#casteljau-now')).toContainText('(-2, 2, 1.5) (2, 2, 1.5)');
  await page.locator('#casteljau-step-next').click();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 4 of 4');
  await expect.poll(async () => (await hashQuery(page)).get('level')).toBe('3');
  await page.locator('#casteljau-step-prev').click();
  await page.locator('#casteljau-step-prev').click();
  await expect.poll(async () => (await hashQuery(page)).get('level')).toBe('1');
  await page.reload();
  await expect(pos(page, 'casteljau-step')).toHaveText('step 2 of 4');
  await expect(page.locator('#casteljau-now')).toContainText('r¹, 3 points');
  // the walk depends on the points: a level past this curve's degree clamps to p(t); t comes from the link too
  await page.goto('#/bezier?pts=-4,-4,0;-4,4,2;4,4,2;4,-4,0&t=0.25&level=50');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 4 of 4');
  await expect(page.locator('#casteljau-now')).toContainText("Step 4 of 4 at t = 0.25: r³, one point: the curve's point p(t)");
  await expect.poll(async () => (await hashQuery(page)).get('level')).toBe('3');
  await expect(page.locator('.notice', { hasText: 'bad parameter' })).toHaveCount(0);
  await page.locator('#casteljau-step-all').click();
  await expect.poll(async () => (await hashQuery(page)).get('level')).toBe('-1');
  // a bad level is named and ignored
  await expectBadStepLinks(
    page,
    (bad) => `${CUBIC}&level=${bad}`,
    [
      ['100', 'level: 100 is above 99; using the default'],
      ['-2', 'level: -2 is below -1; using the default'],
      ['two', 'level: "two" is not a number; using the default'],
    ],
    async () => {
      await expect(pos(page, 'casteljau-step')).toHaveText('not stepping');
      await expect(page.locator('#casteljau-now')).toBeHidden();
    },
  );
});

test('#/bezier: the weight functions plot follows t and the degree, each curve named', async ({ page }) => {
  await page.goto(CUBIC);
  await expect(page.locator('#bernstein-plot')).toBeVisible();
  await expect(page.locator('#weights-plot')).toBeVisible();
  await expect(page.locator('#weights-caption')).toContainText(
    'At t = 0.500: b0,3 = 0.125, b1,3 = 0.375, b2,3 = 0.375, b3,3 = 0.125; f0,3 = 1.000, f1,3 = 0.875, f2,3 = 0.500, f3,3 = 0.125.',
  );
  const before = await page.locator('#bernstein-plot').screenshot();
  await page.locator('#casteljau-t').fill('0.25');
  await expect(page.locator('#bernstein-plot')).toHaveAttribute('data-t', '0.25');
  await expect(page.locator('#weights-caption')).toContainText('b0,3 = 0.422');
  await expect(page.locator('#weights-caption')).toContainText('f1,3 = 0.578');
  expect((await page.locator('#bernstein-plot').screenshot()).equals(before)).toBe(false); // the t marker moved
  await page.goto('#/bezier?pts=-4,-4,0;-4,4,2;4,-4,0&t=0.5');
  await expect(page.locator('#bernstein-plot')).toHaveAttribute('data-n', '2');
  await expect(page.locator('#weights-caption')).toContainText('b0,2 = 0.250, b1,2 = 0.500, b2,2 = 0.250');
});

test('#/bezier: the keys and Play (pausing at p(t))', async ({ page }) => {
  await page.goto(CUBIC);
  await page.locator('#casteljau-step-next').focus();
  await page.keyboard.press('ArrowRight');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 1 of 4');
  await page.keyboard.press('.');
  await page.keyboard.press('.');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 3 of 4');
  await page.keyboard.press(',');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 2 of 4');
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 1 of 4');
  await page.keyboard.press('End');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 4 of 4');
  await page.keyboard.press('Home');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 1 of 4');
  await page.keyboard.press('Escape');
  await expect(pos(page, 'casteljau-step')).toHaveText('not stepping');
  // Space plays from r² (step 3 of 4, one step a second) and pauses at p(t)
  await page.locator('#casteljau-step-speed').fill('1');
  await page.locator('#casteljau-step-prev').focus();
  await page.keyboard.press('End');
  await page.keyboard.press(',');
  await page.keyboard.press(' ');
  await expect(page.locator('#casteljau-step-play')).toHaveAttribute('aria-pressed', 'true');
  await expect(pos(page, 'casteljau-step')).toHaveText('step 4 of 4');
  await expect(page.locator('#casteljau-step-play')).toHaveAttribute('aria-pressed', 'false');
  await expect(live(page, 'casteljau-step')).toContainText('p(t) = (0, 2, 1.5)');
  if (process.env.ICG_SHOTS) {
    await page.setViewportSize({ width: 1280, height: 1500 }); // the whole section below the sticky header
    await page.goto('#/bezier?ct=0.4');
    await page.locator('#casteljau-step-next').click();
    for (let k = 0; k < 5; k++) await page.locator('#casteljau-step-next').click();
    await page.locator('#editor').screenshot({ path: 'docs/screenshots/bezier-steps.png' });
  }
});

test('#/bezier: the walk has its own t beside it, 0.5 by default, in the link (ct); the flight’s t does not move it; old links keep theirs', async ({
  page,
}) => {
  // the default curve at the default t: level 1 lies between the control points, not on them
  await page.goto('#/bezier');
  await expect(page.locator('#casteljau-t')).toHaveValue('0.5');
  await expect(page.locator('#t')).toHaveValue('0'); // the flight's t
  await page.locator('#casteljau-step-next').click();
  await page.locator('#casteljau-step-next').click();
  await expect(page.locator('#casteljau-now')).toContainText('Step 2 of ');
  await expect(page.locator('#casteljau-now')).toContainText(' at t = 0.5: r¹');
  await expect.poll(async () => (await hashQuery(page)).get('ct')).toBe('0.5');
  // the flight's t moves the camera, not the construction
  const drawn = await top(page);
  await page.locator('#t').fill('0.25');
  await expect(page.locator('#casteljau-now')).toContainText(' at t = 0.5: r¹');
  await expect(pos(page, 'casteljau-step')).toHaveText(/^step 2 of \d+$/);
  // the walk's t in the link: a reload keeps it
  await page.locator('#casteljau-t').fill('0.75');
  await expect(page.locator('#casteljau-now')).toContainText(' at t = 0.75: r¹');
  expect((await top(page)).equals(drawn)).toBe(false);
  await expect.poll(async () => (await hashQuery(page)).get('ct')).toBe('0.75');
  await page.reload();
  await expect(page.locator('#casteljau-t')).toHaveValue('0.75');
  await expect(page.locator('#casteljau-now')).toContainText(' at t = 0.75: r¹');
  await expect(page.locator('#t')).toHaveValue('0.25');
  // the cubic at t = 0.5 in the link: level 1 as computed by hand
  await page.goto('#/bezier?pts=-4,-4,0;-4,4,2;4,4,2;4,-4,0&ct=0.5&level=1');
  await expect(page.locator('#casteljau-now')).toContainText('(-4, 0, 1) (0, 4, 2) (4, 0, 1)');
  // an old link walking at the page's t (no ct) keeps that t for the walk
  await page.goto('#/bezier?pts=-4,-4,0;-4,4,2;4,4,2;4,-4,0&t=0.25&level=1');
  await expect(page.locator('#casteljau-t')).toHaveValue('0.25');
  await expect(page.locator('#casteljau-now')).toContainText('Step 2 of 4 at t = 0.25: r¹');
  await expect.poll(async () => (await hashQuery(page)).get('ct')).toBe('0.25');
  // a link that walks with neither t nor ct: the default 0.5
  await page.goto('#/bezier?pts=-4,-4,0;-4,4,2;4,4,2;4,-4,0&level=1');
  await expect(page.locator('#casteljau-now')).toContainText('Step 2 of 4 at t = 0.5: r¹');
  // a bad ct is named and ignored
  await page.goto('#/bezier?ct=1.5&level=1');
  await expect(page.locator('.notice', { hasText: 'ct: 1.5 is above 1; using the default' })).toBeVisible();
  await expect(page.locator('#casteljau-now')).toContainText(' at t = 0.5: r¹');
});
