import { test, expect } from './fixtures.ts';
import { dropText, expectDroppedObjKept, hashQuery, nextFrame, tabTo } from './helpers.ts';

test("the assignment's cube: counts, outward planes, the centre is inside; canvas (with z = 0, as step 3)", async ({ page }) => {
  await page.goto('#/body?drop=z'); // a link from before the eye view: the drawing with z = 0, as it was
  await expect(page.locator('#body-status')).toContainText('8 vertices, 12 faces');
  await expect(page.locator('#body-verdict')).toContainText('INSIDE');
  await expect(page.locator('#body-verdict')).toContainText('4.12');
  await expect(page.locator('#planes tr')).toHaveCount(13);
  await expect(page.locator('#planes tr').nth(1)).toContainText('1 3 2');
  await expect(page.locator('tr[data-key="winding"]')).toContainText('outward');
  await expect(page.locator('#body-canvas')).toHaveScreenshot('body-cube.png');
});

test('the torus by ray casting: the hole is outside; the link keeps the point', async ({ page }) => {
  await page.goto('#/body?body=torus&drop=z');
  await expect(page.locator('#body-status')).toContainText('512 vertices, 1024 faces');
  await expect(page.locator('tr[data-key="convex"]')).toContainText('no');
  for (const [id, v] of [
    ['vx', '0'],
    ['vy', '0'],
    ['vz', '0'],
  ])
    await page.locator(`#${id}`).fill(v);
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', 'outside');
  await expect(page.locator('#body-verdict')).toContainText('ray casting');
  await page.locator('#vx').fill('1');
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', 'inside');
  await page.reload();
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', 'inside');
  await expect(page.locator('#planes-page')).toContainText('of 1024');
  await page.locator('#planes-next').click();
  await expect(page.locator('#planes-page')).toContainText('faces 26–50');
  await page.evaluate(() => window.scrollTo(0, 0)); // the drawing clear of the sticky header
  await expect(page.locator('#body-canvas')).toHaveScreenshot('body-torus.png');
});

test('the bunny loads from its own chunk', async ({ page }) => {
  await page.goto('#/body');
  const chunk = page.waitForRequest(/\/assets\/bunny-[\w-]+\.js$/); // the npm package, bundled at build time
  await page.locator('#body-select').selectOption('bunny');
  await chunk;
  await expect(page.locator('#body-status')).toContainText('1839 vertices, 3674 faces');
  await expect(page.locator('#body-verdict')).toHaveAttribute('data-verdict', /inside|outside/);
});

test('dropping an OBJ file shows that body; a malformed file names the line and keeps the body', async ({ page }) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await dropText(page, '.drop-zone', 'tet.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n');
  await expect(page.locator('#body-status')).toContainText('tet.obj: 4 vertices, 4 faces');
  await expect(page.locator('tr[data-key="convex"]')).toContainText('yes');
  await page
    .locator('#obj-file')
    .setInputFiles({ name: 'broken.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n') });
  await expect(page.locator('#body-message')).toContainText('broken.obj: line 5: vertex index 9 is out of range');
  await expect(page.locator('#body-status')).toContainText('tet.obj: 4 vertices');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('a body not consistently wound: its planes follow the file unless "orient faces consistently" is ticked', async ({ page }) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  const temple =
    'v 0 0 0\nv 0 0 1\nv 1 0 0\nv 1 0 1\nv 1 1 0\nv 1 1 1\nv 0 1 0\nv 0 1 1\n' +
    'f 1 3 2\nf 3 4 2\nf 3 4 5\nf 5 6 4\nf 5 6 7\nf 7 8 6\nf 7 1 8\nf 1 2 8\nf 1 5 3\nf 1 7 5\nf 2 6 4\nf 2 6 8\n';
  await dropText(page, '.drop-zone', 'temple.obj', temple);
  await expect(page.locator('#body-status')).toContainText('temple.obj: 8 vertices, 12 faces');
  await expect(page.locator('#body-orient')).not.toBeChecked();
  await expect(page.locator('tr[data-key="winding"]')).toContainText('not consistently wound');
  await expect(page.locator('#planes tr').nth(3)).toContainText('3 4 5'); // face 3 as in the file
  await page.locator('#body-orient').check();
  await expect(page.locator('tr[data-key="winding"]')).toContainText('3 faces were turned');
  await expect(page.locator('tr[data-key="convex"]')).toContainText('yes');
  await expect(page.locator('#planes tr').nth(3)).toContainText('3 5 4');
  expect(new URLSearchParams((await page.evaluate(() => location.hash)).split('?')[1]).get('orient')).toBe('1');
  await page.reload();
  await expect(page.locator('#body-orient')).toBeChecked();
  await expect(page.locator('#planes tr').nth(3)).toContainText('3 5 4');
});

// --- a dropped OBJ kept across a reload; the background reader; the keyboard
test('#/body: a malformed OBJ names its line and the previous body stays; the dropped body survives a reload; Reset brings the bundled one back', async ({
  page,
}) => {
  await expectDroppedObjKept(page, {
    route: 'body',
    drop: '.drop-zone',
    status: '#body-status',
    message: '#body-message',
    loaded: 'tet.obj: 4 vertices',
    bundled: '8 vertices',
    key: 'body',
  });
});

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
  // the keyboard on the drawing with z = 0: arrows move V in the drawn plane, Page Up along z, Home back to the centre
  await page.locator('button[data-action="reset"]').click();
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await page.locator('#body-drop').selectOption('z');
  await tabTo(page, '#body-canvas');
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

