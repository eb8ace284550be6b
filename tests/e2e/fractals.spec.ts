import { test, expect } from './fixtures.ts';
import { expectTabReachesEveryControl, tabTo } from './helpers.ts';
import type { Page } from '@playwright/test';

const mandel = (page: Page) => page.locator('.fractal-panel[data-kind="mandelbrot"]');
const julia = (page: Page) => page.locator('.fractal-panel[data-kind="julia"]');
const done = async (page: Page) => {
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  await expect(julia(page)).toHaveAttribute('data-state', 'done');
};
const field = (page: Page, id: string) => page.locator(`#${id}`);

test('the two default views are the assignment’s examples', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  await expect(field(page, 'm-umin')).toHaveValue('-1.5');
  await expect(field(page, 'j-vmax')).toHaveValue('1.2');
  await expect(field(page, 'c-re')).toHaveValue('0.32');
  await expect(mandel(page).locator('canvas.fractal-canvas')).toHaveScreenshot('mandelbrot-default.png');
  await expect(julia(page).locator('canvas.fractal-canvas')).toHaveScreenshot('julia-default.png');
  await expect(page.locator('#julia-verdict')).toContainText('connected');
  // the WebGL comparison ran and reports a count with the float32 explanation
  await expect(page.locator('#gl-compare')).toHaveAttribute('data-differing', /^\d+$/);
  await expect(page.locator('#gl-compare')).toContainText('float32');
});

test('wheel zooms about the cursor; the fields follow and Back returns', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  const canvas = mandel(page).locator('canvas.fractal-canvas');
  const box = (await canvas.boundingBox())!;
  // the cursor at the centre column: u = −0.5 stays in the middle of the new area
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await expect(async () => {
    const uMin = Number(await field(page, 'm-umin').inputValue());
    const uMax = Number(await field(page, 'm-umax').inputValue());
    expect(uMax - uMin).toBeLessThan(1.9);
    expect((uMin + uMax) / 2).toBeCloseTo(-0.5, 6);
  }).toPass();
  await done(page);
  await expect.poll(() => page.url()).toContain('mu=');
  await page.goBack();
  await expect(field(page, 'm-umin')).toHaveValue('-1.5');
  await expect(field(page, 'm-umax')).toHaveValue('0.5');
  await done(page);
  await expect(mandel(page).locator('canvas.fractal-canvas')).toHaveScreenshot('mandelbrot-default.png');
});

test('clicking the Mandelbrot view picks c for the Julia view', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  const canvas = mandel(page).locator('canvas.fractal-canvas');
  const box = (await canvas.boundingBox())!;
  // pixel (x0, y0) = (60, 240): u0 = 2/480·60 − 1.5 = −1.25, v0 = 2/480·240 − 1 = 0 (rows from the bottom)
  await page.mouse.click(box.x + 60.5, box.y + box.height - 240.5);
  await expect(field(page, 'c-re')).toHaveValue('-1.25');
  await expect(field(page, 'c-im')).toHaveValue('0');
  await expect(page.locator('#julia-verdict')).toContainText('is in the Mandelbrot set');
  await done(page);
  // a point far outside: (470, 470) -> c = 0.4583… + 0.9583…i escapes
  await page.mouse.click(box.x + 470.5, box.y + box.height - 470.5);
  await expect(page.locator('#julia-verdict')).toContainText('not in the Mandelbrot set');
  await expect(page.locator('#julia-verdict')).toContainText('not connected');
  await done(page);
});

test('drag pans, shift-drag zooms into a rectangle, Reset restores the examples', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  const canvas = julia(page).locator('canvas.fractal-canvas');
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 240);
  await page.mouse.down();
  await page.mouse.move(box.x + 250, box.y + 240, { steps: 5 });
  await page.mouse.up();
  // dragged 50 px right: the area moved 50 · 2/400 = 0.25 to the left
  await expect(field(page, 'j-umin')).toHaveValue('-1.25');
  await done(page);
  await page.keyboard.down('Shift');
  await page.mouse.move(box.x + 100, box.y + 100);
  await page.mouse.down();
  await page.mouse.move(box.x + 200, box.y + 220, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await expect(async () => {
    const w = Number(await field(page, 'j-umax').inputValue()) - Number(await field(page, 'j-umin').inputValue());
    expect(w).toBeLessThan(1);
  }).toPass();
  await page.locator('#fractal-reset').click();
  await expect(field(page, 'j-umin')).toHaveValue('-1');
  await expect(field(page, 'j-umax')).toHaveValue('1');
  await done(page);
  await expect(julia(page).locator('canvas.fractal-canvas')).toHaveScreenshot('julia-default.png');
});

