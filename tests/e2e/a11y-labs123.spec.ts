// Labs 1–3 without a mouse: the example line and the example polygon drawn with keys only, Tab
// reaching every control with a visible focus, the polygon's vertex file saved and opened again
// (picker and drag-and-drop), malformed files and out-of-range numbers answered with messages.
import { test, expect } from './fixtures.ts';
import { expectTabReachesEveryControl } from './helpers.ts';
import type { Page } from '@playwright/test';

test.use({ viewport: { width: 1280, height: 1400 } });

/** Presses Tab until `selector` has the focus; fails after `max` presses. */
async function tabTo(page: Page, selector: string, max = 150): Promise<void> {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
  }
  throw new Error(`Tab never reached ${selector}`);
}
async function press(page: Page, key: string, times: number): Promise<void> {
  for (let i = 0; i < times; i++) await page.keyboard.press(key);
}
const canvasPixel = (page: Page, sel: string, x: number, y: number) =>
  page.evaluate(
    ([sel, x, y]) => {
      const c = document.querySelector(sel as string) as HTMLCanvasElement;
      return Array.from(
        c
          .getContext('2d')!
          .getImageData(x as number, c.height - 1 - (y as number), 1, 1)
          .data.slice(0, 3),
      );
    },
    [sel, x, y] as const,
  );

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
  expect(await canvasPixel(page, '#line-canvas', 200, 100)).toEqual([20, 24, 30]);
  // Space toggles the end point the arrows move; the edge of the canvas stops them
  await page.keyboard.press(' ');
  await press(page, 'Shift+ArrowLeft', 3);
  await expect(page.locator('#line-x1')).toHaveValue('0');
  await expect(page.locator('#line-x2')).toHaveValue('200');
  await expect(page.locator('.canvas-view .coords').first()).toHaveText('V1 = (0, 10)');
  expect(page.url()).toContain('x1=0');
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
  expect(page.url()).toContain('pts=40%2C200');
  await expect(page.locator('#poly-shape')).toHaveText('The polygon is convex.');
  // Backspace undoes the last vertex (and reopens), Delete clears
  await page.keyboard.press('Backspace');
  await expect(page.locator('#poly-vertices')).toHaveValue('40,200 150,350 300,150');
  await page.keyboard.press('c');
  await expect(page.locator('#poly-edges tr')).toHaveCount(4);
  await page.keyboard.press('Delete');
  await expect(page.locator('#poly-orientation')).toContainText('No vertices yet');
  expect(page.url()).toContain('pts=&');
});

for (const route of ['vectors', 'line', 'polygon']) {
  test(`#/${route}: Tab reaches every control of the page, each with a visible focus`, async ({ page }) => {
    await page.goto(`#/${route}`);
    await page.locator('main h1, h1').first().waitFor();
    await expectTabReachesEveryControl(page, { atLeast: 5, extraTabs: 10 });
  });
}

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
