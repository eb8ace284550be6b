import { test, expect } from './fixtures.ts';
import { dropText, TET, BROKEN, expectTabReachesEveryControl, hashQuery, tabTo } from './helpers.ts';
import type { Page } from '@playwright/test';

const AIM = 0.01; // under 1 % of the pixels differ from WebGL by more than 2/255

/** Waits for a WebGL comparison newer than `after` and returns its share and the counter. */
async function compared(page: Page, after: number): Promise<{ share: number; n: number }> {
  await expect.poll(async () => Number((await page.locator('#shading-stats').getAttribute('data-compared')) ?? 0)).toBeGreaterThan(after);
  const n = Number(await page.locator('#shading-stats').getAttribute('data-compared'));
  const share = Number(await page.locator('#diff-share').getAttribute('data-share'));
  return { share, n };
}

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
  test(`${body}: every mode (Phong with and without specular) stays under the aim against WebGL`, async ({ page }) => {
    await page.goto(`#/shading?body=${body}&mode=wire&size=512`);
    let { n, share } = await compared(page, 0);
    expect(share).toBeLessThan(AIM);
    for (const mode of ['flat', 'gouraud', 'phong']) {
      await page.locator('#shading-mode').selectOption(mode);
      ({ n, share } = await compared(page, n));
      expect(share, `${body} ${mode}`).toBeLessThan(AIM);
    }
    // specular (7.9) is on by default; without it, (7.7) alone
    await expect(page.locator('#shading-specular')).toBeChecked();
    await page.locator('#shading-specular').uncheck();
    ({ n, share } = await compared(page, n));
    expect(share, `${body} phong without specular`).toBeLessThan(AIM);
  });
}

test('dragging the light changes the image and the light fields', async ({ page }) => {
  await page.goto('#/shading?body=icosphere&mode=phong&specular=1');
  const n = await compared(page, 0);
  const before = await page.locator('#shading-ours').screenshot();
  const lx = await page.locator('#shading-light-x').inputValue();
  const [mx, my] = (await page.locator('#shading-ours').getAttribute('data-light'))!.split(',').map(Number);
  const box = (await page.locator('#shading-ours').boundingBox())!;
  const linkLight = async () => (await hashQuery(page)).get('light');
  const linkBefore = await linkLight();
  expect(linkBefore).not.toBeNull();
  await page.mouse.move(box.x + mx, box.y + my);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + mx - 25 * k, box.y + my + 15 * k);
  // the pointer rests, still down: the link is saved (by the kit) without waiting for the release
  await expect.poll(linkLight).not.toBe(linkBefore);
  await page.mouse.up();
  const after = await compared(page, n.n);
  expect(after.share).toBeLessThan(AIM);
  expect(await page.locator('#shading-light-x').inputValue()).not.toBe(lx);
  // the link keeps the light the fields show
  const fields = await vec(page, 'light');
  await expect.poll(async () => (await linkLight())?.split(',').map(Number)).toEqual(fields);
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
  await expect.poll(async () => (await hashQuery(page)).get('size')).toBe('256');
});

// --- the light swings around the body; the body colour does something
const vec = async (page: Page, key: string) =>
  Promise.all(['x', 'y', 'z'].map(async (c) => Number(await page.locator(`#shading-${key}-${c}`).inputValue())));
const cosine = (a: number[], b: number[]) => (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / Math.hypot(...a) / Math.hypot(...b);
async function dragLightTo(page: Page, x: number, y: number) {
  const [mx, my] = (await page.locator('#shading-ours').getAttribute('data-light'))!.split(',').map(Number);
  const box = (await page.locator('#shading-ours').boundingBox())!;
  await page.mouse.move(box.x + mx, box.y + my);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + mx + ((x - mx) * k) / 10, box.y + my + ((y - my) * k) / 10);
  await page.mouse.up();
}

test('dragging the light to the corner of the image lights the body from behind, half-way out from the side', async ({ page }) => {
  await page.goto('#/shading?body=icosphere&mode=gouraud');
  let { n } = await compared(page, 0);
  const eye = await vec(page, 'eye');
  const front = await page.locator('#shading-ours').screenshot();
  await dragLightTo(page, 3, 397); // the bottom-left corner of the 400 × 400 image
  ({ n } = await compared(page, n));
  const back = await vec(page, 'light');
  expect(cosine(back, eye), `light ${back} seen from the centre, against the eye ${eye}`).toBeLessThan(-0.9);
  expect((await page.locator('#shading-ours').screenshot()).equals(front)).toBe(false);
  // the marker followed the pointer and says the light is behind the body
  const [bx, by] = (await page.locator('#shading-ours').getAttribute('data-light'))!.split(',').map(Number);
  expect(Math.hypot(bx - 3, by - 397)).toBeLessThan(3);
  await expect(page.locator('#shading-ours')).toHaveAttribute('data-light-side', 'behind');
  // (just inside) half of the way from the centre to the corner: from the side
  await dragLightTo(page, 200 + 100 * Math.SQRT2 - 4, 200);
  ({ n } = await compared(page, n));
  const side = await vec(page, 'light');
  expect(Math.abs(cosine(side, eye)), `light ${side}`).toBeLessThan(0.1);
  await expect(page.locator('#shading-ours')).toHaveAttribute('data-light-side', 'front');
});

