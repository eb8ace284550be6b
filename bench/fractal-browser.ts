// Browser benchmark for lab 8: `npx tsx bench/fractal-browser.ts`. Builds bench/fractal-browser.html
// with Vite, serves it on 127.0.0.1, runs it in the system Chromium (Playwright) and prints the
// numbers: plain and fast kernel on the main thread, fast kernel on Web Workers. It only measures.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';

const here = fileURLToPath(new URL('.', import.meta.url));
const outDir = process.env.ICG_BENCH_OUT ?? '/tmp/icg-fractal-browser-bench';
await build({
  root: here,
  configFile: false,
  logLevel: 'warn',
  base: './',
  worker: { format: 'es' },
  build: { outDir, emptyOutDir: true, target: 'es2022', rollupOptions: { input: join(here, 'fractal-browser.html') } },
});

const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
const server = createServer(async (req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
  try {
    const body = await readFile(join(outDir, path === '/' ? 'fractal-browser.html' : path));
    res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' }).end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
const port = (server.address() as { port: number }).port;

const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(`http://127.0.0.1:${port}/fractal-browser.html`);
  await page.waitForFunction(() => (window as unknown as { __bench?: unknown }).__bench, null, { timeout: 300_000 });
  const r = (await page.evaluate(() => (window as unknown as { __bench: unknown }).__bench)) as { lines?: string[]; error?: string };
  if (r.error) throw new Error(r.error);
  console.log(`## fractal (Chromium ${browser.version()})`);
  for (const l of r.lines ?? []) console.log(l);
} finally {
  await browser.close();
  server.close();
}
