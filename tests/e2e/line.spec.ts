import { test, expect } from './fixtures.ts';
import { expectTabReachesEveryControl, press, tabTo } from './helpers.ts';
import type { Page } from '@playwright/test';

const H = 250; // framebuffer height of #/line (y up)

// Tall enough that the whole canvas is in view: mouse events outside the viewport are lost.
test.use({ viewport: { width: 1280, height: 1400 } });

/** Viewport position of the centre of pixel (x, y) on the canvas. */
async function at(page: Page, x: number, y: number): Promise<[number, number]> {
  const box = (await page.locator('#line-canvas').boundingBox())!;
  const z = box.width / 400;
  return [box.x + (x + 0.5) * z, box.y + (H - y - 0.5) * z];
}
/** The RGB of canvas pixel (x, y), read back from the 2D canvas. */
const pixel = (page: Page, x: number, y: number) =>
  page.evaluate(
    ([x, y]) =>
      Array.from(
        (document.querySelector('#line-canvas') as HTMLCanvasElement)
          .getContext('2d')!
          .getImageData(x, 250 - 1 - y, 1, 1)
          .data.slice(0, 3),
      ),
    [x, y],
  );

test('drawing the example line (10,10) → (200,100) by mouse: 191 pixels, WebGL leaves out V2', async ({ page }) => {
  await page.goto('#/line?x1=300&y1=200&x2=320&y2=230');
  await expect(page.locator('#line-count')).toContainText('31 pixels');
  const [ax, ay] = await at(page, 10, 10),
    [bx, by] = await at(page, 200, 100);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move((ax + bx) / 2, (ay + by) / 2, { steps: 5 });
  await page.mouse.move(bx, by, { steps: 5 });
  await page.mouse.up();
  for (const [id, v] of [
    ['x1', '10'],
    ['y1', '10'],
    ['x2', '200'],
    ['y2', '100'],
  ])
    await expect(page.locator(`#line-${id}`)).toHaveValue(v);
  await expect(page.locator('#line-count')).toHaveText('Our line: 191 pixels (max(|dx|, |dy|) + 1 = 191)');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  await expect(page.locator('#line-diff li')).toHaveText(["(200, 100) only ours: the end pixel V2, which WebGL's line rule leaves out"]);
  // our line at the place, WebGL's read-back 20 pixels higher, without its last pixel
  expect(await pixel(page, 10, 10)).toEqual([20, 24, 30]);
  expect(await pixel(page, 200, 100)).toEqual([20, 24, 30]);
  expect(await pixel(page, 10, 30)).toEqual([36, 110, 235]);
  expect(await pixel(page, 199, 120)).toEqual([36, 110, 235]);
  expect(await pixel(page, 200, 120)).toEqual([255, 255, 255]);
  await expect(page.locator('#line-canvas')).toHaveScreenshot('line.png');
  // the link keeps the line
  await page.reload();
  await expect(page.locator('#line-x2')).toHaveValue('200');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
});

test('overlay mode marks the one differing pixel; a steep line going down differs at its upper end', async ({ page }) => {
  await page.goto('#/line');
  await page.locator('#line-view').selectOption('overlay');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  // the count is 1 in both views: the overlay is drawn in the next frame, so the pixels are polled
  await expect.poll(() => pixel(page, 200, 100)).toEqual([215, 30, 30]); // only ours
  await expect.poll(() => pixel(page, 100, 53)).toEqual([70, 70, 70]); // both
  await expect(page.locator('#line-canvas')).toHaveScreenshot('line-overlay.png');
  for (const [id, v] of [
    ['x1', '120'],
    ['y1', '200'],
    ['x2', '60'],
    ['y2', '20'],
  ])
    await page.locator(`#line-${id}`).fill(v);
  await expect(page.locator('#line-count')).toContainText('181 pixels');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  await expect(page.locator('#line-diff li')).toHaveText([/^\(120, 200\) only ours: the end pixel V1/]);
});

test('the floating-point procedure of 2.6.1 breaks on a steep line and says so', async ({ page }) => {
  await page.goto('#/line?x1=20&y1=20&x2=60&y2=200');
  await expect(page.locator('#line-warning')).toBeHidden();
  await page.locator('#line-algo').selectOption('float');
  await expect(page.locator('#line-warning')).toContainText('steeper than 45°');
  await expect(page.locator('#line-count')).toContainText('Our line: 41 pixels (max(|dx|, |dy|) + 1 = 181)');
  await expect.poll(async () => Number(await page.locator('#line-diff-count').textContent())).toBeGreaterThan(100);
  await page.locator('#line-algo').selectOption('integer');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
});

