// The step-throughs of #/body (4.12 plane by plane for a convex body, the parity ray's crossings
// otherwise) and #/shading (a frame's stages: rear faces, triangles in order, the z-buffer) on the
// kit's control set: Step, Back, Play (pausing at the last step), the keys, the live region, and
// the walk's position in the link (#/body's step, #/shading's stage).
// ICG_SHOTS=1 also writes docs/screenshots/body-steps.png and shading-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { dropText, hashQuery, TET, stepPos, stepLive, expectBadStepLinks } from './helpers.ts';

const pos = stepPos,
  live = stepLive;
/** Our image's pixels (the canvas, without the overlay and whatever the page's scroll covers). */
const pixels = (page: Page) => page.locator('#shading-ours').evaluate((c) => (c as HTMLCanvasElement).toDataURL());
const linked = (page: Page, key: string) => expect.poll(async () => (await hashQuery(page)).get(key));
/** Holds the bundled bunny's chunk back until the returned function is called (the bunny loads after the page drew). */
async function holdBunny(page: Page): Promise<() => Promise<void>> {
  let release: () => void = () => {};
  const held = new Promise<void>((res) => (release = res));
  let asked = false;
  await page.route(/assets\/bunny-[^/]*\.js$/, async (route) => {
    asked = true;
    await held;
    await route.continue();
  });
  return async () => {
    await expect.poll(() => asked).toBe(true);
    // two frames: the page drew the old body with the new link meanwhile
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    release();
  };
}
/** n of the readout "step i of n" (or "stage i of n"). */
const total = async (page: Page, id: string) => Number((await pos(page, id).textContent())!.match(/of (\d+)$/)![1]);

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

test('#/body: the link keeps the step (0 the first plane, or the ray): it reopens there, Step and Back update it', async ({ page }) => {
  await page.goto('#/body?step=2');
  await expect(pos(page, 'body-step')).toHaveText('step 3 of 12');
  await expect(page.locator('#body-step-now')).toContainText('Plane 3 of 12 (face ');
  await expect(page.locator('#planes tr.current td').first()).toHaveText('3');
  await page.locator('#body-step-next').click();
  await expect(page.locator('#planes tr.current td').first()).toHaveText('4');
  await linked(page, 'step').toBe('3');
  await page.locator('#body-step-prev').click();
  await page.locator('#body-step-prev').click();
  await linked(page, 'step').toBe('1');
  // the link reproduces the walk: a reload opens it at the same plane
  await page.reload();
  await expect(pos(page, 'body-step')).toHaveText('step 2 of 12');
  await expect(live(page, 'body-step')).toContainText('Plane 2 of 12 (face ');
  // Play to the end: the link follows to the last plane
  await page.locator('#body-step-speed').fill('30');
  await page.locator('#body-step-play').click();
  await expect(pos(page, 'body-step')).toHaveText('step 12 of 12');
  await linked(page, 'step').toBe('11');
  // leaving the walk, or a moved V, writes -1: not walking
  await page.locator('#body-step-all').click();
  await linked(page, 'step').toBe('-1');
  await page.locator('#body-step-next').click();
  await linked(page, 'step').toBe('0');
  await page.locator('#vx').fill('0.2');
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await linked(page, 'step').toBe('-1');
  // Back to an entry whose body is still on its way (the bunny, held back): the walk waits for it
  const release = await holdBunny(page);
  await page.evaluate(() => (location.hash = '#/body?body=bunny&step=0')); // a pasted link: the page mounts again
  await page.evaluate(() => (location.hash = '#/body?step=5'));
  await expect(pos(page, 'body-step')).toHaveText('step 6 of 12');
  await page.goBack(); // the page's own entry: the page stays, the cube drawn while the bunny loads
  await linked(page, 'body').toBe('bunny');
  await release();
  await expect(page.locator('#body-status')).toContainText('bunny');
  await expect(pos(page, 'body-step')).toHaveText(/^step 1 of \d+$/);
  await expect(page.locator('#body-step-now')).toContainText('The ray from V along d = (');
  await linked(page, 'step').toBe('0');
  await page.evaluate(() => (location.hash = '#/body?body=torus&test=1,0,0&step=1'));
  await expect(page.locator('#body-status')).toContainText('1024 faces');
  await expect(pos(page, 'body-step')).toHaveText(/^step 2 of \d+$/);
  await expect(page.locator('#body-step-now')).toContainText('Crossing 1 of ');
  // Back to a link without a walk leaves it
  await page.evaluate(() => (location.hash = '#/body?body=torus&test=1,0,0'));
  await expect(pos(page, 'body-step')).toHaveText('the verdict');
  await expect(page.locator('#body-step-now')).toBeHidden();
});

