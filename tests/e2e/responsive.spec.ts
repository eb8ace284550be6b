// Pages on a phone (390 × 844) and a tablet (768 × 1024), touch screens both: no route scrolls
// sideways, every page's main canvases are wholly on screen (scaled to the width they have, the
// framebuffer keeping its size), the sticky bars take one line, and touch drives the canvases
// (a tap adds a polygon vertex at the pixel under the finger, a drag moves #/line's V2).
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';

/** Each route and the canvases a user works on there (all of them must be wholly in view). */
const ROUTES: [string, string[]][] = [
  ['#/', ['.card canvas >> nth=0']],
  ['#/vectors', ['canvas.triangle-view']],
  ['#/line', ['#line-canvas']],
  ['#/polygon', ['#poly-canvas']],
  ['#/body', ['#body-canvas']],
  ['#/projection', ['#proj-canvas']],
  ['#/bezier', ['#top-view', '#side-view', '#camera-view']],
  ['#/shading', ['#shading-ours']],
  ['#/fractals', ['canvas.fractal-canvas >> nth=0', 'canvas.fractal-canvas >> nth=1']],
];
const SIZES = [
  { width: 390, height: 844 },
  { width: 768, height: 1024 },
];
/** One line of a bar: a 14 px link with its padding and border (the desktop nav is 41 px). */
const ONE_LINE = 56;

/** The document's width, and the window's: with isMobile a wider page would widen the layout viewport. */
const widths = (page: Page) => page.evaluate(() => ({ doc: document.documentElement.scrollWidth, inner: innerWidth }));

/** Heights of the elements that stay stuck to the top of the window while the page is scrolled. */
const stuckBars = (page: Page) =>
  page.evaluate(() => {
    const bars: { what: string; height: number }[] = [];
    for (const el of document.querySelectorAll<HTMLElement>('body *')) {
      const pos = getComputedStyle(el).position;
      if (pos !== 'sticky' && pos !== 'fixed') continue;
      // a table's sticky head inside its own scroll box stays in that box
      let boxed = false;
      for (let a = el.parentElement; a && a !== document.body; a = a.parentElement)
        if (/(auto|scroll)/.test(getComputedStyle(a).overflowY)) boxed = true;
      const r = el.getBoundingClientRect();
      if (boxed || r.height === 0 || r.bottom <= 0 || r.top >= innerHeight || r.top > 200) continue;
      bars.push({ what: `${el.tagName.toLowerCase()}.${el.className}`, height: Math.round(r.height) });
    }
    return bars;
  });

type TouchType = 'touchStart' | 'touchMove' | 'touchEnd';

/** The Mandelbrot view's u range from the link. */
const mandelU = (page: Page) => {
  const m = /[?&]mu=([^&]*)/.exec(decodeURIComponent(page.url()));
  return m ? m[1].split(',').map(Number) : [-1.5, 0.5];
};

/** Where pixel (x, y) (window coordinates, y up) of a W × H canvas is on the screen. */
async function screenOf(page: Page, sel: string, W: number, H: number, x: number, y: number): Promise<[number, number]> {
  const b = (await page.locator(sel).boundingBox())!;
  return [b.x + ((x + 0.5) * b.width) / W, b.y + ((H - y - 0.5) * b.height) / H];
}

