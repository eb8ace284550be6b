// "Your code" on the lab pages: the student's function in the editor, Run and Check in a Web
// Worker sandbox, the shrunk failing case put on the page, the code kept per lab (not in the link).
import { test, expect } from './fixtures.ts';
import { checkCode, editorText, openYourCode, putCode, run, RIGHT_LINE as RIGHT_FUNCTION } from './your-code-helpers.ts';
import { hashQuery } from './helpers.ts';
import { readFileSync, writeFileSync } from 'node:fs';

test.use({ viewport: { width: 1280, height: 1400 } });

/** The right line() as a student may write it, with the optional "export". */
const RIGHT_LINE = `export ${RIGHT_FUNCTION}`;
/** 2.6.1's own tie convention (step only when D > 0): accepted, with a note. */
const TIES_261 = RIGHT_LINE.replace(/const tie = sx [<>] 0 \? -1 : 0;/g, 'const tie = 0;');
/** The same, one pixel short: it stops before the last pixel. */
const SHORT_LINE = RIGHT_LINE.replace(/i <= dx/, 'i < dx').replace(/i <= dy/, 'i < dy');

test('a right line passes all 300 cases; Run draws it beside ours', async ({ page }) => {
  await page.goto('#/line');
  const verdict = await checkCode(page, RIGHT_LINE);
  expect(verdict).toContain('300 of 300 cases passed');
  await expect(page.locator('[data-testid="yc-live"]')).toContainText('300 of 300');
  const said = await run(page);
  expect(said).toContain('line(10, 10, 200, 100, setPixel)');
  await expect(page.locator('[data-testid="yc-pixel-counts"]')).toContainText('0 only ours, 0 only yours');
});

test('2.6.1’s tie convention passes with a note that names it', async ({ page }) => {
  await page.goto('#/line');
  expect(await checkCode(page, TIES_261)).toContain('300 of 300 cases passed');
  await expect(page.locator('[data-testid="yc-note"]')).toContainText('Ties went the other way');
});

test('one pixel short: a shrunk failing case, and Show this case puts it on the page', async ({ page }) => {
  await page.goto('#/line');
  const verdict = await checkCode(page, SHORT_LINE);
  expect(verdict).toMatch(/^\d+ of 300 cases passed; \d+ failed/);
  const c = (await page.locator('[data-testid="yc-case"]').textContent()) ?? '';
  // shrunk: the smallest failing line is a single point, whose only pixel is missing
  expect(c).toBe('line(0, 0, 0, 0, setPixel)');
  await expect(page.locator('[data-testid="yc-why"]')).toHaveText(/never called setPixel|pixel \(0, 0\) is missing/);
  await expect(page.locator('.yc-verdict [data-testid="yc-pixel-counts"]')).toContainText('1 only ours, 0 only yours');
  await page.locator('button[data-action="show-case"]').click();
  await expect.poll(async () => (await hashQuery(page)).get('x1')).toBe('0');
  for (const k of ['x1', 'y1', 'x2', 'y2']) await expect(page.locator(`#line-${k}`)).toHaveValue('0');
  await expect(page.locator('#line-count')).toContainText('1 pixels');
});

test('an endless loop is stopped, the verdict says it ran out of time, and the page still answers', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(page, 'function line(x1, y1, x2, y2, setPixel) {\n  while (true) {}\n}\n');
  await page.locator('button[data-action="yc-check"]').click();
  await expect(page.locator('button[data-action="yc-stop"]')).toBeEnabled();
  // the page answers while the worker spins: a field takes a new value and the line is redrawn
  await page.locator('#line-x2').fill('120');
  await page.locator('#line-x2').press('Enter');
  await expect(page.locator('#line-count')).toContainText('111 pixels');
  await expect(page.locator('[data-testid="yc-verdict"]')).toContainText('Out of time');
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('ran out of time');
  await expect(page.locator('button[data-action="yc-check"]')).toBeEnabled();
});

test('Stop ends a check that is running', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  // slow but finite: 300 cases of 30 ms each, so the check is still running when Stop is pressed
  await putCode(page, RIGHT_LINE.replace('{\n  const dx', '{\n  const t = Date.now(); while (Date.now() - t < 30) {}\n  const dx'));
  await page.locator('button[data-action="yc-check"]').click();
  await expect(page.locator('[data-testid="yc-progress"]')).toContainText('case');
  await page.locator('button[data-action="yc-stop"]').click();
  await expect(page.locator('[data-testid="yc-verdict"]')).toContainText('Stopped');
});

