import { test, expect } from './fixtures.ts';
import { dropText, expectDroppedObjKept, tabTo } from './helpers.ts';
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { bezierPoint } from '../../src/geometry/bezier.ts';
import { DEFAULT_POINTS } from '../../src/labs/bezier/params.ts';

// The editor views map world units to CSS pixels at 30 px per unit: the top view shows
// x, y ∈ [−8, 8], the side view x ∈ [−8, 8], z ∈ [−3, 5] (see page.ts).
async function at(page: Page, view: 'top' | 'side', u: number, v: number): Promise<[number, number]> {
  await page.locator(`#${view}-view`).scrollIntoViewIfNeeded();
  const box = (await page.locator(`#${view}-view`).boundingBox())!;
  return [box.x + (u + 8) * 30, box.y + ((view === 'top' ? 8 : 5) - v) * 30];
}
async function drag(page: Page, view: 'top' | 'side', from: [number, number], to: [number, number]) {
  const [x0, y0] = await at(page, view, ...from),
    [x1, y1] = await at(page, view, ...to);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(x0 + ((x1 - x0) * k) / 8, y0 + ((y1 - y0) * k) / 8);
  await page.mouse.up();
}
/** The largest difference between the three methods as shown; NaN until it is shown. */
const maxDiff = async (page: Page) => {
  const text = await page.locator('#max-diff').textContent();
  return text ? Number(text) : NaN;
};
/** The t shown under the camera view. */
const tValue = async (page: Page) => Number(/t = ([\d.]+)/.exec((await page.locator('#t-value').textContent()) ?? '')?.[1]);
const degree = async (page: Page) => Number(/degree (\d+)/.exec((await page.locator('#degree').textContent()) ?? '')?.[1]);
/** The hash as the page wrote it (page.url() may lag behind history.replaceState). */
const hashQuery = async (page: Page) => new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? '');
const hashPoints = async (page: Page) => (await hashQuery(page)).get('pts') ?? '';

test('the default flight: the curve, the three methods agreeing, the cube seen from the start of the path', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn 4 of 12');
  await expect.poll(() => degree(page)).toBe(8);
  await expect.poll(() => maxDiff(page)).toBeLessThan(1e-12);
  for (const m of ['weights', 'casteljau']) {
    await page.getByLabel('method').selectOption(m);
    await expect.poll(async () => (await hashQuery(page)).get('method')).toBe(m); // the frame that saves it draws it
    await expect.poll(() => maxDiff(page)).toBeLessThan(1e-12);
  }
  await page.getByLabel('method').selectOption('bernstein');
  await expect(page.locator('#top-view')).toHaveScreenshot('top-default.png');
  await expect(page.locator('#side-view')).toHaveScreenshot('side-default.png');
  await expect(page.locator('#camera-view')).toHaveScreenshot('camera-default.png');
});

test('clicking adds control points; Delete removes the selected one', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  const before = await page.locator('#top-view').screenshot();
  await page.mouse.click(...(await at(page, 'top', 5, -6)));
  await page.mouse.click(...(await at(page, 'top', 6, 6)));
  await expect.poll(() => degree(page)).toBe(10);
  await expect.poll(async () => (await hashPoints(page)).split(';').slice(-2)).toEqual(['5,-6,1.4', '6,6,1.4']); // z of the last point
  await expect(page.locator('#selected-title')).toHaveText('point 10');
  expect((await page.locator('#top-view').screenshot()).equals(before)).toBe(false);
  await expect(page.locator('#top-view')).toHaveScreenshot('top-added.png');
  await page.keyboard.press('Delete');
  await expect.poll(() => degree(page)).toBe(9);
  await page.mouse.click(...(await at(page, 'top', 5, -6)));
  await expect(page.locator('#selected-title')).toHaveText('point 9');
  await page.keyboard.press('Backspace');
  await expect.poll(() => degree(page)).toBe(8);
  await expect.poll(async () => (await hashPoints(page)).split(';')).toHaveLength(9);
  // the arrow keys nudge the selected point in the focused view
  await page.mouse.click(...(await at(page, 'top', -7, 0)));
  await expect(page.locator('#selected-title')).toHaveText('point 4');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  await expect(page.locator('#px')).toHaveValue('-6');
  await expect(page.locator('#py')).toHaveValue('0.1');
  await expect.poll(async () => (await hashPoints(page)).split(';')[4]).toBe('-6,0.1,3');
});

test('dragging a point changes the curve; the side view and the fields edit its height', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  const before = await page.locator('#top-view').screenshot();
  await drag(page, 'top', [0, 6], [2, 4]);
  await expect(page.locator('#selected-title')).toHaveText('point 2');
  await expect(page.locator('#px')).toHaveValue('2');
  await expect(page.locator('#py')).toHaveValue('4');
  await expect.poll(async () => (await hashPoints(page)).split(';')[2]).toBe('2,4,3.5');
  expect((await page.locator('#top-view').screenshot()).equals(before)).toBe(false);
  await expect(page.locator('#top-view')).toHaveScreenshot('top-dragged.png');
  // the third coordinate: drag the same point down in the side view, then type it
  await drag(page, 'side', [2, 3.5], [2, 1]);
  await expect(page.locator('#pz')).toHaveValue('1');
  await expect(page.locator('#py')).toHaveValue('4');
  await page.locator('#pz').fill('-2.5');
  await expect.poll(async () => (await hashPoints(page)).split(';')[2]).toBe('2,4,-2.5');
  await expect(page.locator('#side-view')).toHaveScreenshot('side-dragged.png');
  await page.reload();
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await expect.poll(async () => (await hashPoints(page)).split(';')[2]).toBe('2,4,-2.5');
});

