// The one comparison view (src/ui/comparison.ts) on every page with a WebGL side: ours, WebGL's
// and the difference, captioned; and a drag reads WebGL's pixels back only once the pointer rests.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { hashQuery } from './helpers.ts';

test.use({ viewport: { width: 1280, height: 1400 } });

/** Every gl.readPixels and every pointer move, as performance.now() times. */
const recordReadBacks = (page: Page) =>
  page.addInitScript(() => {
    const w = window as unknown as { readBacks: number[]; moves: number[] };
    w.readBacks = [];
    w.moves = [];
    const read = WebGL2RenderingContext.prototype.readPixels as (...a: unknown[]) => void;
    WebGL2RenderingContext.prototype.readPixels = function (this: WebGL2RenderingContext, ...a: unknown[]) {
      w.readBacks.push(performance.now());
      return read.apply(this, a);
    } as typeof WebGL2RenderingContext.prototype.readPixels;
    addEventListener('pointermove', () => w.moves.push(performance.now()), { capture: true });
  });

const times = (page: Page) =>
  page.evaluate(() => {
    const w = window as unknown as { readBacks: number[]; moves: number[] };
    return { readBacks: [...w.readBacks], moves: [...w.moves] };
  });

test('#/line: a drag of V2 reads WebGL back only once the pointer has rested, not on every move', async ({ page }) => {
  await recordReadBacks(page);
  await page.goto('#/line?x1=10&y1=10&x2=200&y2=100&zoom=2');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  const box = (await page.locator('#line-canvas').boundingBox())!;
  const at = (x: number, y: number): [number, number] => [box.x + (x + 0.5) * 2, box.y + (250 - y - 0.5) * 2];
  await page.mouse.move(...at(200, 100));
  const start = await page.evaluate(() => performance.now());
  await page.mouse.down();
  await page.mouse.move(...at(260, 140), { steps: 40 });
  const { readBacks, moves } = await times(page);
  await page.mouse.up();
  const during = readBacks.filter((t) => t > start);
  const dragMoves = moves.filter((t) => t > start);
  expect(dragMoves.length).toBeGreaterThanOrEqual(40);
  // each read-back in the drag came when the pointer had not moved for the rest time (150 ms)
  for (const t of during) {
    const lastMove = Math.max(start, ...dragMoves.filter((m) => m <= t));
    expect(t - lastMove, `a read-back ${(t - lastMove).toFixed(0)} ms after a move`).toBeGreaterThanOrEqual(140);
  }
  // after the release the comparison is there: WebGL still leaves out the end pixel
  await expect(page.locator('#line-x2')).toHaveValue('260');
  await expect(page.locator('#line-diff-count')).toHaveText('1');
  await expect(page.locator('#line-diff li')).toHaveText([/^\(260, 140\) only ours: the end pixel V2/]);
  expect((await times(page)).readBacks.length).toBeGreaterThan(readBacks.length);
});

for (const [route, ours] of [
  ['#/line', '#line-canvas'],
  ['#/polygon', '#poly-canvas'],
  ['#/projection', '#proj-canvas'],
  ['#/shading', '#shading-ours'],
]) {
  test(`${route}: ours, WebGL and the difference, each captioned`, async ({ page }) => {
    await page.goto(route);
    await expect(page.locator(ours)).toBeVisible();
    const words = page.locator('.cmp-figure figcaption .cmp-word');
    await expect(words).toHaveText(['ours', 'WebGL', 'difference']);
    await expect(page.locator('.cmp-figure canvas.gl')).toHaveCount(1);
    await expect(page.locator('.cmp-diff figcaption')).toContainText(/\d+ of \d+ pixels differ/);
  });
}

test('#/fractals: the shader comparison is the same view, ours in k colours beside WebGL and the difference', async ({ page }) => {
  await page.goto('#/fractals');
  await expect(page.locator('#gl-compare')).toHaveAttribute('data-differing', /^\d+$/, { timeout: 30_000 });
  const section = page.locator('#compare-section');
  await expect(section.locator('.cmp-figure figcaption .cmp-word')).toHaveText(['ours', 'WebGL', 'difference']);
  await expect(section.locator('canvas.gl')).toHaveCount(1);
  const differing = await page.locator('#gl-compare').getAttribute('data-differing');
  await expect(section.locator('.cmp-diff figcaption')).toContainText(`${differing} of`);
});

for (const [route, ours] of [
  ['#/projection', '#proj-canvas'],
  ['#/shading', '#shading-ours'],
]) {
  test(`${route}: the link's zoom and grid open the comparison zoomed, and the toolbar writes them back`, async ({ page }) => {
    await page.goto(`${route}?zoom=2&grid=1`);
    const canvas = page.locator(ours);
    const zoom = page.locator('.cmp-figure').first().locator('select.zoom');
    await expect(zoom).toHaveValue('2');
    await expect(page.locator('.cmp-figure').first().getByLabel('pixel grid')).toBeChecked();
    const size = await canvas.evaluate((c) => [(c as HTMLCanvasElement).width, c.getBoundingClientRect().width]);
    expect(size[1]).toBeCloseTo(2 * size[0], 0); // 2 CSS pixels a pixel
    await zoom.selectOption('1');
    await expect.poll(async () => (await hashQuery(page)).get('zoom')).toBe('1');
    await page.locator('.cmp-figure').first().getByLabel('pixel grid').uncheck();
    await zoom.selectOption('2');
    await expect.poll(async () => (await hashQuery(page)).get('zoom')).toBe('2');
    expect((await hashQuery(page)).get('grid')).toBe('0');
    // a link without them (here one with only gl) opens at the defaults: 1×, no grid
    await page.goto(`${route}?gl=1`);
    await expect(zoom).toHaveValue('1');
    await expect(page.locator('.cmp-figure').first().getByLabel('pixel grid')).not.toBeChecked();
  });
}