for (const size of SIZES) {
  test.describe(`${size.width} × ${size.height}, touch`, () => {
    test.use({ viewport: size, hasTouch: true, isMobile: true });

    for (const [route, canvases] of ROUTES) {
      test(`${route}: no sideways scrolling, its canvases wholly in view`, async ({ page }) => {
        await page.goto(route);
        for (const sel of canvases) await expect(page.locator(sel)).toBeVisible();
        await page.waitForTimeout(300); // late layout: the fractals' tiles, the WebGL notice
        const w = await widths(page);
        expect(w.doc, `${route}: the page's width`).toBeLessThanOrEqual(size.width);
        expect(w.inner).toBe(size.width);
        for (const sel of canvases) {
          const c = page.locator(sel);
          const b = (await c.boundingBox())!;
          expect(b.x, `${sel}: left edge`).toBeGreaterThanOrEqual(0);
          expect(b.x + b.width, `${sel}: right edge`).toBeLessThanOrEqual(size.width);
          await c.evaluate((el) => el.scrollIntoView({ block: 'end' }));
          const v = (await c.boundingBox())!;
          const top = await page.evaluate(() => document.querySelector('header')!.getBoundingClientRect().bottom);
          expect(v.y, `${sel}: below the header when scrolled into view`).toBeGreaterThanOrEqual(top - 0.5);
          expect(v.y + v.height, `${sel}: bottom edge`).toBeLessThanOrEqual(size.height + 0.5);
          const shown = await c.evaluate((el) => {
            const r = el.getBoundingClientRect();
            const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
            return hit === el || !!hit?.closest('.fb-stack')?.contains(el);
          });
          expect(shown, `${sel}: not covered by anything`).toBe(true);
        }
      });
    }

    test('the nav and #/line step panel take one line while the page is scrolled', async ({ page }) => {
      for (const route of ['#/line', '#/polygon', '#/fractals']) {
        await page.goto(route);
        await expect(page.locator('main canvas').first()).toBeVisible();
        await page.evaluate(() => scrollTo(0, 700));
        await page.waitForTimeout(100);
        const bars = await stuckBars(page);
        expect(bars.length, `${route}: the header stays`).toBeGreaterThan(0);
        for (const b of bars) expect(b.height, `${route}: ${b.what}`).toBeLessThanOrEqual(ONE_LINE);
        const active = (await page.locator('.labs-nav a.active').boundingBox())!;
        expect(active.x, `${route}: the current lab's link is on screen`).toBeGreaterThanOrEqual(0);
        expect(active.x + active.width).toBeLessThanOrEqual(size.width);
      }
    });

    test('#/line at 4×: the pixels keep their zoom and scroll inside their own box, the page does not', async ({ page }) => {
      await page.goto('#/line?zoom=4');
      const c = page.locator('#line-canvas');
      await expect(c).toBeVisible();
      const m = await c.evaluate((el: HTMLCanvasElement) => {
        const box = el.closest('.fb-stack')!;
        return {
          css: el.getBoundingClientRect().width,
          fb: el.width,
          right: box.getBoundingClientRect().right,
          scrolls: box.scrollWidth > box.clientWidth,
        };
      });
      expect(m).toEqual({ css: 1600, fb: 400, right: m.right, scrolls: true });
      expect(m.right).toBeLessThanOrEqual(size.width);
      expect((await widths(page)).doc).toBeLessThanOrEqual(size.width);
    });

    test('#/polygon: a tap adds the vertex at the pixel under the finger, the canvas scaled to fit', async ({ page }) => {
      await page.goto('#/polygon?pts=&closed=0');
      const c = page.locator('#poly-canvas');
      await c.evaluate((el) => el.scrollIntoView({ block: 'end' }));
      const scale = await c.evaluate((el: HTMLCanvasElement) => ({ css: el.getBoundingClientRect().width, fb: el.width }));
      expect(scale.fb, 'the framebuffer keeps its size').toBe(360);
      expect(scale.css).toBeLessThanOrEqual(size.width);
      // a pixel near the right edge: off screen when the canvas is cropped rather than scaled
      for (const [x, y] of [
        [340, 300],
        [25, 40],
      ] as const) {
        const [sx, sy] = await screenOf(page, '#poly-canvas', 360, 380, x, y);
        expect(sx).toBeLessThan(size.width);
        await page.touchscreen.tap(sx, sy);
      }
      await expect(page.locator('#poly-vertices')).toHaveValue('340,300 25,40');
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(size.width);
    });

    test('#/line: a touch drag moves V2 to the pixel where the finger is lifted', async ({ page }) => {
      await page.goto('#/line?x1=10&y1=10&x2=380&y2=200');
      const c = page.locator('#line-canvas');
      await c.evaluate((el) => el.scrollIntoView({ block: 'end' }));
      const [fx, fy] = await screenOf(page, '#line-canvas', 400, 250, 380, 200);
      const [tx, ty] = await screenOf(page, '#line-canvas', 400, 250, 300, 60);
      expect(fx, 'V2 is on screen').toBeLessThan(size.width);
      const cdp = await page.context().newCDPSession(page);
      const touch = (type: TouchType, x: number, y: number) =>
        cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
      await touch('touchStart', fx, fy);
      for (let k = 1; k <= 8; k++) await touch('touchMove', fx + ((tx - fx) * k) / 8, fy + ((ty - fy) * k) / 8);
      await touch('touchEnd', tx, ty);
      await expect(page).toHaveURL(/x2=300&y2=60/);
      await expect(page).toHaveURL(/x1=10&y1=10/);
    });

    test('#/fractals: two fingers spread apart zoom the Mandelbrot view in about the point between them', async ({ page }) => {
      await page.goto('#/fractals');
      const c = page.locator('canvas.fractal-canvas').first();
      await expect(c).toBeVisible();
      await c.evaluate((el) => el.scrollIntoView({ block: 'center' }));
      const b = (await c.boundingBox())!;
      const [cx, cy] = [b.x + b.width / 2, b.y + b.height / 2];
      expect(cx + b.width / 4, 'the canvas is on screen').toBeLessThan(size.width);
      const [u0, u1] = mandelU(page);
      const cdp = await page.context().newCDPSession(page);
      const two = (type: TouchType, d: number) =>
        cdp.send('Input.dispatchTouchEvent', {
          type,
          touchPoints:
            type === 'touchEnd'
              ? []
              : [
                  { x: cx - d, y: cy, id: 1 },
                  { x: cx + d, y: cy, id: 2 },
                ],
        });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: cx - 20, y: cy, id: 1 }] });
      await two('touchStart', 20);
      for (let k = 1; k <= 8; k++) {
        await two('touchMove', 20 + k * 5); // 40 px apart to 120 px: three times closer
        await page.waitForTimeout(30);
      }
      await two('touchEnd', 60);
      await expect.poll(() => mandelU(page)[1] - mandelU(page)[0]).toBeLessThan(((u1 - u0) / 3) * 1.1);
      const [v0, v1] = mandelU(page);
      expect(v1 - v0).toBeGreaterThan(((u1 - u0) / 3) * 0.9);
      // about the middle: the centre stays where it was
      expect(Math.abs((v0 + v1) / 2 - (u0 + u1) / 2)).toBeLessThan((u1 - u0) * 0.02);
    });
  });
}
