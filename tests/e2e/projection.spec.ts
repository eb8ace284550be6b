import { test, expect } from './fixtures.ts';
import { expectDroppedObjKept, hashQuery, tabTo } from './helpers.ts';
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';

const worst = async (page: Page) => Number(await page.locator('#gl-distance').getAttribute('data-worst'));
const eye = async (page: Page) =>
  Promise.all(['eyex', 'eyey', 'eyez'].map(async (id) => Number(await page.locator(`#${id}`).inputValue())));

test("the assignment's setting: T, P, H and the polygon, ours within half a pixel of WebGL", async ({ page }) => {
  await page.goto('#/projection');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  await expect(page.locator('[data-matrix="T"] tr')).toHaveCount(4);
  await expect(page.locator('#projected tr')).toHaveCount(5);
  await expect(page.locator('#gl-distance')).toContainText('under half a pixel');
  expect(await worst(page)).toBeLessThan(0.5);
  await expect(page.locator('#proj-canvas')).toHaveScreenshot('projection-polygon.png');
  await expect(page.locator('#gl-canvas')).toHaveScreenshot('projection-polygon-gl.png');
});

test('a body: the cube and the bunny, still within half a pixel', async ({ page }) => {
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#projected tr')).toHaveCount(9);
  expect(await worst(page)).toBeLessThan(0.5);
  await expect(page.locator('#proj-canvas')).toHaveScreenshot('projection-cube.png');
  await page.locator('#show-select').selectOption('bunny');
  await expect(page.locator('#gl-distance')).toContainText('over 1839 vertices');
  expect(await worst(page)).toBeLessThan(0.5);
});

test('dragging orbits the eye around the gaze, the wheel moves it; the fields and the link follow', async ({ page }) => {
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  const before = await eye(page);
  const box = (await page.locator('#proj-canvas').boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 170);
  await page.mouse.down();
  await page.mouse.move(box.x + 260, box.y + 150, { steps: 5 });
  await page.mouse.up();
  const after = await eye(page);
  expect(after).not.toEqual(before);
  expect(Math.hypot(...after)).toBeCloseTo(Math.sqrt(11), 5); // same distance from G
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  await expect.poll(() => page.url()).toContain(`eye=${after.join('%2C')}`);
  expect(await worst(page)).toBeLessThan(0.5);
  await page.mouse.move(box.x + 200, box.y + 170);
  await page.mouse.wheel(0, 100);
  await expect.poll(async () => Math.hypot(...(await eye(page)))).toBeGreaterThan(Math.sqrt(11) * 1.1);
});