test('a bad link falls back to the defaults with a notice; a bad field is marked and ignored', async ({ page }) => {
  await page.goto('#/line?x1=abc&y2=9999&algo=magic');
  await expect(page.locator('.notice')).toHaveCount(3);
  await expect(page.locator('#line-count')).toContainText('191 pixels');
  await page.locator('#line-x1').fill('12.5');
  await expect(page.locator('#line-x1')).toHaveClass(/invalid/);
  await expect(page.locator('#line-count')).toContainText('191 pixels');
});

test('random lines: WebGL differs from ours in exactly one pixel, the end with the larger x (flat) or y (steep)', async ({ page }) => {
  await page.goto('#/line?view=overlay');
  let seed = 99;
  const rnd = (n: number) => (seed = (seed * 1103515245 + 12345) & 0x7fffffff) % n;
  for (let k = 0; k < 40; k++) {
    const x1 = rnd(400),
      y1 = rnd(230),
      x2 = rnd(400),
      y2 = k % 4 === 0 ? Math.min(229, y1 + Math.floor(Math.abs(x2 - x1) / 2)) : rnd(230); // some ties
    if (x1 === x2 && y1 === y2) continue;
    await page.evaluate((hh) => {
      location.hash = hh;
    }, `#/line?x1=${x1}&y1=${y1}&x2=${x2}&y2=${y2}&view=overlay`);
    const n = Math.max(Math.abs(x2 - x1), Math.abs(y2 - y1)) + 1;
    await expect(page.locator('#line-count')).toContainText(`= ${n})`);
    const flat = Math.abs(x2 - x1) >= Math.abs(y2 - y1);
    const [ex, ey] = flat ? (x1 > x2 ? [x1, y1] : [x2, y2]) : y1 > y2 ? [x1, y1] : [x2, y2];
    await expect(page.locator('#line-diff-count'), `(${x1},${y1}) → (${x2},${y2})`).toHaveText('1');
    await expect(page.locator('#line-diff li')).toHaveText([new RegExp(`^\\(${ex}, ${ey}\\) only ours: the end pixel`)]);
  }
});

// The zoom goes to 16× (as the help says), and a zoom change keeps the line in view.
test('zoom up to 16×: the line stays in view and the overlay is drawn where it is, at bounded memory', async ({ page }) => {
  await page.goto('#/line?x1=330&y1=10&x2=370&y2=30'); // a short line near the bottom right corner
  const zoom = page.locator('.canvas-view:has(#line-canvas) select.zoom');
  await expect(zoom.locator('option')).toHaveText(['1×', '2×', '3×', '4×', '6×', '8×', '12×', '16×']);
  const inView = async (x: number, y: number) => {
    const [cx, cy] = await at(page, x, y);
    const vp = page.viewportSize()!;
    const hit = await page.evaluate(
      ([cx, cy]) => {
        const e = document.elementFromPoint(cx, cy);
        return !!e && !!e.closest('.fb-stack');
      },
      [cx, cy],
    );
    return cx >= 0 && cy >= 0 && cx < vp.width && cy < vp.height && hit;
  };
  for (const z of ['8', '16', '4', '16']) {
    await zoom.selectOption(z);
    await expect(page).toHaveURL(new RegExp(`zoom=${z}`));
    expect((await inView(330, 10)) && (await inView(370, 30)) && (await inView(350, 20)), `the whole line is on screen at ${z}×`).toBe(
      true,
    );
    expect((await inView(330, 50)) && (await inView(370, 50)), `and WebGL's copy 20 pixels higher at ${z}×`).toBe(true);
  }
  // the overlay (the ideal line at ≥ 4×) is drawn at the visible place, and its backing store stays small
  const overlayAt = async (x: number, y: number) => {
    const [mx, my] = await at(page, x, y);
    return page.evaluate(
      ([x, y]) => {
        const c = document.querySelector('#line-canvas + canvas.fb-overlay') as HTMLCanvasElement;
        const r = c.getBoundingClientRect();
        const a = Array.from(
          c
            .getContext('2d')!
            .getImageData(Math.round(x - r.left) - 2, Math.round(y - r.top) - 2, 5, 5)
            .data.filter((_, i) => i % 4 === 3),
        );
        return { alpha: Math.max(...a), pixels: c.width * c.height };
      },
      [mx, my],
    );
  };
  const mid = await overlayAt(350, 20),
    off = await overlayAt(350, 12);
  expect(mid.pixels).toBeLessThanOrEqual(4096 * 4096);
  expect(mid.alpha, 'the ideal line is drawn in the overlay under the middle of the line').toBeGreaterThan(0);
  expect(off.alpha, 'and not beside it').toBe(0);
  // a pointer on the visible canvas still maps to the right pixel
  const [px, py] = await at(page, 340, 15);
  await page.mouse.move(px, py);
  await expect(page.locator('.canvas-view:has(#line-canvas) .coords')).toHaveText('x = 340, y = 15');
  // a line longer than the screen at 16×: its middle is brought to the centre of the view
  await page.goto('#/line?x1=10&y1=10&x2=390&y2=240&zoom=2');
  await zoom.selectOption('16');
  expect(await inView(200, 125), 'the middle of a long line is on screen at 16×').toBe(true);
});

