import { test, expect } from './fixtures.ts';
import { expectTabReachesEveryControl, press, tabTo } from './helpers.ts';
import type { Page } from '@playwright/test';

const W = 360,
  H = 380;

// Tall enough that the whole canvas is in view: mouse events outside the viewport are lost.
test.use({ viewport: { width: 1280, height: 1400 } });
const EXAMPLE = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];

async function at(page: Page, x: number, y: number): Promise<[number, number]> {
  const box = (await page.locator('#poly-canvas').boundingBox())!;
  const z = box.width / W;
  return [box.x + (x + 0.5) * z, box.y + (H - y - 0.5) * z];
}
async function click(page: Page, x: number, y: number, modifiers: 'Shift'[] = []) {
  const [cx, cy] = await at(page, x, y);
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.click(cx, cy);
  for (const m of modifiers) await page.keyboard.up(m);
}
const pixel = (page: Page, x: number, y: number) =>
  page.evaluate(
    ([x, y, h]) =>
      Array.from(
        (document.querySelector('#poly-canvas') as HTMLCanvasElement)
          .getContext('2d')!
          .getImageData(x, h - 1 - y, 1, 1)
          .data.slice(0, 3),
      ),
    [x, y, H],
  );
const FILL = [150, 190, 245],
  WHITE = [255, 255, 255];

test('the example polygon by mouse clicks: clockwise, its edges, V inside, filled like WebGL', async ({ page }) => {
  await page.goto('#/polygon?pts=&closed=0');
  await expect(page.locator('#poly-orientation')).toContainText('No vertices yet');
  for (const [x, y] of EXAMPLE) await click(page, x, y);
  await expect(page.locator('#poly-vertices')).toHaveValue('50,200 150,350 300,150 100,50');
  await click(page, 50, 200); // the first vertex closes the polygon
  await expect(page.locator('#poly-orientation')).toContainText('clockwise order: criterion 3.2 holds');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  await expect(page.locator('#poly-edges tr[data-edge="0"] td.coef')).toHaveText(['-150', '100', '-12500']);
  await expect(page.locator('#poly-edges tr[data-edge="3"] td.coef')).toHaveText(['-150', '-50', '17500']);
  await click(page, 150, 200, ['Shift']);
  await expect(page.locator('#poly-test')).toHaveText('V = (150, 200): POINT V IS INSIDE OF POLYGON !');
  await expect(page.locator('#poly-diff-count')).toHaveText('0');
  expect(await pixel(page, 150, 200)).toEqual(FILL);
  expect(await pixel(page, 10, 10)).toEqual(WHITE);
  expect(await pixel(page, 200, 300)).toEqual(WHITE); // right of edge V1 V2
  await expect(page.locator('#poly-canvas')).toHaveScreenshot('polygon.png');
  await click(page, 20, 350, ['Shift']);
  await expect(page.locator('#poly-test')).toHaveText('V = (20, 350): POINT V IS OUTSIDE OF POLYGON !');
  await click(page, 100, 275, ['Shift']); // the midpoint of V0 V1
  await expect(page.locator('#poly-test')).toContainText('ON THE EDGE');
});

test('counter-clockwise clicks closed by a double click are reversed; Enter closes too', async ({ page }) => {
  await page.goto('#/polygon?pts=&closed=0');
  for (const [x, y] of [...EXAMPLE].reverse().slice(0, 3)) await click(page, x, y);
  const [lx, ly] = await at(page, 50, 200);
  await page.mouse.dblclick(lx, ly);
  await expect(page.locator('#poly-vertices')).toHaveValue('100,50 300,150 150,350 50,200');
  await expect(page.locator('#poly-orientation')).toContainText('not in clockwise order (criterion 3.2 fails), so the list was reversed');
  await expect(page.locator('#poly-edges tr[data-edge="0"] td').nth(1)).toHaveText('(50, 200)');
  await expect(page.locator('#poly-test')).toContainText('INSIDE');
  await expect(page.locator('#poly-diff-count')).toHaveText('0');
  // Backspace reopens and removes V3; Enter closes the triangle again
  await page.keyboard.press('Backspace');
  await expect(page.locator('#poly-vertices')).toHaveValue('100,50 300,150 150,350');
  await expect(page.locator('#poly-shape')).toContainText('Close it');
  await page.keyboard.press('Enter');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  await expect(page.locator('#poly-edges tr')).toHaveCount(4);
});

