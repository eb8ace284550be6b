// The body source of labs 4–7 (src/ui/body-source.ts) and its up axis: a y-up OBJ file (a tall
// box, 0.2 × 1 × 0.2 along y) opened on #/body, #/projection, #/bezier and #/shading stands upright (its
// drawing is taller than wide) with up = y, the default for an opened file, and lies with up = z;
// the link and the exported state carry `up`, and a reload brings the file back turned as it was.
import { test, expect } from './fixtures.ts';
import { dropText } from './helpers.ts';
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';

const TALL_BOX_Y_UP =
  'v 0 0 0\nv 0.2 0 0\nv 0.2 0 0.2\nv 0 0 0.2\nv 0 1 0\nv 0.2 1 0\nv 0.2 1 0.2\nv 0 1 0.2\n' +
  'f 1 2 3\nf 1 3 4\nf 5 8 7\nf 5 7 6\nf 1 5 6\nf 1 6 2\nf 2 6 7\nf 2 7 3\nf 3 7 8\nf 3 8 4\nf 4 8 5\nf 4 5 1\n';

const hashQuery = async (page: Page) => new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1] ?? '');

/** Width and height of the box around the pixels of a 2D canvas in the colour `ink` (null: all that differ from the corner, the background). */
const extent = (page: Page, selector: string, ink: number[] | null) =>
  page.locator(selector).evaluate((c: HTMLCanvasElement, ink) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const bg = [d[0], d[1], d[2]];
    let x0 = Infinity,
      x1 = -1,
      y0 = Infinity,
      y1 = -1;
    for (let y = 0; y < c.height; y++)
      for (let x = 0; x < c.width; x++) {
        const i = (y * c.width + x) * 4;
        const diff = (q: number[]) => Math.abs(d[i] - q[0]) + Math.abs(d[i + 1] - q[1]) + Math.abs(d[i + 2] - q[2]);
        if (ink ? diff(ink) > 40 : diff(bg) < 40) continue;
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y);
      }
    return { w: x1 - x0 + 1, h: y1 - y0 + 1 };
  }, ink);

const pages = [
  // #/body's drawing seen from the eye, its direction along +x a little above (the scene's z up on screen)
  {
    route: 'body',
    link: 'eye=4,0,0.5',
    drop: '.drop-zone',
    canvas: '#body-canvas',
    select: '#body-select',
    ink: [36, 88, 198], // the edges, not V's mark
    key: 'body',
    up: '#body-up',
  },
  // the eye looks along −x from a little above, so the scene's z is up on screen
  {
    route: 'projection',
    link: 'eye=4,0,0.5&gaze=0,0,0&norm=1',
    drop: '.drop-zone',
    canvas: '#proj-canvas',
    select: '#show-select',
    ink: [36, 88, 198], // the body's lines, not the axes
    key: 'show',
    up: '#projection-up',
  },
  // one control point twice: the eye stays at (4, 0, 0.5) and looks at the body's centre
  {
    route: 'bezier',
    link: 'pts=4,0,0.5;4,0,0.5',
    drop: '#flight',
    canvas: '#camera-view',
    select: '#flight select[aria-label="body"]',
    ink: [125, 224, 160],
    key: 'body',
    up: '#bezier-up',
  },
  {
    route: 'shading',
    link: 'eye=4,0,0.5&gaze=0,0,0&mode=flat',
    drop: '.shading-page .drop-zone',
    canvas: '#shading-ours',
    select: '#shading-body',
    ink: null,
    key: 'body',
    up: '#shading-up',
  },
];

for (const pg of pages) {
  test(`#/${pg.route}: a y-up OBJ stands upright when opened (up=y in the link and the exported state), lies with up=z, and comes back turned after a reload`, async ({
    page,
  }, info) => {
    await page.goto(`#/${pg.route}?${pg.link}`);
    await page.waitForTimeout(500);
    await dropText(page, pg.drop, 'tall.obj', TALL_BOX_Y_UP);
    await expect.poll(async () => (await hashQuery(page)).get(pg.key)).toBe('file');
    expect((await hashQuery(page)).get('up')).toBe('y');
    await expect(page.locator(pg.up)).toHaveValue('y');
    await expect
      .poll(
        async () => {
          const e = await extent(page, pg.canvas, pg.ink);
          return e.h > 2 * e.w;
        },
        { message: 'upright: taller than wide' },
      )
      .toBe(true);
    // the exported state carries the up axis
    const download = page.waitForEvent('download');
    await page.locator('button[data-action="export"]').click();
    const file = info.outputPath('state.json');
    await (await download).saveAs(file);
    expect(JSON.parse(readFileSync(file, 'utf8')).params).toMatchObject({ [pg.key]: 'file', up: 'y' });
    // the assignment's z up: the same file lies on its side
    await page.locator(pg.up).selectOption('z');
    await expect.poll(async () => (await hashQuery(page)).get('up') ?? 'z').toBe('z');
    await expect
      .poll(
        async () => {
          const e = await extent(page, pg.canvas, pg.ink);
          return e.w > 2 * e.h;
        },
        { message: 'lying: wider than tall' },
      )
      .toBe(true);
    // up=y again, then a reload: the kept file is shown turned as the link says
    await page.locator(pg.up).selectOption('y');
    await expect.poll(async () => (await hashQuery(page)).get('up')).toBe('y');
    await page.waitForTimeout(300); // the save to IndexedDB is asynchronous
    await page.reload();
    await expect(page.locator(pg.up)).toHaveValue('y');
    await expect
      .poll(async () => {
        const e = await extent(page, pg.canvas, pg.ink);
        return e.h > 2 * e.w;
      })
      .toBe(true);
    // a bundled body comes with the assignment's z up
    await page.locator(pg.select).selectOption('cube');
    await expect.poll(async () => (await hashQuery(page)).get(pg.key)).toBe('cube');
    expect((await hashQuery(page)).get('up') ?? 'z').toBe('z');
    await expect(page.locator(pg.up)).toHaveValue('z');
  });
}

test('#/body: an opened file starts y-up, its box turned; an old link with body=file and no up shows the kept file as it is (z)', async ({
  page,
}) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await dropText(page, '.drop-zone', 'tall.obj', TALL_BOX_Y_UP);
  await expect(page.locator('#body-status')).toContainText('tall.obj: 8 vertices, 12 faces');
  expect((await hashQuery(page)).get('up')).toBe('y');
  await expect(page.locator('tr[data-key="size"]')).toContainText('(0.2, 0.2, 1)');
  await page.locator('#body-up').selectOption('z');
  await expect(page.locator('tr[data-key="size"]')).toContainText('(0.2, 1, 0.2)');
  await page.locator('#body-up').selectOption('y');
  await expect(page.locator('tr[data-key="size"]')).toContainText('(0.2, 0.2, 1)');
  await page.waitForTimeout(300);
  // a link from before the up axis: body=file without up keeps that link's picture, the file as read
  await page.goto('#/body?body=file');
  await page.reload();
  await expect(page.locator('#body-status')).toContainText('tall.obj');
  await expect(page.locator('tr[data-key="size"]')).toContainText('(0.2, 1, 0.2)');
  await expect(page.locator('#body-up')).toHaveValue('z');
  await expect(page.locator('#body-select option[value="file"]')).toHaveText('your file: tall.obj');
});
