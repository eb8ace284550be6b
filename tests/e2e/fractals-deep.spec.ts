// #/fractals' deep zoom past float64 (perturbation, exact centre and width in the
// link), old u/v links, auto m, and a heavy view that leaves the page answering input.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';

const mandel = (page: Page) => page.locator('.fractal-panel[data-kind="mandelbrot"]');
const status = (page: Page) => mandel(page).locator('.fractal-status');
const canvas = (page: Page) => mandel(page).locator('canvas.fractal-canvas');

/** The number of distinct colours on the Mandelbrot canvas. */
const distinctColours = (page: Page) =>
  canvas(page).evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  });
const pixels = (page: Page) =>
  canvas(page).evaluate((c: HTMLCanvasElement) => Array.from(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data).join(','));

test('the wheel zooms on past the float64 limit without a message; the link keeps the exact centre and width', async ({ page }) => {
  await page.goto('#/fractals?mu=-0.7436438870371,-0.7436438870370&mv=0.1318259043,0.1318259044&mm=64&msize=240x240');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  const box = (await canvas(page).boundingBox())!;
  await page.mouse.move(box.x + 120, box.y + 120);
  for (let i = 0; i < 8; i++) await page.mouse.wheel(0, -300);
  await expect.poll(() => decodeURIComponent(page.url())).toMatch(/mw=[0-9.]+e-1[5-9]/);
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  await expect(status(page)).toContainText(/width \d(\.\d+)?e-1[5-9]/);
  await expect(status(page)).toContainText('perturbation');
  await expect(status(page)).not.toContainText('Zoom limit');
  await expect(status(page)).not.toHaveClass(/bad/);
  const url = decodeURIComponent(page.url());
  expect(url).toMatch(/mre=-0\.7436438870370\d+/);
  expect(url).toMatch(/mim=0\.1318259043\d*/);
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('a link with mre, mim, mw at 1e-30 draws structure, the status gives the width and the precision', async ({ page }) => {
  await page.goto('#/fractals?mre=0&mim=1&mw=1e-30&mm=300&meps=2&msize=160x160');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done', { timeout: 60_000 });
  await expect(status(page)).toContainText('width 1e-30');
  await expect(status(page)).toContainText(/\d+-bit/);
  await expect(status(page)).toContainText(/\d+\.\d % of the iterations jumped by linear approximation/);
  expect(await distinctColours(page)).toBeGreaterThan(8); // not a flat image
  // the WebGL comparison says it does not go that deep instead of drawing float32's blocks
  await page.locator('#compare-section button', { hasText: 'Compare now' }).click();
  await expect(page.locator('#gl-compare')).toHaveAttribute('data-deep', 'true');
  await expect(page.locator('#gl-compare')).toContainText('does not go that deep');
});

test('an old u/v link opens the same view as the centre and width of it', async ({ page }) => {
  await page.goto('#/fractals?mu=-1,0&mv=-0.5,0.5&mm=40&msize=120x120');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  await expect(page.locator('#m-umin')).toHaveValue('-1');
  await expect(page.locator('#m-vmax')).toHaveValue('0.5');
  const old = await pixels(page);
  await page.goto('#/fractals?mre=-0.5&mim=0&mw=1&mm=40&msize=120x120');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  await expect(page.locator('#m-umin')).toHaveValue('-1');
  expect(await pixels(page)).toBe(old);
});

test('auto m raises m as the view is zoomed in', async ({ page }) => {
  await page.goto('#/fractals?autom=1&msize=120x120');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done');
  await expect(page.locator('#auto-m')).toBeChecked();
  const m0 = Number(await page.locator('#m-m').inputValue());
  const box = (await canvas(page).boundingBox())!;
  await page.mouse.move(box.x + 40, box.y + 60);
  await page.mouse.wheel(0, -300);
  await expect.poll(async () => Number(await page.locator('#m-m').inputValue())).toBeGreaterThan(m0);
  await expect.poll(() => page.url()).toContain('autom=1');
});

test('a heavy view (2048² at m = 20 000 on both views) leaves the page answering input while it renders', async ({ page }) => {
  await page.goto('#/fractals?msize=2048x2048&mm=20000&jsize=2048x2048&jm=20000');
  await expect(mandel(page)).toHaveAttribute('data-state', 'rendering');
  // a click and typing are handled while both views are still rendering (minutes of work)
  await page.locator('#auto-m').click();
  await expect(page.locator('#auto-m')).toBeChecked();
  await page.locator('#export-w').fill('1234');
  await expect(page.locator('#export-w')).toHaveValue('1234');
  await expect(mandel(page)).toHaveAttribute('data-state', 'rendering');
  await expect(page.locator('.fractal-panel[data-kind="julia"]')).toHaveAttribute('data-state', 'rendering');
});

test("picking Julia's c on a deep view takes the pixel's exact point", async ({ page }) => {
  await page.goto('#/fractals?mre=0&mim=1&mw=1e-30&mm=300&meps=2&msize=160x160&jm=40&jsize=100x100');
  await expect(mandel(page)).toHaveAttribute('data-state', 'done', { timeout: 60_000 });
  const box = (await canvas(page).boundingBox())!;
  // pixel (40, 120): u = 0 − W/2 + 40·W/160 = −2.5e-31, v = 1 − W/2 + 120·W/160 = 1 + 2.5e-31
  await page.mouse.click(box.x + 40.5, box.y + box.height - 120.5);
  await expect.poll(() => decodeURIComponent(page.url())).toContain('cim=1.00000000000000000000000000000025');
  expect(decodeURIComponent(page.url())).toContain('cre=-2.5e-31');
  await expect(page.locator('#c-im')).toHaveValue('1');
  await expect(page.locator('.fractal-panel[data-kind="julia"]')).toHaveAttribute('data-state', 'done');
});

test('bad deep-view and orbit= values in a link get the kit’s notice, and the link is rewritten without them', async ({ page }) => {
  const cases: [query: string, key: string, notice: RegExp][] = [
    ['mre=0&mim=1&mw=1e-100000', 'mw', /mw: "1e-100000" is refused: the width must be at least 1e-10000/],
    ['mre=1e91&mim=0&mw=1e-30', 'mre', /mre: "1e91" is refused: the centre must be within 1e90 of 0/],
    [`mre=0&mim=1&mw=0.${'0'.repeat(100000)}1`, 'mw', /mw: "0\.0+…" is refused: the width is 100003 characters long/],
    ['jre=0&jim=0&jw=abc', 'jw', /jw: "abc" is refused: the width must be a decimal number/],
    ['cre=0x1&cim=1', 'cre', /cre: "0x1" is refused: c’s real part must be a decimal number/],
    ['orbit=abc', 'orbit', /orbit: "abc" is not a pixel to trace \(m:x0,y0 or j:x0,y0\)/],
  ];
  for (const [query, key, notice] of cases) {
    await page.goto('about:blank');
    await page.goto(`#/fractals?${query}&mm=40&msize=80x80&jm=40&jsize=80x80`);
    await expect(page.locator('.notice', { hasText: notice })).toBeVisible();
    // the link now holds what the page uses (empty: the float area of mu/mv, no trace)
    await expect.poll(() => new URLSearchParams(page.url().split('?')[1]).get(key)).toBe('');
    expect(page.url().length).toBeLessThan(2000);
    await expect(mandel(page)).toHaveAttribute('data-state', 'done');
    await expect(status(page)).not.toContainText('perturbation');
  }
});

test('a long reference orbit says how far it is in the status', async ({ page }) => {
  // 1e-10000: 33 000-bit fixed point, about 3 ms a step; the status counts the steps
  await page.goto('#/fractals?mre=-0.1&mim=0.1&mw=1e-10000&mm=4000&msize=40x30&jm=40&jsize=40x30');
  await expect(status(page)).toContainText(/computing the reference orbit \(332\d\d bits\)… \d+ of up to 4000 steps \(\d+ %\)/, {
    timeout: 60_000,
  });
  await page.goto('about:blank'); // the orbit would take a while yet
});

test('a deep view shows a coarse preview first, then every pixel; smooth colouring works past float64', async ({ page }) => {
  // every change of the panel's data-pass, with the status at that moment
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { passes: string[] }).passes = seen;
    new MutationObserver((list) => {
      for (const r of list) {
        const el = r.target as HTMLElement;
        if (el.dataset.kind === 'mandelbrot' && el.dataset.pass)
          seen.push(`${el.dataset.pass}: ${el.querySelector('.fractal-status')?.textContent ?? ''}`);
      }
    }).observe(document, { attributes: true, attributeFilter: ['data-pass'], subtree: true });
  });
  // the spiral around the Misiurewicz point M(24,1) near −0.7757 + 0.1365i (bench/deep.bench.ts)
  const re = '-0.7756837680090537974694835039347410457282465046158003947949',
    im = '0.1364673682946901247332744096178487651977721115924676964078';
  const spiral = `mre=${re}&mim=${im}&mw=1e-40`;
  await page.goto(`#/fractals?${spiral}&mm=4000&meps=2&msize=320x180&jm=40&jsize=40x30`);
  await expect(mandel(page)).toHaveAttribute('data-state', 'done', { timeout: 60_000 });
  await expect(mandel(page)).toHaveAttribute('data-pass', 'full');
  const passes = await page.evaluate(() => (window as unknown as { passes: string[] }).passes);
  expect(passes[0]).toMatch(/^preview: width 1e-40: a preview at 1\/8 of the resolution/);
  expect(passes.at(-1)).toMatch(/^full: width 1e-40, past float64/);
  const flat = await distinctColours(page);
  await page.locator('label', { hasText: 'smooth colouring' }).locator('input').check();
  await expect(mandel(page)).toHaveAttribute('data-state', 'done', { timeout: 60_000 });
  await expect(status(page)).toContainText('past float64');
  expect(await distinctColours(page)).toBeGreaterThan(2 * flat); // ν between the bands of k
  await expect(page.locator('body')).not.toContainText('NaN');
});