test('dragging a vertex moves it; the overlay with WebGL still shows 0 differing pixels', async ({ page }) => {
  await page.goto('#/polygon');
  const [ax, ay] = await at(page, 300, 150),
    [bx, by] = await at(page, 330, 120);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, { steps: 6 });
  await page.mouse.up();
  await expect(page.locator('#poly-vertices')).toHaveValue('50,200 150,350 330,120 100,50');
  await page.locator('#poly-view').selectOption('overlay');
  await expect(page.locator('#poly-diff-count')).toHaveText('0');
  expect(await pixel(page, 320, 125)).toEqual(FILL);
  await expect(page.locator('#poly-canvas')).toHaveScreenshot('polygon-overlay.png');
});

test('step mode walks the scanlines from y_min and shows L and D', async ({ page }) => {
  await page.goto('#/polygon');
  await page.locator('#poly-step-next').click();
  await expect(page.locator('#poly-step')).toHaveText('y = 50: L = 100, D = 100 → no pixel (L ≥ D)');
  await page.locator('#poly-step-next').click();
  await expect(page.locator('#poly-step')).toHaveText('y = 51: L = 99.67, D = 102 → pixels x = 100 … 101');
  expect(await pixel(page, 150, 200)).toEqual(WHITE); // not filled yet
  expect(await pixel(page, 100, 51)).not.toEqual(FILL); // the current scanline is highlighted
  await page.locator('#poly-step-all').click();
  await expect.poll(() => pixel(page, 150, 200)).toEqual(FILL); // drawn on the next animation frame
});

test('a non-convex polygon is named, drawn in outline and not tested; bad input is marked', async ({ page }) => {
  await page.goto('#/polygon');
  await page.locator('#poly-vertices').fill('50,50 150,250 250,50 150,120');
  await expect(page.locator('#poly-shape')).toContainText('not convex');
  await expect(page.locator('#poly-test')).toHaveText('No point test: the polygon is not convex.');
  expect(await pixel(page, 150, 100)).toEqual(WHITE);
  await page.locator('#poly-vertices').fill('10,10 20,20 30,30');
  await expect(page.locator('#poly-shape')).toContainText('all vertices lie on one line');
  await page.locator('#poly-vertices').fill('10,10 20');
  await expect(page.locator('#poly-vertices')).toHaveClass(/invalid/);
  await expect(page.locator('#poly-vertices-error')).toContainText('whole-number pairs');
  await page.locator('#poly-clear').click();
  await expect(page.locator('#poly-orientation')).toContainText('No vertices yet');
});

test('random convex polygons: WebGL fills exactly our pixels', async ({ page }) => {
  await page.goto('#/polygon');
  let seed = 5;
  const rnd = (n: number) => (seed = (seed * 1103515245 + 12345) & 0x7fffffff) % n;
  const hull = (pts: number[][]) => {
    const p = [...new Map(pts.map((q) => [q.join(), q])).values()].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    const cr = (o: number[], a: number[], b: number[]) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    const lo: number[][] = [],
      up: number[][] = [];
    for (const q of p) {
      while (lo.length >= 2 && cr(lo[lo.length - 2], lo[lo.length - 1], q) <= 0) lo.pop();
      lo.push(q);
    }
    for (const q of [...p].reverse()) {
      while (up.length >= 2 && cr(up[up.length - 2], up[up.length - 1], q) <= 0) up.pop();
      up.push(q);
    }
    return [...lo.slice(0, -1), ...up.slice(0, -1)];
  };
  let tried = 0;
  for (let k = 0; k < 40; k++) {
    const s = k % 3 === 0 ? 10 : 1; // a coarse grid gives many horizontal and vertical edges
    const h = hull(Array.from({ length: 3 + rnd(8) }, () => [rnd(Math.floor(W / s)) * s, rnd(Math.floor(H / s)) * s]));
    if (h.length < 3) continue;
    const list = (k % 2 ? h : [...h].reverse()).map((v) => v.join(',')).join(' ');
    await page.evaluate(
      (hh) => {
        location.hash = hh;
      },
      `#/polygon?pts=${list.replace(/ /g, ',')}&closed=1`,
    );
    await expect(page.locator('#poly-vertices')).toHaveValue(list);
    await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
    await expect(page.locator('#poly-diff-count'), list).toHaveText('0');
    tried++;
  }
  expect(tried).toBeGreaterThan(30);
});

