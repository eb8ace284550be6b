import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';

const AIM = 0.01; // under 1 % of the pixels differ from WebGL by more than 2/255

/** Waits for a WebGL comparison newer than `after` and returns its share and the counter. */
async function compared(page: Page, after: number): Promise<{ share: number; n: number }> {
  await expect.poll(async () => Number((await page.locator('#shading-stats').getAttribute('data-compared')) ?? 0)).toBeGreaterThan(after);
  const n = Number(await page.locator('#shading-stats').getAttribute('data-compared'));
  const share = Number(await page.locator('#diff-share').getAttribute('data-share'));
  return { share, n };
}
const counter = async (page: Page) => Number((await page.locator('#shading-stats').getAttribute('data-compared')) ?? 0);

for (const body of ['cube', 'bunny']) {
  test(`${body}: each mode against WebGL at 512×512, with canvas screenshots`, async ({ page }) => {
    await page.goto(`#/shading?body=${body}&mode=wire&size=512`);
    let { n, share } = await compared(page, 0);
    for (const mode of ['wire', 'flat', 'gouraud', 'phong']) {
      if (mode !== 'wire') {
        await page.locator('#shading-mode').selectOption(mode);
        ({ n, share } = await compared(page, n));
      }
      expect(share, `${body} ${mode}: share of pixels differing by more than 2/255`).toBeLessThan(AIM);
      await expect(page.locator('#shading-ours')).toHaveScreenshot(`${body}-${mode}.png`);
    }
    // the three tests agree and remove the same number of faces
    await expect(page.locator('#rear-agree')).toHaveText('agree on every face');
    const a = (await page.locator('#rear-angle').textContent())!.split(' ')[0];
    await expect(page.locator('#rear-plane')).toHaveText(a);
    await expect(page.locator('#rear-projection')).toHaveText(a);
  });
}

for (const body of ['tetrahedron', 'icosphere', 'torus']) {
  test(`${body}: every mode (and Phong with specular) stays under the aim against WebGL`, async ({ page }) => {
    await page.goto(`#/shading?body=${body}&mode=wire&size=512`);
    let { n, share } = await compared(page, 0);
    expect(share).toBeLessThan(AIM);
    for (const mode of ['flat', 'gouraud', 'phong']) {
      await page.locator('#shading-mode').selectOption(mode);
      ({ n, share } = await compared(page, n));
      expect(share, `${body} ${mode}`).toBeLessThan(AIM);
    }
    await page.locator('#shading-specular').check();
    ({ n, share } = await compared(page, n));
    expect(share, `${body} phong + specular`).toBeLessThan(AIM);
  });
}

test('dragging the light changes the image and the light fields', async ({ page }) => {
  await page.goto('#/shading?body=icosphere&mode=phong&specular=1');
  const n = await compared(page, 0);
  const before = await page.locator('#shading-ours').screenshot();
  const lx = await page.locator('#shading-light-x').inputValue();
  const [mx, my] = (await page.locator('#shading-ours').getAttribute('data-light'))!.split(',').map(Number);
  const box = (await page.locator('#shading-ours').boundingBox())!;
  await page.mouse.move(box.x + mx, box.y + my);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + mx - 25 * k, box.y + my + 15 * k);
  await page.mouse.up();
  const after = await compared(page, n.n);
  expect(after.share).toBeLessThan(AIM);
  expect(await page.locator('#shading-light-x').inputValue()).not.toBe(lx);
  expect((await page.locator('#shading-ours').screenshot()).equals(before)).toBe(false);
  // the marker followed the pointer
  const [nx, ny] = (await page.locator('#shading-ours').getAttribute('data-light'))!.split(',').map(Number);
  expect(Math.abs(nx - (mx - 250))).toBeLessThan(3);
  expect(Math.abs(ny - (my + 150))).toBeLessThan(3);
});

test('orbit by drag, zoom by wheel, and the toggles', async ({ page }) => {
  await page.goto('#/shading?body=torus&mode=flat');
  let { n } = await compared(page, 0);
  const eyeX = await page.locator('#shading-eye-x').inputValue();
  const box = (await page.locator('#shading-ours').boundingBox())!;
  await page.mouse.move(box.x + 60, box.y + 300);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + 60 + 10 * k, box.y + 300 - 4 * k);
  await page.mouse.up();
  ({ n } = await compared(page, n));
  expect(await page.locator('#shading-eye-x').inputValue()).not.toBe(eyeX);
  const extent = Number(await page.locator('#shading-extent').inputValue());
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.wheel(0, 300);
  ({ n } = await compared(page, n));
  expect(Number(await page.locator('#shading-extent').inputValue())).toBeGreaterThan(extent);
  // z-buffer off: far faces painted over near ones (draw order), the image changes, WebGL agrees
  const withZ = await page.locator('#shading-ours').screenshot();
  await page.locator('#shading-backfaces').selectOption('off');
  ({ n } = await compared(page, n));
  const faces = (await page.locator('#rear-angle').textContent())!.split(' of ')[1].split(' ')[0];
  await expect(page.locator('#stat-drawn')).toHaveText(faces);
  await page.locator('#shading-zbuffer').uncheck();
  const r = await compared(page, n);
  expect(r.share).toBeLessThan(AIM);
  expect((await page.locator('#shading-ours').screenshot()).equals(withZ)).toBe(false);
  // minimax rectangle on request
  await page.locator('#shading-minimax').check();
  await expect(page.locator('#stat-minimax')).toContainText('% of the image');
});

test('a dropped OBJ file is shown; a malformed one is refused with its line', async ({ page }) => {
  await page.goto('#/shading?body=cube');
  await compared(page, 0);
  const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
  await page.locator('#shading-file').setInputFiles({ name: 'tet.obj', mimeType: 'text/plain', buffer: Buffer.from(obj) });
  await expect(page.locator('#stat-body')).toContainText('tet.obj: 4 vertices, 4 triangles');
  await page.locator('#shading-file').setInputFiles({ name: 'bad.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nf 1 2 x\n') });
  await expect(page.locator('#shading-message')).toContainText('bad.obj: line 2');
  await expect(page.locator('#stat-body')).toContainText('tet.obj');
});

test('an eye inside the body is said, not hidden', async ({ page }) => {
  await page.goto('#/shading?body=cube&eye=0.1,0.2,0.3');
  await expect(page.locator('#shading-eye-note')).toContainText('inside the body');
});

test('from inside the hole of the torus (faces cut by the near plane) ours and WebGL still agree', async ({ page }) => {
  await page.goto('#/shading?body=torus&eye=0,0,0&gaze=1,0.2,0&mode=phong&backfaces=off&size=512');
  let { n, share } = await compared(page, 0);
  expect(share).toBeLessThan(AIM);
  await expect(page.locator('#stat-minimax')).toContainText('the whole image');
  for (const mode of ['gouraud', 'flat']) {
    await page.locator('#shading-mode').selectOption(mode);
    ({ n, share } = await compared(page, n));
    expect(share, mode).toBeLessThan(AIM);
  }
});

test('the image size can be changed; both paths follow', async ({ page }) => {
  await page.goto('#/shading?body=icosphere');
  const { n } = await compared(page, 0);
  await page.locator('#shading-size').selectOption('256');
  const r = await compared(page, n);
  expect(r.share).toBeLessThan(AIM);
  expect(await page.locator('#shading-ours').evaluate((c) => (c as HTMLCanvasElement).width)).toBe(256);
  expect(await page.locator('#shading-gl-canvas').evaluate((c) => (c as HTMLCanvasElement).width)).toBe(256);
  expect(new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1]).get('size')).toBe('256');
});