test('the float64 zoom limit is reached with a message, and bad links fall back', async ({ page }) => {
  await page.goto('#/fractals?mu=-0.7436438870371,-0.7436438870370&mv=0.1318259043,0.1318259044&mm=64&jm=abc');
  await expect(page.locator('.notice')).toContainText('jm');
  await done(page);
  const canvas = mandel(page).locator('canvas.fractal-canvas');
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + 240, box.y + 240);
  for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -300);
  await expect(mandel(page)).toHaveAttribute('data-limit', 'float64');
  await expect(mandel(page).locator('.fractal-status')).toContainText('float64');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('PNG export at a resolution larger than the screen, rendered on the workers', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  await field(page, 'export-w').fill('2400');
  await field(page, 'export-h').fill('1800');
  const download = page.waitForEvent('download', { timeout: 60_000 });
  await page.locator('#export-png').click();
  const d = await download;
  expect(d.suggestedFilename()).toBe('mandelbrot-2400x1800.png');
  const path = await d.path();
  const { readFileSync } = await import('node:fs');
  const png = readFileSync(path);
  expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([2400, 1800]);
  await expect(page.locator('#export-status')).toContainText('saved 2400×1800');
});

test('keyboard: + zooms about the centre, an arrow pans, Enter picks the centre as c', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  const canvas = mandel(page).locator('canvas.fractal-canvas');
  await canvas.focus();
  await page.keyboard.press('+');
  await expect(async () => {
    const span = Number(await field(page, 'm-umax').inputValue()) - Number(await field(page, 'm-umin').inputValue());
    expect(span).toBeCloseTo(1.6, 9);
  }).toPass();
  await page.keyboard.press('ArrowLeft'); // look further left: u_min decreases by a tenth of the span
  await expect(async () => expect(Number(await field(page, 'm-umin').inputValue())).toBeCloseTo(-1.3 - 0.16, 9)).toPass();
  await page.keyboard.press('Enter');
  await expect(field(page, 'c-re')).not.toHaveValue('0.32');
  await done(page);
});

test('a picked c is the shortest decimal of its pixel, not float noise', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  const canvas = mandel(page).locator('canvas.fractal-canvas');
  const box = (await canvas.boundingBox())!;
  // pixel (384, 100): formula (1) gives u0 = 2/480·384 − 1.5 = 0.10000000000000009 in float64, v0 = −0.58333…
  await page.mouse.click(box.x + 384.5, box.y + box.height - 100.5);
  await expect(field(page, 'c-re')).toHaveValue('0.1');
  await expect(field(page, 'c-im')).toHaveValue('-0.583'); // the nearest 3-decimal value inside the pixel row
  await expect(page.locator('#julia-verdict')).toContainText('c = 0.1 − 0.583i');
  await expect.poll(() => decodeURIComponent(page.url())).toContain('c=0.1,-0.583');
  await done(page);
});

// --- keyboard and accessibility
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

test('#/fractals: Tab reaches every control of the page, each with a visible focus', async ({ page }) => {
  await page.goto('#/fractals');
  await page.locator('main h1, h1').first().waitFor();
  await page.waitForTimeout(500); // the WebGL panels are in place
  await expectTabReachesEveryControl(page, { atLeast: 10, extraTabs: 15 });
});

// A link opened while a field has focus: a field's set() must not skip a focused input, or the
// field would show the old value while the views use the new one.
test('a link opened while a field has focus: the fields show the link, the notice says so, the views follow it', async ({ page }) => {
  await page.goto('#/fractals');
  await done(page);
  await field(page, 'm-m').fill('40');
  await expect(page).toHaveURL(/mm=40/);
  await field(page, 'm-umin').focus();
  await page.evaluate(() => (location.hash = '#/fractals?mu=-2,1&c=-1,0'));
  await expect(field(page, 'm-umin')).toHaveValue('-2');
  await expect(field(page, 'm-umax')).toHaveValue('1');
  await expect(field(page, 'c-re')).toHaveValue('-1');
  await expect(page.locator('#julia-verdict')).toContainText('c = -1 + 0i');
  await expect(page.locator('.notices')).toContainText('link you opened');
  await done(page);
  await expect.poll(() => page.evaluate(() => localStorage.getItem('icg-lab:v1:fractals') ?? '')).toContain('mu=-2');
});