// After a counter-clockwise list is reversed, the canvas calls V0 the vertex the
// table calls V0 (row b0 starts there): the overlay is the one drawn for the clockwise list itself.
test('a reversed counter-clockwise list: the canvas labels name the vertices as the edge table does', async ({ page }) => {
  const overlay = () => page.evaluate(() => (document.querySelector('.poly-page canvas.fb-overlay') as HTMLCanvasElement).toDataURL());
  await page.goto('#/polygon');
  await page.locator('#poly-vertices').fill('50,200 150,350 300,150 100,50');
  await expect(page.locator('#poly-orientation')).toContainText('clockwise order: criterion 3.2 holds');
  const clockwise = await overlay();
  await page.locator('#poly-vertices').fill('100,50 300,150 150,350 50,200');
  await expect(page.locator('#poly-orientation')).toContainText('so the list was reversed');
  await expect(page.locator('#poly-vertices')).toHaveValue('100,50 300,150 150,350 50,200'); // the input is kept as typed
  await expect(page.locator('#poly-edges tr[data-edge="0"] td').nth(1)).toHaveText('(50, 200)'); // b0 starts at V0 = (50, 200)
  expect((await overlay()) === clockwise, 'the labels V0 … V3 sit where the table puts them').toBe(true);
  // a different labelling does give a different overlay (the comparison can fail)
  await page.locator('#poly-vertices').fill('150,350 300,150 100,50 50,200');
  await expect(page.locator('#poly-edges tr[data-edge="0"] td').nth(1)).toHaveText('(150, 350)');
  expect((await overlay()) === clockwise).toBe(false);
});

// A concave polygon is not reported as satisfying criterion 3.2.
test('a concave polygon: the message names the edge that breaks criterion 3.2, the one the table marks', async ({ page }) => {
  await page.goto('#/polygon');
  await page.locator('#poly-vertices').fill('50,50 150,250 250,50 150,120');
  await expect(page.locator('#poly-shape')).toContainText('not convex');
  const msg = page.locator('#poly-orientation');
  await expect(msg).toContainText('criterion 3.2 fails at edge b2 (V_i+2 · b_i > 0)');
  await expect(msg).not.toContainText('holds');
  // the table marks exactly that edge: V0 · b2 = 14000 > 0
  await expect(page.locator('#poly-edges td.disagree')).toHaveCount(1);
  await expect(page.locator('#poly-edges tr[data-edge="2"] td').last()).toHaveText('14000');
  await expect(page.locator('#poly-edges tr[data-edge="2"] td').last()).toHaveClass(/disagree/);
});

// A vertex file in the assignment's own layout (the count n first) is read.
test('a vertex file in the assignment layout (n, then n lines "x y", then V) opens; a foreign one says what is understood', async ({
  page,
}) => {
  await page.goto('#/polygon?pts=&closed=0');
  const open = (name: string, text: string) =>
    page.locator('#poly-file-input').setInputFiles({ name, mimeType: 'text/plain', buffer: Buffer.from(text) });
  await open('lab3.txt', '4\n50 200\n150 350\n300 150\n100 50\n20 350\n');
  await expect(page.locator('#poly-file-msg')).toHaveText('Opened lab3.txt: 4 vertices, closed, test point (20, 350).');
  await expect(page.locator('#poly-vertices')).toHaveValue('50,200 150,350 300,150 100,50');
  await expect(page.locator('#poly-test')).toHaveText('V = (20, 350): POINT V IS OUTSIDE OF POLYGON !');
  await open('points.csv', 'x;y;z\n');
  await expect(page.locator('#poly-file-msg')).toContainText(
    'points.csv, line 1: expected two numbers "x y", found 3 items; understood: one vertex "x y" per line',
  );
  await expect(page.locator('#poly-file-msg')).toContainText("or the assignment's: the vertex count n on the first line");
  await expect(page.locator('#poly-vertices')).toHaveValue('50,200 150,350 300,150 100,50'); // nothing changed
});