test('#/body: after the keys moved V and another body is chosen, no readout keeps the old verdict, and the frame fits the drawing', async ({
  page,
}) => {
  await page.goto('#/body?drop=z');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  const frame = page.locator('.body-page .fb-stack');
  const canvas = page.locator('#body-canvas');
  const width = async (l: typeof frame) => (await l.boundingBox())!.width;
  const fits = async () => expect(await width(frame)).toBeLessThanOrEqual((await width(canvas)) + 2); // its 1 px border
  await fits();
  await tabTo(page, '#body-canvas');
  for (let i = 0; i < 6; i++) await page.keyboard.press('Shift+ArrowRight');
  const old = 'V = (1.1, 0.5, 0.5) is OUTSIDE';
  await expect(page.locator('#body-verdict')).toContainText(old);
  await expect(page.locator('.body-page .coords')).toContainText(old); // the keys say what they did beside the drawing
  await fits();
  await page.locator('#body-select').selectOption('tetrahedron');
  await expect(page.locator('#body-status')).toContainText('4 vertices, 4 faces');
  await expect(page.locator('#body-verdict')).toContainText('INSIDE');
  await expect(page.locator('.body-page')).not.toContainText('1.1, 0.5, 0.5');
  await expect(page.locator('.body-page')).not.toContainText('OUTSIDE');
  await fits();
});

test('#/body: Back and Forward to the page’s own entries show V in a focused field too, and the body of that entry', async ({ page }) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await page.evaluate(() => (location.hash = '#/body?body=torus&test=0.2,0,0'));
  await expect(page.locator('#body-status')).toContainText('512 vertices');
  await expect(page.locator('#vx')).toHaveValue('0.2');
  await page.locator('#vx').focus();
  await page.goBack();
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await expect(page.locator('#vx')).toBeFocused();
  await expect(page.locator('#vx')).toHaveValue('0.5');
  await expect(page.locator('#body-verdict')).toContainText('V = (0.5, 0.5, 0.5) is INSIDE');
  await page.locator('#vx').focus();
  await page.goForward();
  await expect(page.locator('#body-status')).toContainText('512 vertices');
  await expect(page.locator('#vx')).toHaveValue('0.2');
  await expect(page.locator('#body-verdict')).toContainText('V = (0.2, 0, 0) is OUTSIDE');
});

test('#/body: the body stands on its up axis by default; a drag and the arrow keys turn it as on #/projection, the link keeps the eye', async ({
  page,
}) => {
  await page.goto('#/body');
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  await expect(page.locator('#body-drop')).toHaveValue('eye');
  const canvas = page.locator('#body-canvas');
  await expect(canvas).toHaveScreenshot('body-cube-standing.png');
  const pixels = () => canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
  const before = await pixels();
  // a drag turns the eye about the body's centre (right: the eye goes left, as #/projection)
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.down();
  await page.mouse.move(box.x + 230, box.y + 215, { steps: 3 });
  // a drag's moves are saved at the kit's live rate; wait for one save while the pointer is down
  await expect.poll(async () => (await hashQuery(page)).get('eye')).not.toBeNull();
  const during = (await hashQuery(page)).get('eye');
  await page.mouse.move(box.x + 260, box.y + 230, { steps: 3 });
  await page.mouse.up();
  await nextFrame(page); // the release is saved at the next frame: a link copied then has the final eye
  const dragged = (await hashQuery(page)).get('eye')!.split(',').map(Number);
  expect(dragged.join(',')).not.toBe(during);
  expect(Math.hypot(...dragged)).toBeCloseTo(Math.sqrt(6), 4); // the same distance, only the direction turned
  expect(Math.atan2(dragged[1], dragged[0])).toBeLessThan(Math.atan2(-2, 1)); // turned clockwise seen from above
  expect(await pixels()).not.toBe(before);
  // the keys on the drawing: ← → ↑ ↓ turn it (5° a press), X / Shift+X move V along x
  await tabTo(page, '#body-canvas');
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await hashQuery(page)).get('eye')).not.toBe(dragged.join(','));
  const up = (await hashQuery(page)).get('eye')!.split(',').map(Number);
  expect(Math.asin(up[2] / Math.hypot(...up)) - Math.asin(dragged[2] / Math.hypot(...dragged))).toBeCloseTo((5 * Math.PI) / 180, 4);
  await page.keyboard.press('x');
  await page.keyboard.press('x');
  await page.keyboard.press('Shift+Z');
  await expect(page.locator('#body-verdict')).toContainText('V = (0.52, 0.5, 0.49)');
  // a reload keeps the view; the link's drawing with z = 0 still reads, and a drag on it turns from above
  const eye = (await hashQuery(page)).get('eye');
  await page.reload();
  await expect(page.locator('#body-status')).toContainText('8 vertices');
  expect((await hashQuery(page)).get('eye')).toBe(eye);
  await page.goto('#/body?drop=z');
  await expect(page.locator('#body-drop')).toHaveValue('z');
  await expect(canvas).toHaveScreenshot('body-cube.png');
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.down();
  await page.mouse.move(box.x + 230, box.y + 200, { steps: 3 });
  await page.mouse.up();
  await nextFrame(page);
  await expect(page.locator('#body-drop')).toHaveValue('eye');
  const fromAbove = (await hashQuery(page)).get('eye')!.split(',').map(Number);
  expect(Math.asin(fromAbove[2] / Math.hypot(...fromAbove))).toBeGreaterThan((85 * Math.PI) / 180);
  // a zero direction is refused with the kit's notice
  await page.goto('#/body?eye=0,0,0');
  await expect(page.locator('.notice.warn')).toContainText('eye: "0,0,0" is no direction (0, 0, 0)');
  await expect(page.locator('body')).not.toContainText('NaN');
});