test('picking a body colour shows it: RGB is switched on and the image changes', async ({ page }) => {
  await page.goto('#/shading?body=cube&mode=flat');
  let { n } = await compared(page, 0);
  await expect(page.locator('#shading-rgb')).not.toBeChecked();
  const grey = await page.locator('#shading-ours').screenshot();
  await page.locator('#shading-colour').fill('#3070e0');
  ({ n } = await compared(page, n));
  await expect(page.locator('#shading-rgb')).toBeChecked();
  await expect(page.locator('#shading-message')).toContainText('RGB is now on');
  expect((await page.locator('#shading-ours').screenshot()).equals(grey)).toBe(false);
  await expect.poll(async () => (await hashQuery(page)).get('rgb')).toBe('1');
});

// --- a body whose faces are not consistently wound is oriented for display
/** The assignment's cube with one triangle of each of the three walls seen from the default eye reversed. */
const TEMPLE =
  [
    'v 0 0 0',
    'v 0 0 1',
    'v 1 0 0',
    'v 1 0 1',
    'v 1 1 0',
    'v 1 1 1',
    'v 0 1 0',
    'v 0 1 1',
    'f 1 3 2',
    'f 3 4 2',
    'f 3 4 5',
    'f 5 6 4',
    'f 5 6 7',
    'f 7 8 6',
    'f 7 1 8',
    'f 1 2 8',
    'f 1 5 3',
    'f 1 7 5',
    'f 2 6 4',
    'f 2 6 8',
  ].join('\n') + '\n';

test('a body not consistently wound is shown oriented (as the consistent file), with a note; its own winding is one click away', async ({
  page,
}) => {
  await page.goto('#/shading?body=cube&mode=flat');
  let { n, share } = await compared(page, 0);
  const right = await page.locator('#shading-ours').screenshot();
  const drawn = await page.locator('#stat-drawn').textContent();
  await page.locator('#shading-file').setInputFiles({ name: 'temple.obj', mimeType: 'text/plain', buffer: Buffer.from(TEMPLE) });
  await expect(page.locator('#stat-body')).toContainText('temple.obj');
  // an opened file is taken as y-up (the up axis); this one is z-up as the cube, so it is shown as the file says
  ({ n } = await compared(page, n));
  await page.locator('#shading-up').selectOption('z');
  ({ n, share } = await compared(page, n));
  await expect(page.locator('#shading-orient')).toBeChecked();
  await expect(page.locator('#stat-body')).toContainText('3 faces turned');
  await expect(page.locator('#stat-drawn')).toHaveText(drawn!);
  expect(share).toBeLessThan(AIM);
  expect((await page.locator('#shading-ours').screenshot()).equals(right), 'the oriented temple looks like the cube').toBe(true);
  // the file's own winding: three faces lost to back-face removal, the walls see-through
  await page.locator('#shading-orient').uncheck();
  ({ n } = await compared(page, n));
  await expect(page.locator('#stat-body')).toContainText('not consistently wound');
  expect(Number(await page.locator('#stat-drawn').textContent())).toBe(Number(drawn) - 3);
  expect((await page.locator('#shading-ours').screenshot()).equals(right)).toBe(false);
  await expect.poll(async () => (await hashQuery(page)).get('orient')).toBe('0');
});

// With the eye straight above (or below) the gaze the scene's (0 0 1) is parallel to the view and
// cannot be lookAt's up, so WebGL's lookAt gets our T's up vector (viewUp): the comparison is drawn.
for (const eye of ['0,0,4', '0,0,-4']) {
  test(`the eye straight ${eye.startsWith('0,0,-') ? 'below' : 'above'} the gaze: WebGL draws it and agrees with ours`, async ({
    page,
  }) => {
    await page.goto(`#/shading?body=cube&eye=${eye}&gaze=0,0,0&mode=flat&size=512`);
    await compared(page, 0);
    await expect(page.locator('#diff-share')).not.toContainText('lookAt');
    await expect(page.locator('#diff-share')).toHaveAttribute('data-share', /\d/);
    expect(Number(await page.locator('#diff-share').getAttribute('data-share'))).toBeLessThan(AIM);
  });
}

// --- a dropped OBJ kept across a reload; the face limit; the keyboard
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
  const eye0 = await vec(page, 'eye');
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await vec(page, 'eye')).join(',')).not.toBe(eye0.join(','));
  const eye1 = await vec(page, 'eye');
  // orbiting keeps the distance to the gaze (0, 0, 0) and the height z
  expect(Math.hypot(...eye1)).toBeCloseTo(Math.hypot(...eye0), 2);
  expect(eye1[2]).toBeCloseTo(eye0[2], 2);
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await vec(page, 'eye'))[2]).toBeGreaterThan(eye1[2]);
  const light0 = await vec(page, 'light');
  await page.keyboard.press('Shift+ArrowLeft');
  await expect.poll(async () => (await vec(page, 'light')).join(',')).not.toBe(light0.join(','));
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
  await expect(page.locator('#page-said')).toHaveText('z-buffer on');
  // the eye and the light are in the link, as the pointer's orbit puts them
  const q = await hashQuery(page);
  expect(q.get('eye')?.split(',').map(Number)).toEqual(await vec(page, 'eye'));
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('#/shading: Tab reaches every control of the page, each with a visible focus', async ({ page }) => {
  await page.goto('#/shading');
  await page.locator('main h1, h1').first().waitFor();
  await page.waitForTimeout(500); // the WebGL panels are in place
  await expectTabReachesEveryControl(page, { atLeast: 10, extraTabs: 15 });
});