test('play and pause with a fake clock: t advances by speed × time, the eye follows the curve', async ({ page }) => {
  await page.clock.install({ time: 0 });
  await page.goto('#/bezier?speed=0.1');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page.clock.pauseAt(10_000); // from here time moves only by runFor
  await expect(page.locator('#t-value')).toHaveText('t = 0.000');
  await page.locator('#play').click();
  await expect(page.locator('#play')).toHaveText('Pause');
  await page.clock.runFor(3000);
  await page.locator('#play').click();
  await expect(page.locator('#play')).toHaveText('Play');
  await page.clock.runFor(100); // the link is written on the next animation frame
  await expect.poll(async () => (await hashQuery(page)).get('play')).toBe('0'); // that frame also drew the paused t
  const t = await tValue(page);
  expect(t).toBeGreaterThan(0.28); // 0.1 per second for 3 s, less the first frame (it only starts the clock)
  expect(t).toBeLessThanOrEqual(0.3);
  // The status names the eye at p(t) of the default curve.
  const tq = Number((await hashQuery(page)).get('t'));
  const eye = bezierPoint(DEFAULT_POINTS, tq).map((c) => String(Math.round(c * 1e4) / 1e4 + 0));
  await expect(page.locator('#camera-status')).toContainText(`eye (${eye.join(', ')})`);
  await page.clock.runFor(2000); // paused: nothing moves
  await expect(page.locator('#t-value')).toHaveText(`t = ${t.toFixed(3)}`);
  await expect(page.locator('#camera-view')).toHaveScreenshot('camera-paused.png');
  await expect(page.locator('#top-view')).toHaveScreenshot('top-paused.png');
});

test('dragging while playing reshapes the path live; play resumes; loop wraps t', async ({ page }) => {
  await page.clock.install({ time: 0 });
  await page.goto('#/bezier?speed=0.5&t=0.9');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page.clock.pauseAt(10_000);
  await page.locator('#play').click();
  await page.clock.runFor(400);
  await drag(page, 'top', [-7, 0], [-5, 1]);
  await page.clock.runFor(100);
  await expect.poll(async () => (await hashPoints(page)).split(';')[4]).toBe('-5,1,3');
  await expect(page.locator('#play')).toHaveText('Pause');
  await expect.poll(() => tValue(page)).toBeLessThan(0.9); // wrapped past 1
  await page.getByLabel('loop').uncheck();
  await page.clock.runFor(3000);
  await expect(page.locator('#play')).toHaveText('Play'); // without loop it stops at t = 1
  await expect(page.locator('#t-value')).toHaveText('t = 1.000');
});

test('the link reproduces the view: points, body, t, the gaze moving', async ({ page }) => {
  await page.goto('#/bezier?pts=4,0,1;0,4,2;-4,0,1&body=tetrahedron&t=0.5&moving=gaze&eye=6,-6,4');
  await expect(page.locator('#camera-status')).toContainText('tetrahedron');
  await expect(page.locator('#camera-status')).toContainText('eye (6, -6, 4)');
  await expect.poll(() => degree(page)).toBe(2);
  await expect(page.locator('#t')).toHaveValue('0.5');
  await expect(page.locator('#camera-view')).toHaveScreenshot('camera-gaze.png');
});

test('the point list: apply a typed list, and a bad line is reported with its number', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page.locator('#points-text').fill('# a cubic\nv 3 0 0\nv 0 3 1\n-3 0 2\nv 0 -3 0\n');
  await page.locator('#apply-points').click();
  await expect.poll(() => degree(page)).toBe(3);
  await expect.poll(() => hashPoints(page)).toBe('3,0,0;0,3,1;-3,0,2;0,-3,0');
  await page.locator('#points-text').fill('v 1 2 3\nv 4 five 6\n');
  await page.locator('#apply-points').click();
  await expect(page.locator('.notice.error')).toContainText('line 2');
  await expect.poll(() => degree(page)).toBe(3);
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('the point list: the red notice of a bad list goes away when a good list is applied, or a good file opened', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page.locator('#points-text').fill('v 1 2 3\nv 4 x 6\n');
  await page.locator('#apply-points').click();
  await expect(page.locator('.notice.error')).toHaveText(/line 2: .*"x" is not a number/);
  await page.locator('#points-text').fill('v 3 0 0\nv 0 3 1\nv -3 0 2\n');
  await page.locator('#apply-points').click();
  await expect(page.locator('#degree')).toContainText('degree 2');
  await expect(page.locator('.notice.error')).toHaveCount(0);
  await expect(page.locator('.notice')).toHaveCount(0);
  // the same for a point-list file: a broken one, then a good one
  await page
    .locator('#points input[type=file]')
    .setInputFiles({ name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from('v 1 2 3\nv 4 x 6\n') });
  await expect(page.locator('.notice.error')).toContainText('“bad.txt”: line 2');
  await page
    .locator('#points input[type=file]')
    .setInputFiles({ name: 'good.txt', mimeType: 'text/plain', buffer: Buffer.from('v 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\n') });
  await expect(page.locator('#degree')).toContainText('degree 3');
  await expect(page.locator('.notice.error')).toHaveCount(0);
});

