// `npm run screenshots`: retakes docs/screenshots/home.png and docs/screenshots/<id>.png of every
// lab page at its defaults. Builds the app into a temporary directory, serves it on localhost
// (PORT, default 4329, or the next free port), opens each page in a fresh browser context (no
// stored work), waits until it is drawn and writes a screenshot 1280 wide (viewport 1280×900; the page down to 1400 px),
// then docs/screenshots/your-code.png (the Your code panel after a failing check). Stops the server after.
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from './chromium.js';

const LABS = ['vectors', 'line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals'];
// Extra settle time per page (ms): workers, WebGL read-back and bundled bodies take longer.
const SETTLE = { home: 300, fractals: 2500, shading: 2000, bezier: 1500, projection: 1200, body: 1200 };
const OUT = 'docs/screenshots';
const MAX_HEIGHT = 1400;

// A student's Bresenham for the first octant whose loop stops one pixel short (i < dx).
const SHORT_LINE = `function line(x1, y1, x2, y2, setPixel) {
  const dx = x2 - x1, dy = y2 - y1;
  let y = y1, d = 2 * dy - dx;
  for (let i = 0; i < dx; i++) {
    setPixel(x1 + i, y);
    if (d > 0) { y++; d -= 2 * dx; }
    d += 2 * dy;
  }
}`;

const port = Number(process.env.PORT ?? 4329);
if (!Number.isInteger(port) || port < 1 || port > 65535) {
  console.error(`screenshots: PORT must be a whole number from 1 to 65535, not "${process.env.PORT}"`);
  process.exit(1);
}

const outDir = mkdtempSync(join(tmpdir(), 'icg-screenshots-'));
let server;
let browser;
try {
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  server = await preview({ logLevel: 'warn', build: { outDir }, preview: { port, strictPort: false, host: '127.0.0.1' } });
  const base = server.resolvedUrls?.local[0] ?? `http://127.0.0.1:${port}/`;
  browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
  mkdirSync(OUT, { recursive: true });
  const only = process.env.ONLY?.split(','); // e.g. ONLY=line,your-code retakes just those
  for (const id of ['home', ...LABS].filter((id) => !only || only.includes(id))) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${base}#/${id === 'home' ? '' : id}`);
    await page.locator('main .page').first().waitFor();
    if (id !== 'home' && id !== 'vectors') await page.locator('main canvas').first().waitFor();
    await page.evaluate(() => document.fonts.ready.then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));
    await page.waitForTimeout(SETTLE[id] ?? 800);
    const file = join(OUT, `${id}.png`);
    // The whole page down to 1400 px: the drawings sit below the fields on most pages.
    const height = await page.evaluate(() => document.documentElement.scrollHeight);
    await page.screenshot({ path: file, fullPage: true, clip: { x: 0, y: 0, width: 1280, height: Math.min(height, MAX_HEIGHT) } });
    console.log(`wrote ${file}${errors.length ? ` (console errors: ${errors.join('; ')})` : ''}`);
    await context.close();
    if (errors.length) process.exitCode = 1;
  }
  if (!only || only.includes('your-code')) await yourCodeShot(browser, base);
} finally {
  await browser?.close();
  await new Promise((r) => (server ? server.httpServer.close(r) : r()));
  rmSync(outDir, { recursive: true, force: true });
}

/** docs/screenshots/your-code.png: the panel on #/line after a check of a line that stops one pixel short. */
async function yourCodeShot(browser, base) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(`${base}#/line`);
  await page.locator('button[data-action="your-code"]').click();
  const content = page.locator('.your-code .cm-content');
  await content.click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.press('Delete');
  await page.keyboard.insertText(SHORT_LINE);
  await page.locator('button[data-action="yc-check"]').click();
  await page.locator('[data-testid="yc-verdict"]').waitFor({ timeout: 60_000 });
  await page.waitForTimeout(300);
  const file = join(OUT, 'your-code.png');
  await page.locator('.your-code').screenshot({ path: file });
  console.log(`wrote ${file}`);
  await context.close();
}
