// Python on the Your code panel, in the system Chromium: the app built with Vite (Pyodide's files
// inside it) and served on 127.0.0.1; on #/line, the time from choosing Python to the first Run's
// answer (fetching Pyodide from our origin, starting it in the sandbox's worker, one case), a
// second Run (Pyodide started again from the bytes the page holds), and a 300-case Check of a right
// line(). Without a Chromium it says so and measures nothing.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { chromium, type Page } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';
import { RIGHT_LINE } from '../tests/python-line.ts';

const root = fileURLToPath(new URL('..', import.meta.url));
const outDir = process.env.ICG_BENCH_OUT ?? '/tmp/icg-python-bench';
const types: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
};

async function timed(page: Page, action: string, result: string): Promise<number> {
  await page.evaluate(() => document.querySelectorAll('.yc-out > *').forEach((n) => n.remove()));
  const t0 = Date.now();
  await page.locator(`button[data-action="${action}"]`).click();
  await page.locator(result).first().waitFor({ timeout: 300_000 });
  return Date.now() - t0;
}

const path = chromiumPath();
if (!path) {
  console.log('no Chromium found (/usr/bin/chromium or CHROMIUM_PATH): Python on the page is not measured');
} else {
  await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = createServer(async (req, res) => {
    let p = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    if (p === '/') p = '/index.html';
    try {
      const body = await readFile(join(outDir, p));
      res.writeHead(200, { 'content-type': types[extname(p)] ?? 'application/octet-stream', 'content-length': body.length }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const url = `http://127.0.0.1:${(server.address() as { port: number }).port}/#/line`;
  const browser = await chromium.launch({ executablePath: path, args: chromiumArgs });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1400 } });
    await page.goto(url);
    await page.locator('button[data-action="your-code"]').click();
    await page.locator('.your-code .cm-content').waitFor();
    const t0 = Date.now();
    await page.locator('select[data-action="yc-language"]').selectOption('python');
    await page.locator('button[data-action="yc-run"]').click();
    await page.locator('[data-testid="yc-run"], .yc-out .yc-problem').first().waitFor({ timeout: 300_000 });
    const first = Date.now() - t0;
    // choosing Python put Python's starter in the editor: the right line() again
    await page.locator('.your-code .cm-content').click();
    await page.keyboard.press('ControlOrMeta+a');
    await page.keyboard.press('Delete');
    await page.keyboard.insertText(RIGHT_LINE);
    const again = await timed(page, 'yc-run', '[data-testid="yc-run"], .yc-out .yc-problem');
    const checkMs = await timed(page, 'yc-check', '[data-testid="yc-verdict"]');
    const verdict = await page.locator('[data-testid="yc-verdict"]').textContent();
    console.log(`Chromium ${browser.version()}`);
    console.log(`python: choose Python to the first Run's answer (fetch Pyodide, start it, one case): ${first} ms`);
    console.log(`python: a second Run (Pyodide started again in a fresh worker from the page's bytes): ${again} ms`);
    console.log(`python: Check of a right line(), 300 cases: ${checkMs} ms (${verdict})`);
  } finally {
    await browser.close();
    server.close();
  }
}
