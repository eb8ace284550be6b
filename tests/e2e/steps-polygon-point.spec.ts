// #/polygon's point test (3.3) edge by edge on the kit's step-through controls: Step, Back, Play
// (pausing at the last edge), the keys, the live region, the current edge drawn on the overlay in
// its sign's colour, each edge's a, b, c and a·x + b·y + c at V (recomputed here from the
// vertices), and the last step's verdict the same as the page's, for V inside, outside and on an
// edge. Only one of the page's two walks runs at a time. ICG_SHOTS=1 also writes
// docs/screenshots/polygon-point-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { stepPos, stepLive } from './helpers.ts';

const ID = 'poly-test-step';
const pos = (page: Page, id = ID) => stepPos(page, id);
const live = (page: Page, id = ID) => stepLive(page, id);
/** The rows of the edges tested so far (the others are there, without a value). */
const rows = (page: Page) => page.locator('#poly-test-step-table tr[data-sign]');
const pending = (page: Page) => page.locator('#poly-test-step-table tr.pending');
const EXAMPLE: [number, number][] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
]; // clockwise: the table's order is this order
const SIGN_RGB: Record<string, number[]> = { neg: [27, 127, 59], pos: [179, 38, 30], zero: [214, 120, 0] };

/** Edge i of `pts` (closing to pts[0]) at (x, y), by step 5 of 3.6 written out again here. */
function expected(pts: [number, number][], i: number, x: number, y: number) {
  const [x0, y0] = pts[i],
    [x1, y1] = pts[(i + 1) % pts.length];
  const a = y0 - y1,
    b = -x0 + x1,
    c = x0 * y1 - x1 * y0;
  const value = a * x + b * y + c;
  return { a, b, c, value, sign: value > 0 ? 'pos' : value < 0 ? 'neg' : 'zero' };
}

/** The overlay's pixel at the CSS point of window point (fx, fy) at zoom z (the canvas is 380 rows). */
async function overlayPixel(page: Page, fx: number, fy: number, z = 2): Promise<number[]> {
  return page.locator('#poly-canvas + .fb-overlay').evaluate(
    (c, [cx, cy]) => {
      const cv = c as HTMLCanvasElement;
      const s = cv.width / cv.getBoundingClientRect().width;
      return [...cv.getContext('2d')!.getImageData(Math.round(cx * s), Math.round(cy * s), 1, 1).data];
    },
    [fx * z, (380 - fy) * z],
  );
}
/** A third of the way along edge i of pts (pixel centres), away from the arrow and the label at its middle. */
const third = (pts: [number, number][], i: number): [number, number] => {
  const [x0, y0] = pts[i],
    [x1, y1] = pts[(i + 1) % pts.length];
  return [x0 + 0.5 + (x1 - x0) / 3, y0 + 0.5 + (y1 - y0) / 3];
};
const near = (got: number[], want: number[]) => want.every((v, k) => Math.abs(got[k] - v) <= 3) && got[3] === 255;

/** Every row of the table against the edges of `pts` at V = (x, y). */
async function checkRows(page: Page, pts: [number, number][], x: number, y: number, upto: number) {
  await expect(rows(page)).toHaveCount(upto + 1);
  await expect(pending(page)).toHaveCount(pts.length - upto - 1);
  for (let i = 0; i <= upto; i++) {
    const e = expected(pts, i, x, y);
    const cells = rows(page).nth(i).locator('td');
    await expect(cells.nth(0)).toHaveText(`b${i}`);
    await expect(cells.nth(2)).toHaveText(String(e.a));
    await expect(cells.nth(3)).toHaveText(String(e.b));
    await expect(cells.nth(4)).toHaveText(String(e.c));
    await expect(cells.nth(5)).toHaveText(String(e.value));
    await expect(cells.nth(5)).toHaveClass(new RegExp(`sign-${e.sign}`));
  }
}

/** The page's own verdict (the readout of 3.3), without "V = (x, y): ". */
const pageVerdict = async (page: Page) => (await page.locator('#poly-test').textContent())!.replace(/^V = \(\d+, \d+\): /, '');

