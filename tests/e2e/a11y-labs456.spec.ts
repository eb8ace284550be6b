// Labs 4–6 (#/body, #/projection, #/bezier): nothing lost, nothing broken, keyboard only.
// A malformed OBJ names its line and keeps the previous body; a dropped OBJ survives a reload
// (IndexedDB) and Reset brings the bundled body back; a large OBJ is read by the worker; the eye
// orbits and the control polygon is edited with the keyboard alone; the scene and the control
// points are saved as text files and opened again.
import { test, expect } from './fixtures.ts';
import { dropText, TET, BROKEN } from './helpers.ts';
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';

/** Presses Tab until the element with this id has the focus (keyboard only, as a user would). */
async function tabTo(page: Page, id: string) {
  for (let i = 0; i < 120; i++) {
    if ((await page.evaluate(() => document.activeElement?.id ?? '')) === id) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached #${id}`);
}
const hashQuery = async (page: Page) => new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? '');
/** The eye as the page shows it in its fields (the link omits it while it is the default). */
const eye = async (page: Page) => Promise.all(['x', 'y', 'z'].map(async (c) => Number(await page.locator(`#eye${c}`).inputValue())));

const pages = [
  {
    route: 'body',
    drop: '.drop-zone',
    status: '#body-status',
    message: '#body-message',
    loaded: 'tet.obj: 4 vertices',
    bundled: '8 vertices',
    key: 'body',
  },
  {
    route: 'projection',
    drop: '.drop-zone',
    status: '#proj-message',
    message: '#proj-message',
    loaded: 'tet.obj',
    bundled: null,
    key: 'show',
  },
  { route: 'bezier', drop: '#flight', status: '#camera-status', message: '.notice.error', loaded: 'tet.obj', bundled: 'cube', key: 'body' },
];

for (const pg of pages) {
  test(`#/${pg.route}: a malformed OBJ names its line and the previous body stays; the dropped body survives a reload; Reset brings the bundled one back`, async ({
    page,
  }) => {
    await page.goto(`#/${pg.route}`);
    if (pg.route === 'projection') await page.locator('#show-select').selectOption('cube');
    await dropText(page, pg.drop, 'tet.obj', TET);
    await expect(page.locator(pg.status)).toContainText(pg.loaded);
    await expect.poll(async () => (await hashQuery(page)).get(pg.key)).toBe('file');
    await dropText(page, pg.drop, 'broken.obj', BROKEN);
    await expect(page.locator(pg.message)).toContainText('broken.obj: line 5: vertex index 9 is out of range');
    if (pg.route === 'projection')
      await expect(page.locator('#projected tr')).toHaveCount(5); // 4 vertices of the tetrahedron
    else await expect(page.locator(pg.status)).toContainText(pg.loaded);
    // a reload restores the dropped file from IndexedDB
    await page.waitForTimeout(300); // the save to IndexedDB is asynchronous
    await page.reload();
    await expect(page.locator(pg.status)).toContainText('tet.obj');
    await expect(page.locator(pg.status)).toContainText(
      pg.route === 'bezier' ? 'kept in this browser' : pg.route === 'body' ? '4 vertices' : 'kept in this browser',
    );
    if (pg.route === 'projection') await expect(page.locator('#projected tr')).toHaveCount(5);
    await expect(page.locator('body')).not.toContainText('NaN');
    // Reset to the assignment's example: the bundled default again
    await page.locator('button[data-action="reset"]').click();
    await expect.poll(async () => (await hashQuery(page)).get(pg.key)).not.toBe('file');
    if (pg.bundled) await expect(page.locator(pg.status)).toContainText(pg.bundled);
    else await expect(page.locator('#projected tr')).toHaveCount(5); // the default square: 4 vertices
    await expect(page.locator(pg.status)).not.toContainText('tet.obj');
  });
}

