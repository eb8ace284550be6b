// Browser benchmark for lab 8: `npx tsx bench/fractal-browser.ts`. Builds and serves the bench page
// (bench/browser-page.ts), runs bench/fractal-browser-entry.ts in the system Chromium (Playwright) and
// prints the numbers: plain and fast kernel on the main thread, fast kernel on Web Workers. It only measures.
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';
import { serveBenchPage, runBenchPage } from './browser-page.ts';

const server = await serveBenchPage(process.env.ICG_BENCH_OUT ?? '/tmp/icg-fractal-browser-bench');
const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
try {
  const lines = await runBenchPage(await browser.newPage(), server.url, 'fractal');
  console.log(`## fractal (Chromium ${browser.version()})`);
  for (const l of lines) console.log(l);
} finally {
  await browser.close();
  server.close();
}
