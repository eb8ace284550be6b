// Node side of the Chromium benches (bench/fractal-browser.ts, bench/shading-browser.ts): builds
// bench/browser.html with Vite, serves the build on 127.0.0.1, and runs one bench in a page.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import type { Page } from '@playwright/test';

const here = fileURLToPath(new URL('.', import.meta.url));
const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };

/** Builds the bench page into outDir and serves it; `url` is the page's address (add ?bench=NAME). */
export async function serveBenchPage(outDir: string): Promise<{ url: string; close: () => void }> {
  await build({
    root: here,
    configFile: false,
    logLevel: 'warn',
    base: './',
    worker: { format: 'es' },
    build: { outDir, emptyOutDir: true, target: 'es2022', rollupOptions: { input: join(here, 'browser.html') } },
  });
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    try {
      const body = await readFile(join(outDir, path === '/' ? 'browser.html' : path));
      res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const port = (server.address() as { port: number }).port;
  return { url: `http://127.0.0.1:${port}/browser.html`, close: () => server.close() };
}

/** Runs bench NAME (bench/NAME-browser-entry.ts) in page and returns the lines it printed. */
export async function runBenchPage(page: Page, url: string, name: string): Promise<string[]> {
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(`${url}?bench=${name}`);
  await page.waitForFunction(() => (window as unknown as { __bench?: unknown }).__bench, null, { timeout: 300_000 });
  const r = (await page.evaluate(() => (window as unknown as { __bench: unknown }).__bench)) as { lines?: string[]; error?: string };
  if (r.error) throw new Error(r.error);
  return r.lines ?? [];
}