// --- keyboard and accessibility (keys only, messages for values off the canvas)
test('#/line: the example line (10,10) → (200,100) with the keyboard only', async ({ page }) => {
  await page.goto('#/line?x1=300&y1=200&x2=320&y2=230');
  await expect(page.locator('#line-count')).toContainText('31 pixels');
  await tabTo(page, '#line-canvas');
  await page.keyboard.press('1'); // V1: (300, 200) → (10, 10)
  await press(page, 'Shift+ArrowLeft', 29);
  await press(page, 'Shift+ArrowDown', 19);
  await expect(page.locator('#line-x1')).toHaveValue('10');
  await expect(page.locator('#line-y1')).toHaveValue('10');
  await page.keyboard.press('2'); // V2: (320, 230) → (200, 100)
  await press(page, 'Shift+ArrowLeft', 12);
  await press(page, 'Shift+ArrowDown', 12);
  await press(page, 'ArrowDown', 11);
  await press(page, 'ArrowUp', 1);
  for (const [id, v] of [
    ['x1', '10'],
    ['y1', '10'],
    ['x2', '200'],
    ['y2', '100'],
  ])
    await expect(page.locator(`#line-${id}`)).toHaveValue(v);
  await expect(page.locator('#line-count')).toHaveText('Our line: 191 pixels (max(|dx|, |dy|) + 1 = 191)');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  expect(await pixel(page, 200, 100)).toEqual([20, 24, 30]);
  // Space toggles the end point the arrows move; the edge of the canvas stops them
  await page.keyboard.press(' ');
  await press(page, 'Shift+ArrowLeft', 3);
  await expect(page.locator('#line-x1')).toHaveValue('0');
  await expect(page.locator('#line-x2')).toHaveValue('200');
  await expect(page.locator('.canvas-view .coords').first()).toHaveText('V1 = (0, 10)');
  await expect.poll(() => page.url()).toContain('x1=0');
});

test('#/line: an end point off the canvas is refused with a message, the line stays', async ({ page }) => {
  await page.goto('#/line');
  await page.locator('#line-x2').fill('400');
  await expect(page.locator('#line-limit')).toHaveText(
    'x2: must be in [0, 399] (the canvas is 400 × 250 pixels); the line keeps its last valid end points.',
  );
  await expect(page.locator('#line-x2')).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('#line-count')).toContainText('191 pixels');
  await page.locator('#line-x2').fill('399');
  await expect(page.locator('#line-limit')).toBeHidden();
  await expect(page.locator('#line-count')).toContainText('390 pixels');
});

test('#/line: Tab reaches every control of the page, each with a visible focus', async ({ page }) => {
  await page.goto('#/line');
  await page.locator('main h1, h1').first().waitFor();
  await expectTabReachesEveryControl(page, { atLeast: 5, extraTabs: 10 });
});

// A link pasted (or location.hash set) while a field has focus must not leave that field showing
// the old value while the drawing uses the new one, with no notice and no save.
test('a link opened while a field has focus: the field shows the link, the notice says so, the link is kept', async ({ page }) => {
  await page.goto('#/line');
  await page.locator('#line-x1').fill('77');
  await expect(page).toHaveURL(/x1=77/);
  await page.locator('#line-x1').focus();
  await page.evaluate(() => (location.hash = '#/line?x1=33&y1=10&x2=200&y2=100'));
  await expect(page.locator('#line-x1')).toHaveValue('33');
  await expect(page.locator('#line-count')).toContainText('168 pixels');
  await expect(page.locator('.notices')).toContainText('link you opened');
  await expect.poll(() => page.evaluate(() => localStorage.getItem('icg-lab:v1:line') ?? '')).toContain('x1=33');
});

test('a pointercancel mid-drag ends the drag like pointerup: the end point stays where it was, the link keeps it', async ({ page }) => {
  await page.goto('#/line?x1=10&y1=10&x2=200&y2=100');
  await expect(page.locator('#line-x2')).toHaveValue('200');
  const [ax, ay] = await at(page, 200, 100),
    [bx, by] = await at(page, 150, 60),
    [cx, cy] = await at(page, 100, 30);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, { steps: 5 });
  await expect(page.locator('#line-x2')).toHaveValue('150');
  // the browser takes the gesture over (as it does when a touch turns into a scroll)
  await page.locator('#line-canvas').dispatchEvent('pointercancel', { pointerId: 1, pointerType: 'mouse', isPrimary: true });
  await page.mouse.move(cx, cy, { steps: 5 });
  await page.mouse.up();
  await expect(page.locator('#line-x2')).toHaveValue('150');
  await expect(page.locator('#line-y2')).toHaveValue('60');
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('x2=150');
});
