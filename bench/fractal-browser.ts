// Browser benchmark for lab 8: `npx tsx bench/fractal-browser.ts`. Builds and serves the bench page
// (bench/browser-page.ts), runs bench/fractal-browser-entry.ts in the system Chromium (Playwright) and
// prints the numbers: plain and fast kernel on the main thread, fast kernel on Web Workers; then the
// heavy view (bench/fractal-heavy-browser-entry.ts): the longest main-thread task and the presents per
// second while both panels render 2048 × 2048 at m = 20 000. It only measures.
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';
import { serveBenchPage, runBenchPage } from './browser-page.ts';

const server = await serveBenchPage(process.env.ICG_BENCH_OUT ?? '/tmp/icg-fractal-browser-bench');
const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
try {
  const only = process.argv[2]; // 'fractal' or 'fractal-heavy': just that part
  for (const name of ['fractal', 'fractal-heavy'].filter((n) => !only || n === only)) {
    const lines = await runBenchPage(await browser.newPage(), server.url, name);
    console.log(`## ${name} (Chromium ${browser.version()})`);
    for (const l of lines) console.log(l);
  }
} finally {
  await browser.close();
  server.close();
}