test('V inside: Step and Back walk the edges, each value recomputed, the edge drawn in its colour, the verdict the page’s', async ({
  page,
}) => {
  await page.goto('#/polygon');
  await expect(page.locator('#poly-test')).toContainText('POINT V IS INSIDE OF POLYGON !');
  await expect(pos(page)).toHaveText('');
  await expect(page.locator('#poly-test-step-why')).toHaveText('4 edges; ▶ starts at b0');
  await expect(page.locator('#poly-test-step-table')).toBeHidden();
  expect((await overlayPixel(page, ...third(EXAMPLE, 0)))[3]).toBe(0); // nothing drawn there at rest
  await page.locator('#poly-test-step-next').click();
  await expect(pos(page)).toHaveText('edge 1 of 4');
  const e0 = expected(EXAMPLE, 0, 150, 200);
  await expect(live(page)).toHaveText(
    `Edge b0 (1 of 4), V0 (50, 200) → V1 (150, 350): a = ${e0.a}, b = ${e0.b}, c = ${e0.c}; at V = (150, 200): (${e0.a})·150 + ${e0.b}·200 + (${e0.c}) = ${e0.value} < 0: V is on the inner side of b0.`,
  );
  await checkRows(page, EXAMPLE, 150, 200, 0);
  await expect(page.locator('#poly-test-step-note')).toContainText('> 0 (red) its outer side: then V is outside (3.3)');
  await expect(page.locator('#poly-test-step-table tr.current td').first()).toHaveText('b0');
  await expect.poll(async () => near(await overlayPixel(page, ...third(EXAMPLE, 0)), SIGN_RGB.neg)).toBe(true);
  expect((await overlayPixel(page, ...third(EXAMPLE, 1)))[3]).toBe(0); // the next edge is not drawn yet
  await expect(page).toHaveURL(/tstep=0/);
  const first = await live(page).textContent();
  await page.locator('#poly-test-step-next').click();
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await expect(live(page)).not.toHaveText(first!);
  await checkRows(page, EXAMPLE, 150, 200, 1);
  await expect.poll(async () => near(await overlayPixel(page, ...third(EXAMPLE, 1)), SIGN_RGB.neg)).toBe(true);
  await page.locator('#poly-test-step-prev').click();
  await expect(pos(page)).toHaveText('edge 1 of 4');
  await expect(live(page)).toHaveText(first!);
  await expect(rows(page)).toHaveCount(1);
  // the keys
  await page.locator('#poly-test-step-next').focus();
  await page.keyboard.press('.');
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await page.keyboard.press('ArrowRight');
  await expect(pos(page)).toHaveText('edge 3 of 4');
  await page.keyboard.press(',');
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page)).toHaveText('edge 1 of 4');
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('edge 4 of 4');
  await checkRows(page, EXAMPLE, 150, 200, 3);
  const verdict = await pageVerdict(page);
  expect(verdict).toBe('POINT V IS INSIDE OF POLYGON !');
  await expect(page.locator('#poly-test-step-verdict')).toHaveText(`Verdict: every value < 0 (3.4): ${verdict}`);
  await expect(page.locator('#poly-test-step-verdict')).toHaveAttribute('data-verdict', 'inside');
  await expect(live(page)).toContainText(`< 0: V is on the inner side of b3. Verdict: every value < 0 (3.4): ${verdict}`);
  await page.keyboard.press('Home');
  await expect(pos(page)).toHaveText('edge 1 of 4');
  await expect(page.locator('#poly-test-step-verdict')).toBeHidden();
  await page.keyboard.press('Escape');
  await expect(pos(page)).toHaveText('');
  await expect(live(page)).toHaveText(`Left the point test. Verdict: every value < 0 (3.4): ${verdict}`);
  await expect(page.locator('#poly-test-step-table')).toBeHidden();
  await expect.poll(async () => (await overlayPixel(page, ...third(EXAMPLE, 0)))[3]).toBe(0);
  // Space plays and pauses
  await page.locator('#poly-test-step-speed').fill('1');
  await page.locator('#poly-test-step-prev').focus();
  await page.keyboard.press(' ');
  await expect(page.locator('#poly-test-step-play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  await expect(page.locator('#poly-test-step-play')).toHaveAttribute('aria-pressed', 'false');
});