test('#/body: a 2 MB OBJ is read by the background worker (the CSP allows it); the keys move V', async ({ page }) => {
  const n = 180,
    lines: string[] = [];
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) lines.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(((i * j) % 7) / 7).toFixed(6)}`);
  for (let i = 0; i < n - 1; i++)
    for (let j = 0; j < n - 1; j++) {
      const a = i * n + j + 1;
      lines.push(`f ${a} ${a + 1} ${a + n}`, `f ${a + 1} ${a + n + 1} ${a + n}`);
    }
  const text = lines.join('\n') + '\n';
  expect(text.length).toBeGreaterThan(1024 * 1024);
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await page.locator('#obj-file').setInputFiles({ name: 'grid.obj', mimeType: 'text/plain', buffer: Buffer.from(text) });
  await expect(page.locator('#body-status')).toContainText(`grid.obj: ${n * n} vertices, ${2 * (n - 1) * (n - 1)} faces`, {
    timeout: 30_000,
  });
  // the keyboard on the drawing: arrows move V in the drawn plane, Page Up along z, Home back to the centre
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await tabTo(page, 'body-canvas');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('PageUp');
  await expect(page.locator('#body-verdict')).toContainText('V = (0.51, 0.6, 0.51)');
  expect((await hashQuery(page)).get('test')).toBe('0.51,0.6,0.51');
  for (let i = 0; i < 6; i++) await page.keyboard.press('Shift+ArrowRight');
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', 'outside');
  await page.keyboard.press('Home');
  await expect(page.locator('#body-verdict')).toContainText('V = (0.5, 0.5, 0.5)');
});

test('#/projection: keyboard only, the eye orbits around the gaze and moves closer; focus is visible', async ({ page }) => {
  await page.goto('#/projection?show=cube');
  await expect(page.locator('#H-value')).toContainText('3.3166248');
  await tabTo(page, 'proj-canvas');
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
  await tabTo(page, 'gl-canvas');
  const e1 = await eye(page);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await eye(page)).join(',')).not.toBe(e1.join(','));
});

test('#/bezier: keyboard only, select, nudge, add at the cursor, remove, play / pause, Home / End', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  const pts = async () => (await hashQuery(page)).get('pts')!.split(';');
  const noCursor = await page.locator('#top-view').screenshot();
  await tabTo(page, 'top-view');
  // the keyboard cursor is drawn only while the view has keyboard focus
  expect((await page.locator('#top-view').screenshot()).equals(noCursor)).toBe(false);
  await page.keyboard.press(']');
  await expect(page.locator('#selected-title')).toHaveText('point 0');
  await page.keyboard.press(']');
  await expect(page.locator('#selected-title')).toHaveText('point 1');
  await page.keyboard.press('[');
  await page.keyboard.press('[');
  await expect(page.locator('#selected-title')).toHaveText('point 8');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Shift+ArrowDown');
  await expect.poll(async () => (await pts())[8]).toBe('3.4,-1,1.4');
  await page.keyboard.press('Escape');
  await expect(page.locator('#selected-title')).toContainText('no point selected');
  // the cursor starts at the last selected point's place; move it and add a point there
  for (let i = 0; i < 2; i++) await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('Enter');
  await expect(page.locator('#degree')).toContainText('10 control points');
  await expect.poll(async () => (await pts())[9]).toBe('3.4,1,1.4');
  await expect(page.locator('#selected-title')).toHaveText('point 9');
  await page.keyboard.press('Delete');
  await expect(page.locator('#degree')).toContainText('9 control points');
  // the side view nudges the height
  await tabTo(page, 'side-view');
  await page.keyboard.press(']');
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await pts())[0]).toBe('3.5,0,1.5');
  // t and the flight
  await page.keyboard.press('End');
  await expect(page.locator('#t-value')).toHaveText('t = 1.000');
  await page.keyboard.press('Home');
  await expect(page.locator('#t-value')).toHaveText('t = 0.000');
  await page.keyboard.press(' ');
  await expect(page.locator('#play')).toHaveText('Pause');
  await page.keyboard.press(' ');
  await expect(page.locator('#play')).toHaveText('Play');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('save → open round trips: the #/projection scene file and the #/bezier control points', async ({ page }) => {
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

  await page.goto('#/bezier?pts=1,2,3;4,5.25,6;-7,8,0.5');
  await expect(page.locator('#degree')).toContainText('degree 2');
  const [dl2] = await Promise.all([page.waitForEvent('download'), page.locator('#save-points').click()]);
  expect(dl2.suggestedFilename()).toBe('icg-control-points.txt');
  const list = readFileSync((await dl2.path())!, 'utf8');
  expect(list).toContain('v 4 5.25 6');
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#degree')).toContainText('degree 8');
  await page
    .locator('#points input[type=file]')
    .setInputFiles({ name: 'icg-control-points.txt', mimeType: 'text/plain', buffer: Buffer.from(list) });
  await expect(page.locator('#degree')).toContainText('degree 2');
  expect((await hashQuery(page)).get('pts')).toBe('1,2,3;4,5.25,6;-7,8,0.5');
  // and dropped on the editor
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#degree')).toContainText('degree 8');
  await dropText(page, '#editor', 'icg-control-points.txt', list);
  await expect(page.locator('#degree')).toContainText('degree 2');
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
