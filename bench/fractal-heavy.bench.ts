// Lab 8's heavy view in the browser, as part of `npm run bench`: both panels at
// 2048 × 2048, m = 20 000, rendering on Web Workers in the system Chromium while the main thread is
// watched (bench/fractal-heavy-browser-entry.ts): the longest main-thread task (bound: about 250 ms),
// tasks over 50 ms, presents per second and how late a 0 ms timer fires. The same part as
// `npx tsx bench/fractal-browser.ts fractal-heavy`; without a Chromium it says so and measures nothing.
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';
import { serveBenchPage, runBenchPage } from './browser-page.ts';

const path = chromiumPath();
if (!path) {
  console.log('no Chromium found (/usr/bin/chromium or CHROMIUM_PATH): the heavy view is not measured');
} else {
  const server = await serveBenchPage(process.env.ICG_BENCH_OUT ?? '/tmp/icg-fractal-heavy-bench');
  const browser = await chromium.launch({ executablePath: path, args: chromiumArgs });
  try {
    console.log(`Chromium ${browser.version()}`);
    for (const l of await runBenchPage(await browser.newPage(), server.url, 'fractal-heavy')) console.log(l);
  } finally {
    await browser.close();
    server.close();
  }
}