test('V outside: Play pauses at the last edge, a positive value is red, the verdict the page’s', async ({ page }) => {
  await page.goto('#/polygon?tx=280&ty=300');
  await expect(page.locator('#poly-test')).toContainText('OUTSIDE');
  await page.locator('#poly-test-step-speed').fill('30');
  await page.locator('#poly-test-step-play').click();
  await expect(pos(page)).toHaveText('edge 4 of 4');
  await expect(page.locator('#poly-test-step-play')).toHaveAttribute('aria-pressed', 'false');
  await checkRows(page, EXAMPLE, 280, 300, 3);
  const positive = EXAMPLE.map((_, i) => expected(EXAMPLE, i, 280, 300)).flatMap((e, i) => (e.sign === 'pos' ? [`b${i}`] : []));
  expect(positive).toEqual(['b1']);
  const verdict = await pageVerdict(page);
  await expect(page.locator('#poly-test-step-verdict')).toHaveText(`Verdict: a value > 0 at b1: ${verdict}`);
  await expect(page.locator('#poly-test-step-verdict')).toHaveAttribute('data-verdict', 'outside');
  await expect(live(page)).toContainText(verdict);
  await page.locator('#poly-test-step-next').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('.');
  await expect(live(page)).toContainText('> 0: V is on the outer side of b1, so V is outside (3.3).');
  await expect.poll(async () => near(await overlayPixel(page, ...third(EXAMPLE, 1)), SIGN_RGB.pos)).toBe(true);
  if (process.env.ICG_SHOTS) {
    await page.setViewportSize({ width: 1280, height: 1080 });
    await page.evaluate(() => window.scrollTo(0, document.querySelector('#poly-vertices')!.getBoundingClientRect().top + scrollY - 70));
    await page.screenshot({ path: 'docs/screenshots/polygon-point-steps.png' });
  }
  // V moved while walking: the walk stays on its edge, the value follows V
  await page.locator('#poly-tx').fill('150');
  await page.locator('#poly-ty').fill('200');
  await expect(page.locator('#poly-test')).toContainText('INSIDE');
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await checkRows(page, EXAMPLE, 150, 200, 1);
});

test('V on an edge: the value 0 is orange, the verdict the page’s; a counter-clockwise list is walked in its reversed order', async ({
  page,
}) => {
  await page.goto('#/polygon?tx=100&ty=275'); // the middle of V0 (50,200) → V1 (150,350)
  await expect(page.locator('#poly-test')).toContainText('ON THE EDGE');
  await page.locator('#poly-test-step-next').click();
  await expect(live(page)).toContainText('= 0: V is on the line of b0.');
  await expect.poll(async () => near(await overlayPixel(page, ...third(EXAMPLE, 0)), SIGN_RGB.zero)).toBe(true);
  await page.keyboard.press('End');
  await checkRows(page, EXAMPLE, 100, 275, 3);
  const verdict = await pageVerdict(page);
  expect(verdict).toBe('POINT V IS ON THE EDGE OF POLYGON !');
  await expect(page.locator('#poly-test-step-verdict')).toHaveText(`Verdict: no value > 0, = 0 at b0: ${verdict}`);
  await expect(page.locator('#poly-test-step-verdict')).toHaveAttribute('data-verdict', 'edge');
  // counter-clockwise: the page reverses the list (3.2), and the walk goes by the table
  const ccw = [...EXAMPLE].reverse();
  await page.goto(`#/polygon?pts=${ccw.map((q) => q.join(',')).join(',')}&tx=150&ty=200&tstep=1`);
  await expect(page.locator('#poly-orientation')).toContainText('reversed');
  await expect(pos(page)).toHaveText('edge 2 of 4'); // tstep in the link
  const order = [...ccw].reverse(); // the table's order: the reversed list
  await checkRows(page, order, 150, 200, 1);
  // a link's tstep past the last edge is named and ignored
  await page.goto('#/polygon?tstep=7');
  await expect(page.locator('.notice', { hasText: 'tstep = 7 is past the last edge, b3' })).toBeVisible();
  await expect(pos(page)).toHaveText('');
  await page.locator('#poly-test-step-next').click();
  await expect(pos(page)).toHaveText('edge 1 of 4');
  await expect(page.locator('.notice', { hasText: 'tstep' })).toHaveCount(0);
});