test('opening files: a point list becomes the control polygon, an OBJ the body, a broken OBJ a message', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page
    .locator('#points input[type=file]')
    .setInputFiles({ name: 'path.txt', mimeType: 'text/plain', buffer: Buffer.from('# path\nv 3 0 1\nv 0 3 2\nv -3 0 1\n') });
  await expect(page.locator('#degree')).toContainText('degree 2');
  const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
  await page.locator('#flight input[type=file]').setInputFiles({ name: 'tet.obj', mimeType: 'text/plain', buffer: Buffer.from(obj) });
  await expect(page.locator('#camera-status')).toContainText('tet.obj');
  await expect(page.locator('#camera-status')).toContainText('of 4');
  await page
    .locator('#flight input[type=file]')
    .setInputFiles({ name: 'bad.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nf 1 2 x\n') });
  await expect(page.locator('.notice.error')).toContainText('line 2');
  await expect(page.locator('#camera-status')).toContainText('tet.obj'); // the previous body stays
});

test('finite but huge inputs: the eye, the gaze and the point fields take coordinates within ±1e6, nothing shows NaN or Infinity', async ({
  page,
}) => {
  const clean = async (what: string) => {
    const text = await page.locator('.page').innerText();
    expect(text, what).not.toMatch(/\bNaN\b|Infinity|undefined/);
  };
  for (const q of ['gaze=1e308,0,0', 'gaze=1e308,1e308,1e308', 'moving=gaze&eye=-1e308,0,0', 'eye=1e300,1e300,1e300&moving=gaze']) {
    await page.goto('about:blank');
    await page.goto(`#/bezier?${q}`);
    await expect(page.locator('#camera-status')).toContainText('H = ');
    await expect(page.locator('.notice', { hasText: 'beyond ±1e6' }).first()).toBeVisible();
    await clean(q);
  }
  await page.goto('about:blank');
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('H = ');
  const status = await page.locator('#camera-status').innerText();
  await page.locator('#gaze0').fill('1e308');
  await expect(page.locator('#gaze0')).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('#gaze0')).toHaveAttribute('title', /1e6|1000000/);
  await expect(page.locator('#camera-status')).toHaveText(status); // the gaze stayed
  await clean('typed gaze 1e308');
  // a control point's field, too
  await page.locator('#points-text').fill('0 0 0\n1 1 1\n');
  await page.locator('#apply-points').click();
  await page.locator('#top-view').click({ position: { x: 240, y: 240 } }); // selects the point at the origin
  await page.locator('#px').fill('1e308');
  await expect(page.locator('#px')).toHaveAttribute('aria-invalid', 'true');
  await clean('typed a control point 1e308');
});

// --- a dropped OBJ kept across a reload; the keyboard; the control points file
test('#/bezier: a malformed OBJ names its line and the previous body stays; the dropped body survives a reload; Reset brings the bundled one back', async ({
  page,
}) => {
  await expectDroppedObjKept(page, {
    route: 'bezier',
    drop: '#flight',
    status: '#camera-status',
    message: '.notice.error',
    loaded: 'tet.obj',
    bundled: 'cube',
    key: 'body',
  });
});

test('#/bezier: keyboard only, select, nudge, add at the cursor, remove, play / pause, Home / End', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  const pts = async () => (await hashQuery(page)).get('pts')!.split(';');
  const noCursor = await page.locator('#top-view').screenshot();
  await tabTo(page, '#top-view');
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
  await tabTo(page, '#side-view');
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

test('save → open round trip: the #/bezier control points', async ({ page }) => {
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

test('a link opened while a field has focus shows the link in the field, the views and the point list', async ({ page }) => {
  await page.goto('#/bezier');
  await expect(page.locator('#camera-status')).toContainText('faces drawn');
  await page.locator('#speed').focus();
  await page.evaluate(() => (location.hash = '#/bezier?speed=0.2&pts=1,0,0;0,1,0;-1,0,0&step=0.5'));
  await expect(page.locator('#speed')).toHaveValue('0.2');
  await expect(page.locator('#step')).toHaveValue('0.5');
  await expect(page.locator('#degree')).toContainText('3 control points, degree 2, 3 values of t');
  await expect(page.locator('#points-text')).toHaveValue('v 1 0 0\nv 0 1 0\nv -1 0 0\n');
});