// --- keyboard and accessibility; the vertex file saved and opened again (picker and drop)
test('#/polygon: the example polygon with the keyboard only (cursor, Enter, Home, T, steps)', async ({ page }) => {
  await page.goto('#/polygon?pts=&closed=0');
  await tabTo(page, '#poly-canvas');
  await expect(page.locator('.canvas-view .coords').first()).toHaveText('cursor x = 180, y = 190');
  // (180,190) → V0 (50,200) → V1 (150,350) → V2 (300,150) → V3 (100,50)
  await press(page, 'Shift+ArrowLeft', 13);
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('Enter');
  await press(page, 'Shift+ArrowRight', 10);
  await press(page, 'Shift+ArrowUp', 15);
  await page.keyboard.press(' ');
  await press(page, 'Shift+ArrowRight', 15);
  await press(page, 'Shift+ArrowDown', 20);
  await page.keyboard.press('Enter');
  await press(page, 'Shift+ArrowLeft', 20);
  await press(page, 'Shift+ArrowDown', 10);
  await page.keyboard.press('Enter');
  await expect(page.locator('#poly-vertices')).toHaveValue('50,200 150,350 300,150 100,50');
  await page.keyboard.press('Home'); // the cursor jumps to V0, Enter there closes
  await page.keyboard.press('Enter');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  await expect(page.locator('#poly-orientation')).toContainText('clockwise order: criterion 3.2 holds');
  await press(page, 'Shift+ArrowRight', 10);
  await page.keyboard.press('t');
  await expect(page.locator('#poly-test')).toHaveText('V = (150, 200): POINT V IS INSIDE OF POLYGON !');
  await expect(page.locator('#poly-diff-count')).toHaveText('0');
  await expect(page.locator('#poly-canvas')).toHaveScreenshot('polygon-keyboard.png');
  // the scanline walk: ] starts at y_min = 50 and steps up, [ steps back, \ fills all again
  await page.keyboard.press(']');
  await expect(page.locator('#poly-step')).toContainText('y = 50:');
  await page.keyboard.press(']');
  await page.keyboard.press(']');
  await page.keyboard.press('[');
  await expect(page.locator('#poly-step')).toContainText('y = 51:');
  await page.keyboard.press('\\');
  await expect(page.locator('#poly-step')).toContainText('all scanlines filled');
  // Enter on a vertex picks it up, the arrows carry it, Enter puts it down (the keyboard's drag)
  await page.keyboard.press('Home');
  await page.keyboard.press('Enter');
  await press(page, 'ArrowLeft', 10);
  await expect(page.locator('.canvas-view .coords').first()).toHaveText('V0 = (40, 200)');
  await page.keyboard.press('Enter');
  await expect(page.locator('#poly-vertices')).toHaveValue('40,200 150,350 300,150 100,50');
  await expect.poll(() => page.url()).toContain('pts=40%2C200');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  // Backspace undoes the last vertex (and reopens), Delete clears
  await page.keyboard.press('Backspace');
  await expect(page.locator('#poly-vertices')).toHaveValue('40,200 150,350 300,150');
  await page.keyboard.press('c');
  await expect(page.locator('#poly-edges tr')).toHaveCount(4);
  await page.keyboard.press('Delete');
  await expect(page.locator('#poly-orientation')).toContainText('No vertices yet');
  await expect.poll(() => page.url()).toContain('pts=&');
});

test('#/polygon: Tab reaches every control of the page, each with a visible focus', async ({ page }) => {
  await page.goto('#/polygon');
  await page.locator('main h1, h1').first().waitFor();
  await expectTabReachesEveryControl(page, { atLeast: 5, extraTabs: 10 });
});