test('one walk at a time; a polygon that is not convex is walked without a verdict; an open one has no walk', async ({ page }) => {
  await page.goto('#/polygon?step=120'); // an old link: the scanline walk
  await expect(page.locator('#poly-step')).toContainText('y = 120:');
  await expect(pos(page)).toHaveText('');
  await page.locator('#poly-test-step-next').click();
  await expect(pos(page)).toHaveText('edge 1 of 4');
  await expect(pos(page, 'poly-step')).toHaveText(''); // the scanline walk was left
  await expect(page.locator('#poly-step')).toContainText('all scanlines filled');
  await expect(page).toHaveURL(/[?&]step=-1&tstep=0/);
  await page.locator('#poly-step-next').click(); // the scanline walk again: the point test is left
  await expect(pos(page, 'poly-step')).toHaveText(/^scanline 1 of \d+$/);
  await expect(pos(page)).toHaveText('');
  await expect(page.locator('#poly-test-step-table')).toBeHidden();
  await expect(page).toHaveURL(/[?&]step=\d+&tstep=-1/);
  // a link with both: the scanline walk
  await page.goto('#/polygon?step=100&tstep=2');
  await expect(pos(page, 'poly-step')).toHaveText(/^scanline \d+ of \d+$/);
  await expect(pos(page)).toHaveText('');
  // not convex (V2 is a dent): walked, but 3.3 gives no verdict, as the page says
  await page.goto('#/polygon?pts=50,50,50,300,120,120,300,300,300,50&tx=200&ty=180');
  await expect(page.locator('#poly-test')).toHaveText('No point test: the polygon is not convex.');
  await page.locator('#poly-test-step-next').focus();
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('edge 5 of 5');
  await expect(page.locator('#poly-test-step-note')).toContainText('The polygon is not convex');
  await expect(page.locator('#poly-test-step-verdict')).toHaveAttribute('data-verdict', 'none');
  await expect(page.locator('#poly-test-step-verdict')).toContainText('No verdict: the polygon is not convex');
  await expect(live(page)).toContainText('No verdict: the polygon is not convex');
  // open: nothing to walk, and the walk says why
  await page.locator('#poly-clear').click();
  await expect(page.locator('#poly-test-step-why')).toHaveText('Close the polygon to test V edge by edge.');
  await expect(pos(page)).toHaveText('');
  await expect(page.locator('#poly-test-step-next')).toBeDisabled();
});

test('a reload (or a link) into a walk reads the current step in the live region, for both walks', async ({ page }) => {
  await page.goto('#/polygon?step=120');
  await expect(pos(page, 'poly-step')).toHaveText(/^scanline \d+ of \d+$/);
  await expect(live(page, 'poly-step')).toContainText('y = 120:');
  await page.locator('#poly-step-next').click();
  await expect(live(page, 'poly-step')).toContainText('y = 121:');
  await page.reload();
  await expect(live(page, 'poly-step')).toContainText('y = 121:');
  // the canvas keys move the walk: the live region follows
  await page.locator('#poly-canvas').focus();
  await page.keyboard.press('[');
  await expect(live(page, 'poly-step')).toContainText('y = 120:');
  // the point test's walk
  await page.goto('#/polygon?tx=150&ty=200&tstep=1');
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await expect(live(page)).toContainText('b1');
  const said = (await live(page).textContent())!;
  await page.reload();
  await expect(pos(page)).toHaveText('edge 2 of 4');
  await expect(live(page)).toHaveText(said);
});
