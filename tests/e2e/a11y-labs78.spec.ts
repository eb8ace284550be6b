// Labs 7–8 (#/shading, #/fractals): nothing lost, nothing broken, keyboard only. A malformed OBJ
// names its line and keeps the body; a dropped OBJ survives a reload (IndexedDB) and Reset brings
// the bundled bunny back; the eye, the light, the mode and the switches of #/shading and the
// view and c of #/fractals are driven by keys alone; Tab reaches every control of both pages.
import { test, expect } from './fixtures.ts';
import { dropText, TET, BROKEN, expectTabReachesEveryControl } from './helpers.ts';
import type { Page } from '@playwright/test';

/** Presses Tab until `selector` has the focus (keyboard only, as a user would). */
async function tabTo(page: Page, selector: string, max = 200) {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((s) => !!document.activeElement?.matches(s), selector)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${selector}`);
}
const hashQuery = async (page: Page) => new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? '');
const triple = async (page: Page, key: string) =>
  Promise.all(['x', 'y', 'z'].map(async (c) => Number(await page.locator(`#shading-${key}-${c}`).inputValue())));

test('#/shading: a malformed OBJ names its line and the body stays; the dropped body survives a reload; Reset brings the bunny back', async ({
  page,
}) => {
  await page.goto('#/shading');
  await expect(page.locator('#stat-body')).toContainText('bunny');
  await dropText(page, '.shading-page .drop-zone', 'tet.obj', TET);
  await expect(page.locator('#stat-body')).toContainText('tet.obj: 4 vertices, 4 triangles');
  await expect.poll(async () => (await hashQuery(page)).get('body')).toBe('file');
  await expect(page.locator('#shading-body')).toHaveValue('file');
  await expect(page.locator('#shading-body option[value="file"]')).toHaveText('your file: tet.obj');
  await dropText(page, '.shading-page .drop-zone', 'broken.obj', BROKEN);
  await expect(page.locator('#shading-message')).toContainText('broken.obj: line 5: vertex index 9 is out of range');
  await expect(page.locator('#shading-message')).toContainText('The body was not changed');
  await expect(page.locator('#stat-body')).toContainText('tet.obj: 4 vertices');
  // a reload restores the dropped file from IndexedDB
  await page.waitForTimeout(300); // the save to IndexedDB is asynchronous
  await page.reload();
  await expect(page.locator('#stat-body')).toContainText('tet.obj: 4 vertices, 4 triangles');
  await expect(page.locator('#shading-message')).toContainText('kept in this browser');
  await expect(page.locator('body')).not.toContainText('NaN');
  // Reset to the assignment's example: the bundled bunny again
  await page.locator('button[data-action="reset"]').click();
  await expect.poll(async () => (await hashQuery(page)).get('body')).not.toBe('file');
  await expect(page.locator('#stat-body')).toContainText('bunny');
  await expect(page.locator('#shading-body')).toHaveValue('bunny');
  await expect(page.locator('#shading-body option[value="file"]')).toHaveCount(0);
});

test('#/shading: a body above the face limit is refused with a message and the bunny stays', async ({ page }) => {
  await page.goto('#/shading');
  await expect(page.locator('#stat-body')).toContainText('bunny');
  // 301 000 triangles sharing three vertices: small text, over MAX_SHADING_FACES
  const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' + 'f 1 2 3\n'.repeat(301_000);
  await page.locator('#shading-file').setInputFiles({ name: 'many.obj', mimeType: 'text/plain', buffer: Buffer.from(text) });
  await expect(page.locator('#shading-message')).toContainText('many.obj: it has 301,000 triangles; this page shades at most 300,000', {
    timeout: 30_000,
  });
  await expect(page.locator('#stat-body')).toContainText('bunny');
  expect((await hashQuery(page)).get('body')).not.toBe('file');
});

test('#/shading: keyboard only — orbit, light, zoom, mode, rear faces and z-buffer', async ({ page }) => {
  await page.goto('#/shading?body=cube');
  await expect(page.locator('#stat-body')).toContainText('cube');
  await tabTo(page, '#shading-ours');
  const ring = await page.evaluate(() => getComputedStyle(document.querySelector('#shading-ours')!.parentElement!).outlineStyle);
  expect(ring).not.toBe('none');
  const eye0 = await triple(page, 'eye');
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await triple(page, 'eye')).join(',')).not.toBe(eye0.join(','));
  const eye1 = await triple(page, 'eye');
  // orbiting keeps the distance to the gaze (0, 0, 0) and the height z
  expect(Math.hypot(...eye1)).toBeCloseTo(Math.hypot(...eye0), 2);
  expect(eye1[2]).toBeCloseTo(eye0[2], 2);
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await triple(page, 'eye'))[2]).toBeGreaterThan(eye1[2]);
  const light0 = await triple(page, 'light');
  await page.keyboard.press('Shift+ArrowLeft');
  await expect.poll(async () => (await triple(page, 'light')).join(',')).not.toBe(light0.join(','));
  const ext0 = Number(await page.locator('#shading-extent').inputValue());
  await page.keyboard.press('+');
  await expect.poll(async () => Number(await page.locator('#shading-extent').inputValue())).toBeLessThan(ext0);
  for (const [key, mode] of [
    ['1', 'wire'],
    ['2', 'flat'],
    ['4', 'phong'],
    ['3', 'gouraud'],
  ]) {
    await page.keyboard.press(key);
    await expect(page.locator('#shading-mode')).toHaveValue(mode);
  }
  await page.keyboard.press('4');
  await expect.poll(async () => (await hashQuery(page)).get('mode')).toBe('phong');
  await page.keyboard.press('b');
  await expect(page.locator('#shading-backfaces')).toHaveValue('off');
  await page.keyboard.press('b');
  await expect(page.locator('#shading-backfaces')).toHaveValue('angle');
  await page.keyboard.press('z');
  await expect(page.locator('#shading-zbuffer')).not.toBeChecked();
  await expect.poll(async () => (await hashQuery(page)).get('zbuffer')).toBe('0');
  await page.keyboard.press('z');
  await expect(page.locator('#shading-zbuffer')).toBeChecked();
  await expect(page.locator('#shading-key-said')).toHaveText('z-buffer on');
  // the eye and the light are in the link, as the pointer's orbit puts them
  const q = await hashQuery(page);
  expect(q.get('eye')?.split(',').map(Number)).toEqual(await triple(page, 'eye'));
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('#/fractals: keyboard only — zoom, pan, pick c, R back to the example', async ({ page }) => {
  await page.goto('#/fractals');
  const umin0 = Number(await page.locator('#m-umin').inputValue());
  const umax0 = Number(await page.locator('#m-umax').inputValue());
  await tabTo(page, '.fractal-panel[data-kind="mandelbrot"] canvas.fractal-canvas');
  const ring = await page.evaluate(() => getComputedStyle(document.activeElement!.parentElement!).outlineStyle);
  expect(ring).not.toBe('none');
  await page.keyboard.press('+');
  await expect
    .poll(async () => Number(await page.locator('#m-umax').inputValue()) - Number(await page.locator('#m-umin').inputValue()))
    .toBeCloseTo((umax0 - umin0) * 0.8, 9);
  const umin1 = Number(await page.locator('#m-umin').inputValue());
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => Number(await page.locator('#m-umin').inputValue())).toBeCloseTo(umin1 - (umax0 - umin0) * 0.08, 9);
  const c0 = await page.locator('#c-re').inputValue();
  await page.keyboard.press('Enter');
  await expect(page.locator('#c-re')).not.toHaveValue(c0);
  const c1 = [await page.locator('#c-re').inputValue(), await page.locator('#c-im').inputValue()];
  await page.keyboard.press('r');
  await expect.poll(async () => Number(await page.locator('#m-umin').inputValue())).toBeCloseTo(umin0, 12);
  await expect(page.locator('#m-umax')).toHaveValue(String(umax0));
  // R resets the view, not the c just picked
  expect([await page.locator('#c-re').inputValue(), await page.locator('#c-im').inputValue()]).toEqual(c1);
  // the Julia view has the same keys
  await tabTo(page, '.fractal-panel[data-kind="julia"] canvas.fractal-canvas');
  const j0 = Number(await page.locator('#j-umin').inputValue());
  await page.keyboard.press('-');
  await expect.poll(async () => Number(await page.locator('#j-umin').inputValue())).toBeLessThan(j0);
  await page.keyboard.press('Home');
  await expect.poll(async () => Number(await page.locator('#j-umin').inputValue())).toBeCloseTo(j0, 12);
  await expect(page.locator('body')).not.toContainText('NaN');
});

for (const route of ['shading', 'fractals']) {
  test(`#/${route}: Tab reaches every control of the page, each with a visible focus`, async ({ page }) => {
    await page.goto(`#/${route}`);
    await page.locator('main h1, h1').first().waitFor();
    await page.waitForTimeout(500); // the WebGL panels are in place
    await expectTabReachesEveryControl(page, { atLeast: 10, extraTabs: 15 });
  });
}