test('#/body: a step past the walk clamps to its last (it depends on the body and V); a bad step is named and ignored', async ({
  page,
}) => {
  await page.goto('#/body?step=50');
  await expect(pos(page, 'body-step')).toHaveText('step 12 of 12');
  await expect(page.locator('#body-step-now')).toContainText('the last plane: every VR_i < 0: V is INSIDE (4.12)');
  await linked(page, 'step').toBe('11');
  await expect(page.locator('.notice', { hasText: 'bad parameter' })).toHaveCount(0);
  // the torus with V in the tube: the ray's crossings, the last says the parity
  await page.goto('#/body?body=torus&test=1,0,0&step=1000');
  await expect(pos(page, 'body-step')).toHaveText(/^step \d+ of \d+$/);
  const n = await total(page, 'body-step');
  await expect(pos(page, 'body-step')).toHaveText(`step ${n} of ${n}`);
  await expect(page.locator('#body-step-now')).toContainText(`${n - 1} crossing${n > 2 ? 's' : ''}, odd, so V is INSIDE the body.`);
  await linked(page, 'step').toBe(String(n - 1));
  await expectBadStepLinks(
    page,
    (bad) => `#/body?step=${bad}`,
    [
      ['-2', 'step: -2 is below -1; using the default'],
      ['two', 'step: "two" is not a number; using the default'],
      ['1.5', 'step: 1.5 is not a whole number; using the default'],
      ['1500001', 'step: 1500001 is above 1500000; using the default'],
    ],
    async () => {
      await expect(page.locator('#body-status')).toContainText('12 faces');
      await expect(pos(page, 'body-step')).toHaveText('the verdict');
      await expect(page.locator('#body-step-now')).toBeHidden();
    },
  );
});

test('#/body: an opened file kept in the browser gets the link’s step after a reload', async ({ page }) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('12 faces');
  await dropText(page, '.drop-zone', 'tet.obj', TET);
  await expect(page.locator('#body-status')).toContainText('4 faces');
  await linked(page, 'body').toBe('file');
  await page.waitForTimeout(300); // the save to IndexedDB is asynchronous
  const hash = await page.evaluate(() => location.hash);
  await page.goto(`/${hash.replace(/&?step=[^&]*/, '')}&step=2`);
  await page.reload(); // the file comes back from IndexedDB, after the page is built
  await expect(page.locator('#body-status')).toContainText('4 faces');
  await expect(pos(page, 'body-step')).toHaveText('step 3 of 4');
  await expect(page.locator('#body-step-now')).toContainText('Plane 3 of 4 (face ');
});

const ICO = '#/shading?body=icosphere&gl=0';