test('a solution that throws shows its own message and line', async ({ page }) => {
  await page.goto('#/line');
  const verdict = await checkCode(
    page,
    'function line(x1, y1, x2, y2, setPixel) {\n  setPixel(x1, y1);\n  throw new Error("not yet: " + x2);\n}\n',
  );
  expect(verdict).toMatch(/0 of \d+ cases passed/);
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('Error: not yet:');
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('(line 3)');
});

test('a syntax error is named with its line; the code does not run before Run or Check', async ({ page }) => {
  await page.goto('#/line');
  const verdict = await checkCode(page, 'function line(x1, y1, x2, y2, setPixel) {\n  setPixel(x1 y1);\n}\n');
  expect(verdict).toMatch(/0 of \d+ cases passed/);
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('SyntaxError');
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('(line 2)');
});

test('Reset to starter; the code survives a reload and is never in the link', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  const starter = await editorText(page);
  expect(starter).toContain('function line(x1, y1, x2, y2, setPixel)');
  await putCode(page, '// mine\n' + RIGHT_LINE);
  await page.reload();
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe('// mine\n' + RIGHT_LINE);
  expect(page.url()).not.toContain('mine');
  expect(page.url()).not.toContain('setPixel');
  // nothing ran on its own after the reload
  await expect(page.locator('[data-testid="yc-out"]')).toBeEmpty();
  await page.locator('button[data-action="yc-reset"]').click();
  await expect.poll(() => editorText(page)).toBe(starter);
  await page.reload();
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe(starter);
});

test('paste mode: a C++ program’s pixels compared with ours', async ({ page }) => {
  await page.goto('#/line?x1=0&y1=0&x2=3&y2=1');
  await openYourCode(page);
  await page.locator('.yc-paste summary').click();
  await page.locator('[data-testid="yc-paste"]').fill('0 0\n1 0\n2 1\n');
  await page.locator('button[data-action="yc-compare"]').click();
  await expect(page.locator('[data-testid="yc-run"]')).toContainText('missing');
  await expect(page.locator('[data-testid="yc-pixel-counts"]')).toContainText('1 only ours, 0 only yours');
});

test('Escape then Tab leaves the editor', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  await page.locator('.your-code .cm-content').click();
  await page.keyboard.press('Tab');
  await expect(page.locator('.your-code .cm-content')).toBeFocused(); // Tab indents
  await page.keyboard.press('Escape');
  await page.keyboard.press('Tab');
  await expect(page.locator('.your-code .cm-content')).not.toBeFocused();
});

test('Export state carries the code; Import puts it back in the editor without running it; old files still import', async ({
  page,
}, info) => {
  await page.goto('#/line?x1=5&y1=6&x2=30&y2=20');
  await openYourCode(page);
  const mine = '// exported\n' + RIGHT_LINE;
  await putCode(page, mine);
  const download = page.waitForEvent('download');
  await page.locator('button[data-action="export"]').click();
  const file = info.outputPath('state.json');
  await (await download).saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  expect(saved).toMatchObject({ app: 'icg-lab', route: 'line', params: { x1: '5' }, code: { line: mine } });
  await page.locator('button[data-action="yc-reset"]').click();
  await expect.poll(() => editorText(page)).not.toContain('// exported');
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(file);
  // the import opens the page anew (its Your code panel closed): wait for that before opening it
  await expect(page.locator('button[data-action="your-code"]')).toHaveAttribute('aria-expanded', 'false');
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe(mine);
  await expect(page.locator('.notice.info').last()).toContainText('runs only when you press Run or Check');
  await expect(page.locator('[data-testid="yc-out"]')).toBeEmpty();
  // a state file from before "Your code" (no "code"): the parameters come in, the code stays
  const old = info.outputPath('old.json');
  writeFileSync(old, JSON.stringify({ app: 'icg-lab', version: 1, route: 'line', params: { x1: '7', y1: '6', x2: '30', y2: '20' } }));
  await page.locator('input[type=file][aria-label="import state file"]').setInputFiles(old);
  await expect(page.locator('#line-x1')).toHaveValue('7');
  await openYourCode(page);
  await expect.poll(() => editorText(page)).toBe(mine);
});