test('#/polygon: save the vertex file, clear, open it again by the picker and by dropping it on the canvas', async ({ page }) => {
  await page.goto('#/polygon?pts=10,10 100,300 200,10&closed=1&tx=60&ty=70');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  await page.locator('#poly-file-save').focus();
  const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Enter')]);
  expect(download.suggestedFilename()).toBe('polygon.txt');
  const text = await (async () => {
    const s = await download.createReadStream();
    const parts: Buffer[] = [];
    for await (const c of s) parts.push(c as Buffer);
    return Buffer.concat(parts).toString('utf8');
  })();
  expect(text.split('\n').filter((l) => l && !l.startsWith('#'))).toEqual(['10 10', '100 300', '200 10', 'T 60 70']);

  await page.locator('#poly-clear').click();
  await page.locator('#poly-tx').fill('5');
  await expect(page.locator('#poly-vertices')).toHaveValue('');
  await page.locator('#poly-file-input').setInputFiles({ name: 'polygon.txt', mimeType: 'text/plain', buffer: Buffer.from(text) });
  await expect(page.locator('#poly-file-msg')).toHaveText('Opened polygon.txt: 3 vertices, closed, test point (60, 70).');
  await expect(page.locator('#poly-vertices')).toHaveValue('10,10 100,300 200,10');
  await expect(page.locator('#poly-tx')).toHaveValue('60');
  await expect(page.locator('#poly-test')).toContainText('INSIDE');

  // drop a hand-written file (an open quadrilateral, commas and comments) onto the canvas
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['# my polygon\n20 20\n20,200  # V1\n200 200\n200 20\nopen\n'], 'mine.txt', { type: 'text/plain' }));
    const c = document.querySelector('#poly-canvas')!;
    for (const type of ['dragenter', 'dragover', 'drop'])
      c.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await expect(page.locator('#poly-file-msg')).toHaveText('Opened mine.txt: 4 vertices, open.');
  await expect(page.locator('#poly-vertices')).toHaveValue('20,20 20,200 200,200 200,20');
  await expect(page.locator('#poly-shape')).toContainText('Close it');
  await expect(page.locator('#poly-tx')).toHaveValue('60'); // no T line: V stays
});

test('#/polygon: a malformed vertex file names its line and changes nothing; too many vertices too', async ({ page }) => {
  await page.goto('#/polygon');
  const before = await page.locator('#poly-vertices').inputValue();
  await page
    .locator('#poly-file-input')
    .setInputFiles({ name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from('# vertices\n10 10\n20 abc\n30 30\n') });
  await expect(page.locator('#poly-file-msg')).toHaveText('bad.txt, line 3: y = "abc" is not a number. Nothing was changed.');
  await expect(page.locator('#poly-file-msg')).toHaveClass(/bad/);
  await expect(page.locator('#poly-vertices')).toHaveValue(before);
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  const many = Array.from({ length: 70 }, (_, i) => `${i * 5} ${i}`).join('\n');
  await page.locator('#poly-file-input').setInputFiles({ name: 'many.txt', mimeType: 'text/plain', buffer: Buffer.from(many) });
  await expect(page.locator('#poly-file-msg')).toHaveText(
    'many.txt, line 65: more than 64 vertices; the page takes at most 64. Nothing was changed.',
  );
  await page.locator('#poly-file-input').setInputFiles({ name: 'off.txt', mimeType: 'text/plain', buffer: Buffer.from('10 10\n400 10\n') });
  await expect(page.locator('#poly-file-msg')).toHaveText('off.txt, line 2: x = 400 is outside the canvas (0 … 359). Nothing was changed.');
  await expect(page.locator('#poly-vertices')).toHaveValue(before);
  // the test point field refuses a value off the canvas and says why
  await page.locator('#poly-ty').fill('380');
  await expect(page.locator('#poly-limit')).toHaveText(
    'Test point y: must be in [0, 379] (the canvas is 360 × 380 pixels); V stays where it was.',
  );
  await expect(page.locator('#poly-test')).toContainText('V = (150, 200)');
});

// A link opened while a field has focus shows the link in that field (the drawing uses it too),
// also over half-typed, refused text.
test('#/polygon: a link opened while the vertex list or a test-point field has focus shows the link in the field', async ({ page }) => {
  await page.goto('#/polygon');
  await page.locator('#poly-vertices').fill('10,10 100,300 200');
  await expect(page.locator('#poly-vertices')).toHaveClass(/invalid/);
  await page.evaluate(() => (location.hash = '#/polygon?pts=20,20,20,200,200,200&closed=1&tx=60&ty=70'));
  await expect(page.locator('#poly-vertices')).toHaveValue('20,20 20,200 200,200');
  await expect(page.locator('#poly-vertices')).not.toHaveClass(/invalid/);
  await expect(page.locator('#poly-vertices-error')).toHaveText('');
  await expect(page.locator('#poly-edges tr')).toHaveCount(4);
  await page.locator('#poly-tx').fill('5');
  await page.evaluate(() => (location.hash = '#/polygon?pts=20,20,20,200,200,200&closed=1&tx=61&ty=71'));
  await expect(page.locator('#poly-tx')).toHaveValue('61');
  await expect(page.locator('#poly-ty')).toHaveValue('71');
  await expect(page.locator('#poly-test')).toContainText('V = (61, 71)');
});