test('the eye inside the body is warned about; the eye on the gaze is an error, not NaN', async ({ page }) => {
  await page.goto('#/projection?show=cube&eye=0.1,0.2,0.3');
  await expect(page.locator('#eye-warning')).toContainText('inside');
  await page.goto('#/projection?eye=0,0,0');
  await expect(page.locator('#proj-message')).toContainText('same point');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('dropping a scene file sets the eye, the gaze and the polygon; a malformed one names the line', async ({ page }) => {
  await page.goto('#/projection');
  await page.locator('#scene-file').setInputFiles({
    name: 'tri.txt',
    mimeType: 'text/plain',
    buffer: Buffer.from('eye 2 -3 1\ngaze 0 0 0.5\nv 0 0 0\nv 1 0 0\nv 0 1 1\n'),
  });
  await expect(page.locator('#projected tr')).toHaveCount(4);
  expect(await eye(page)).toEqual([2, -3, 1]);
  const dt = await page.evaluateHandle(() => {
    const d = new DataTransfer();
    d.items.add(new File(['eye 1 1 3\ngaze 0 0 0\nv 1 2\n'], 'bad.txt', { type: 'text/plain' }));
    return d;
  });
  await page.dispatchEvent('.drop-zone', 'drop', { dataTransfer: dt });
  await expect(page.locator('#proj-message')).toContainText('bad.txt: line 3: a point needs 3 coordinates');
  expect(await eye(page)).toEqual([2, -3, 1]);
});

/** Pixels of a panel (ours or WebGL's) that are not the white background. */
const ink = (page: Page, id: string) =>
  page.locator(`#${id}`).evaluate((c: HTMLCanvasElement) => {
    const o = document.createElement('canvas');
    o.width = c.width;
    o.height = c.height;
    const g = o.getContext('2d')!;
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) n++;
    return n;
  });

test('the eye straight above and straight below the gaze: WebGL draws the same picture, the page says which α it uses', async ({
  page,
}) => {
  for (const [eyeQ, where, up] of [
    ['0,0,4', 'above', '+x'],
    ['0,0,-4', 'below', '−x'],
    ['0.5,-0.5,5&gaze=0.5,-0.5,0', 'above', '+x'],
  ] as const) {
    await page.goto(`#/projection?show=cube&eye=${eyeQ}`);
    await expect(page.locator('#projected tr')).toHaveCount(9);
    await expect(page.locator('#gl-distance')).toContainText('under half a pixel');
    expect(await worst(page)).toBeLessThan(0.5);
    await expect(page.locator('#alpha-note')).toContainText(`straight ${where} the gaze`);
    await expect(page.locator('#alpha-note')).toContainText('α = 0');
    await expect(page.locator('#alpha-note')).toContainText(`scene ${up} is up`);
    const ours = await ink(page, 'proj-canvas');
    expect(ours).toBeGreaterThan(100);
    expect(await ink(page, 'gl-canvas')).toBeGreaterThan(ours * 0.7); // not blank: about as many line pixels as ours
  }
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#alpha-note')).toBeEmpty();
});

test('a scene file of plain numbers (5.3: eye, gaze, then the vertices) is read; a bad one says which formats are understood', async ({
  page,
}) => {
  await page.goto('#/projection');
  await page
    .locator('#scene-file')
    .setInputFiles({ name: 'plain.txt', mimeType: 'text/plain', buffer: Buffer.from('2 -3 1\n0 0 0.5\n0 0 0\n1 0 0\n0 1 1\n') });
  await expect(page.locator('#proj-message')).toContainText('plain.txt loaded');
  await expect(page.locator('#projected tr')).toHaveCount(4);
  expect(await eye(page)).toEqual([2, -3, 1]);
  await page
    .locator('#scene-file')
    .setInputFiles({ name: 'noeye.txt', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\n') });
  await expect(page.locator('#proj-message')).toContainText('noeye.txt: line 4: the scene has no "eye x y z" line');
  await expect(page.locator('#proj-message')).toContainText('plain numbers as 5.3 reads them');
  expect(await eye(page)).toEqual([2, -3, 1]);
});

test('finite but huge inputs: the link and the fields take coordinates within ±1e6, nothing on the page is NaN or Infinity', async ({
  page,
}) => {
  const clean = async (what: string) => {
    const text = await page.locator('.page').innerText();
    expect(text, what).not.toMatch(/\bNaN\b|Infinity|undefined/);
  };
  for (const q of [
    'eye=1e308,1e308,1e308',
    'eye=1e308,0,0',
    'gaze=-1e308,0,0',
    'poly=1e308,0,0,0,1,0,0,0,1',
    'eye=1e6,1e6,1e6&gaze=-1e6,-1e6,-1e6&extent=0.01',
    'eye=0,0,0&gaze=0,0,1&extent=0.01&poly=1e6,0,1e-300,0,1,1,1,0,1',
  ]) {
    await page.goto('about:blank');
    await page.goto(`#/projection?${q}`);
    await expect(page.locator('#H-value')).toBeVisible();
    await clean(q);
  }
  await page.goto('about:blank');
  await page.goto('#/projection?eye=1e308,0,0');
  await expect(page.locator('.notice', { hasText: 'beyond ±1e6' }).first()).toBeVisible();
  await page.goto('about:blank');
  await page.goto('#/projection');
  await page.locator('#eyex').fill('1e308');
  await expect(page.locator('#eyex')).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('#eyex')).toHaveAttribute('title', /1e6/);
  await expect(page.locator('#H-value')).toContainText('3.3166248'); // the eye stayed
  await clean('typed 1e308');
});

// --- a dropped OBJ kept across a reload; the keyboard; the scene file; the background reader and Cancel
test('#/projection: a malformed OBJ names its line and the previous body stays; the dropped body survives a reload; Reset brings the bundled one back', async ({
  page,
}) => {
  await expectDroppedObjKept(page, {
    route: 'projection',
    drop: '.drop-zone',
    status: '#proj-message',
    message: '#proj-message',
    loaded: 'tet.obj',
    bundled: null,
    key: 'show',
  });
});

test('#/projection: keyboard only, the eye orbits around the gaze and moves closer; focus is visible', async ({ page }) => {
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  await tabTo(page, '#proj-canvas');
  const ring = await page.evaluate(() => getComputedStyle(document.getElementById('proj-canvas')!.parentElement!).outlineStyle);
  expect(ring).toBe('solid');
  const before = await eye(page);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await eye(page)).join(',')).not.toBe(before.join(','));
  const after = await eye(page);
  expect(Math.hypot(...after)).toBeCloseTo(Math.sqrt(11), 5); // same distance from G
  expect(Math.atan2(after[1], after[0]) - Math.atan2(before[1], before[0])).toBeCloseTo((10 * Math.PI) / 180, 5);
  expect((await hashQuery(page)).get('eye')).toBe(after.join(','));
  await page.keyboard.press('+');
  await expect.poll(async () => Math.hypot(...(await eye(page)))).toBeCloseTo(Math.sqrt(11) * 0.9, 5);
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await expect.poll(async () => Math.hypot(...(await eye(page)))).toBeCloseTo(Math.sqrt(11) / 0.9, 4);
  expect(Number(await page.locator('#gl-distance').getAttribute('data-worst'))).toBeLessThan(0.5);
  // the WebGL view takes the same keys
  await tabTo(page, '#gl-canvas');
  const e1 = await eye(page);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await eye(page)).join(',')).not.toBe(e1.join(','));
});

