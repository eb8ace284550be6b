// Helpers for the "Your code" panel's e2e tests (any lab page): open it, put code in the editor,
// press Check or Run and read what it says.
import { expect, type Page } from '@playwright/test';

/** Opens the panel (if closed) and, with `name`, picks that function in the chooser. */
export async function openYourCode(page: Page, name?: string): Promise<void> {
  const toggle = page.locator('button[data-action="your-code"]');
  if ((await toggle.getAttribute('aria-expanded')) !== 'true') await toggle.click();
  await expect(page.locator('.your-code .cm-content')).toBeVisible();
  const chooser = page.locator('select[data-action="yc-function"]');
  if (name && (await chooser.count())) await chooser.selectOption(name);
}

/** Replaces the editor's text with `code` (as typed: the editor's own change events fire). */
export async function putCode(page: Page, code: string): Promise<void> {
  const content = page.locator('.your-code .cm-content');
  await content.click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('Delete');
  await page.keyboard.insertText(code);
  await expect.poll(() => editorText(page)).toBe(code);
}

/** The editor's text, line by line as CodeMirror shows it. */
export const editorText = (page: Page): Promise<string> =>
  page
    .locator('.your-code .cm-content')
    .evaluate((el) => Array.from(el.querySelectorAll('.cm-line'), (l) => l.textContent ?? '').join('\n'));

/** Presses Check and waits for the verdict; returns its first line. */
export async function check(page: Page, timeout = 60_000): Promise<string> {
  await page.locator('button[data-action="yc-check"]').click();
  const verdict = page.locator('[data-testid="yc-verdict"]');
  await expect(verdict).toBeVisible({ timeout });
  return (await verdict.textContent()) ?? '';
}

/** Opens the panel, puts `code` in the editor, presses Check and returns the verdict's first line. */
export async function checkCode(page: Page, code: string, name?: string): Promise<string> {
  await openYourCode(page, name);
  await putCode(page, code);
  return check(page);
}

/** Presses Run and returns the sentence about the result. */
export async function run(page: Page): Promise<string> {
  await page.locator('button[data-action="yc-run"]').click();
  const line = page.locator('[data-testid="yc-run"], .yc-out .yc-problem').first();
  await expect(line).toBeVisible();
  return (await line.textContent()) ?? '';
}

/** The body of a right Bresenham for every octant, ties to the pixel left of the line as ours (in the tests, not in the app). */
export const RIGHT_LINE_BODY = `  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  let x = x1, y = y1;
  if (dx >= dy) {
    const tie = sx > 0 ? -1 : 0;
    let e = 2 * dy - dx;
    for (let i = 0; i <= dx; i++) {
      setPixel(x, y);
      if (e > tie) { y += sy; e -= 2 * dx; }
      e += 2 * dy; x += sx;
    }
  } else {
    const tie = sx < 0 ? -1 : 0;
    let e = 2 * dx - dy;
    for (let i = 0; i <= dy; i++) {
      setPixel(x, y);
      if (e > tie) { x += sx; e -= 2 * dy; }
      e += 2 * dx; y += sy;
    }
  }
`;
/** That Bresenham as the whole function line(). */
export const RIGHT_LINE = `function line(x1, y1, x2, y2, setPixel) {\n${RIGHT_LINE_BODY}}\n`;