test('#/shading: the link keeps the stage (0 the rear faces): it reopens there with the same pixels, Step and Back update it', async ({
  page,
}) => {
  await page.goto(ICO);
  await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
  const whole = await pixels(page);
  await page.goto(`${ICO}&stage=3`);
  await expect(pos(page, 'shading-step')).toHaveText(/^stage 4 of \d+$/);
  const n = await total(page, 'shading-step');
  await expect(page.locator('#shading-step-now')).toContainText(/^Stage 4: triangles 1–\d+ of \d+ drawn/);
  await expect(page.locator('#shading-depth-figure')).toBeVisible();
  await expect.poll(() => pixels(page)).not.toBe(whole);
  const stage4 = await pixels(page);
  await page.locator('#shading-step-next').click();
  await expect(pos(page, 'shading-step')).toHaveText(`stage 5 of ${n}`);
  await linked(page, 'stage').toBe('4');
  await page.locator('#shading-step-prev').click();
  await page.locator('#shading-step-prev').click();
  await linked(page, 'stage').toBe('2');
  await page.locator('#shading-step-next').click();
  await linked(page, 'stage').toBe('3');
  // a reload reopens the same stage, pixel for pixel
  await page.reload();
  await expect(pos(page, 'shading-step')).toHaveText(`stage 4 of ${n}`);
  await expect.poll(() => pixels(page)).toBe(stage4);
  // stage 0: the rear faces
  await page.evaluate((h) => (location.hash = `${h}&stage=0`), ICO);
  await expect(pos(page, 'shading-step')).toHaveText(`stage 1 of ${n}`);
  await expect(page.locator('#shading-step-now')).toContainText(/^Stage 1: \d+ of \d+ faces are rear faces by the angle test/);
  // Play to the end: the link follows to the last stage
  await page.locator('#shading-step-speed').fill('30');
  await page.locator('#shading-step-play').click();
  await expect(pos(page, 'shading-step')).toHaveText(`stage ${n} of ${n}`, { timeout: 30_000 });
  await linked(page, 'stage').toBe(String(n - 1));
  // leaving the walk, or a changed eye, writes -1: not walking
  await page.locator('#shading-step-all').click();
  await linked(page, 'stage').toBe('-1');
  await expect.poll(() => pixels(page)).toBe(whole);
  await page.locator('#shading-step-next').click();
  await linked(page, 'stage').toBe('0');
  await page.locator('#shading-eye-x').fill('2.5');
  await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
  await linked(page, 'stage').toBe('-1');
});

test('#/shading: a stage past the frame clamps to its last (it depends on the body and the eye); a bad stage is named and ignored', async ({
  page,
}) => {
  await page.goto(`${ICO}&stage=199`);
  await expect(pos(page, 'shading-step')).toHaveText(/^stage \d+ of \d+$/);
  const n = await total(page, 'shading-step');
  expect(n).toBeLessThan(200);
  await expect(pos(page, 'shading-step')).toHaveText(`stage ${n} of ${n}`);
  await expect(page.locator('#shading-step-now')).toContainText(': the whole frame.');
  await linked(page, 'stage').toBe(String(n - 1));
  await expect(page.locator('.notice', { hasText: 'bad parameter' })).toHaveCount(0);
  // Back to an entry whose body is still on its way (the bunny, held back): the walk waits for it
  const release = await holdBunny(page);
  await page.evaluate(() => (location.hash = '#/shading?gl=0&stage=1')); // a pasted link: the page mounts again
  await page.evaluate((h) => (location.hash = `${h}&stage=0`), ICO);
  await expect(pos(page, 'shading-step')).toHaveText(`stage 1 of ${n}`);
  await page.goBack(); // the page's own entry: the page stays, the icosphere drawn while the bunny loads
  await linked(page, 'body').toBe('bunny');
  await release();
  await expect(page.locator('#shading-stats')).toContainText('bunny: ');
  await expect(page.locator('#shading-step-now')).toContainText(/^Stage 2: triangles 1–\d+ of \d+ drawn/);
  await expect(pos(page, 'shading-step')).toHaveText(/^stage 2 of \d+$/);
  expect(await total(page, 'shading-step')).not.toBe(n);
  await linked(page, 'stage').toBe('1');
  // the cube: 12 faces, fewer stages than the icosphere's
  await page.evaluate(() => (location.hash = '#/shading?body=cube&gl=0&stage=199'));
  await expect(pos(page, 'shading-step')).not.toHaveText(`stage ${n} of ${n}`);
  await expect(pos(page, 'shading-step')).toHaveText(/^stage (\d+) of \1$/);
  const m = await total(page, 'shading-step');
  expect(m).toBeLessThanOrEqual(13); // the rear faces, then at most 12 triangles one by one
  await expect(page.locator('#shading-step-now')).toContainText(`triangles 1–${m - 1} of ${m - 1} drawn: the whole frame.`);
  await linked(page, 'stage').toBe(String(m - 1));
  await expectBadStepLinks(
    page,
    (bad) => `${ICO}&stage=${bad}`,
    [
      ['200', 'stage: 200 is above 199; using the default'],
      ['-3', 'stage: -3 is below -1; using the default'],
      ['first', 'stage: "first" is not a number; using the default'],
    ],
    async () => {
      await expect(pos(page, 'shading-step')).toHaveText('the whole frame');
      await expect(page.locator('#shading-depth-figure')).toBeHidden();
    },
  );
});