test('save → open round trip: the #/projection scene file', async ({ page }) => {
  await page.goto('#/projection');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  await page.locator('#eyex').fill('2.5');
  await page.locator('#eyez').fill('-4');
  await expect.poll(async () => (await hashQuery(page)).get('eye')).toBe('2.5,1,-4');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#save-scene').click()]);
  expect(dl.suggestedFilename()).toBe('icg-scene.txt');
  const scene = readFileSync((await dl.path())!, 'utf8');
  expect(scene).toContain('eye 2.5 1 -4');
  expect(scene).toContain('v -0.5 -0.5 0');
  await page.locator('button[data-action="reset"]').click();
  await expect.poll(async () => (await hashQuery(page)).get('eye')).toBe(null);
  await page.locator('#scene-file').setInputFiles({ name: 'icg-scene.txt', mimeType: 'text/plain', buffer: Buffer.from(scene) });
  await expect.poll(async () => (await hashQuery(page)).get('eye')).toBe('2.5,1,-4');
  await expect(page.locator('#eyez')).toHaveValue('-4');
});

test('#/projection: a large OBJ shows "reading in the background" with Cancel; cancelling keeps the body and the tab responsive', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  // an 850 × 850 grid (49 MB, 1 441 602 triangles) made in the page and dropped as a File, as a user's
  // drop (setInputFiles would push the 33 MB through the DevTools protocol, which is slow here)
  const dt = await page.evaluateHandle((n) => {
    const lines: string[] = [];
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) lines.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} 0.${(i * j) % 997}`);
    for (let i = 0; i < n - 1; i++)
      for (let j = 0; j < n - 1; j++) {
        const a = i * n + j + 1;
        lines.push(`f ${a} ${a + 1} ${a + n}`, `f ${a + 1} ${a + n + 1} ${a + n}`);
      }
    const d = new DataTransfer();
    d.items.add(new File([lines.join('\n') + '\n'], 'big.obj', { type: 'text/plain' }));
    return d;
  }, 850);
  await page.dispatchEvent('.drop-zone', 'drop', { dataTransfer: dt });
  await expect(page.locator('.obj-busy')).toContainText('Reading big.obj');
  // the page answers while the worker reads: the Cancel button is pressed at once
  await page.locator('button[data-action="cancel-obj"]').click();
  await expect(page.locator('#proj-message')).toContainText('Reading big.obj was cancelled');
  await page.locator('#eyez').fill('4');
  await expect.poll(async () => (await hashQuery(page)).get('eye')).toBe('1,1,4');
  await expect(page.locator('.obj-busy')).toHaveCount(0);
  await expect(page.locator('#projected tr')).toHaveCount(9); // still the cube's 8 vertices
  expect((await hashQuery(page)).get('show')).toBe('cube');
});

// A link opened (or location.hash set) while a field has focus shows
// the link's values in the fields, draws them and keeps them.
test('#/projection: a link opened while the eye field has focus: the field, the drawing and the saved link follow it', async ({ page }) => {
  await page.goto('#/projection');
  await page.locator('#eyey').fill('2');
  await expect(page.locator('#H-value')).toContainText('3.7416574');
  await page.locator('#eyex').focus();
  await page.evaluate(() => (location.hash = '#/projection?eye=3,0,4&extent=3'));
  await expect(page.locator('#H-value')).toContainText('H = |O − G| = 5');
  await expect(page.locator('#eyex')).toHaveValue('3');
  await expect(page.locator('#eyez')).toHaveValue('4');
  await expect(page.locator('#extent')).toHaveValue('3');
  await expect.poll(() => page.evaluate(() => localStorage.getItem('icg-lab:v1:projection') ?? '')).toMatch(/eye=3(,|%2C)0(,|%2C)4/);
});

test('#/projection: after an orbit the eye fields show their whole values (9 digits of the distance), and the WebGL view shows its focus ring', async ({
  page,
}) => {
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 900 });
    await page.goto('#/projection?show=cube&eye=1,1,3');
    await expect(page.locator('#H-value')).toContainText('3.3166248');
    await tabTo(page, '#gl-canvas');
    const ring = await page.evaluate(() => getComputedStyle(document.getElementById('gl-canvas')!).outlineStyle);
    expect(ring, 'the WebGL view has a focus ring').toBe('solid');
    for (const k of ['ArrowRight', 'ArrowUp', 'ArrowRight', 'PageDown']) await page.keyboard.press(k);
    await expect.poll(async () => (await hashQuery(page)).get('eye')).not.toBe('1,1,3');
    const shown = await eye(page);
    expect(Math.hypot(...shown)).toBeCloseTo(Math.sqrt(11) / 0.9, 7);
    await expect(page.locator('#H-value')).toContainText(String(Number((Math.sqrt(11) / 0.9).toPrecision(8))));
    expect((await hashQuery(page)).get('eye')).toBe(shown.join(','));
    for (const id of ['eyex', 'eyey', 'eyez']) {
      const f = page.locator(`#${id}`);
      expect((await f.inputValue()).replace(/^-?0\.|[-.]/g, '').length, `${id} = ${await f.inputValue()}`).toBeLessThanOrEqual(9);
      const fits = await f.evaluate((e) => e.scrollWidth <= e.clientWidth);
      expect(fits, `${id} = ${await f.inputValue()} fits its field at ${width} px`).toBe(true);
    }
  }
});
