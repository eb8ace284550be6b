// Screenshot a page of a running app: node scripts/screenshot.js <url> <out.png> [width] [height] [--full]
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from './chromium.js';

const [url, out, w = '1280', hgt = '900', full] = process.argv.slice(2);
if (!url || !out) {
  console.error('usage: node scripts/screenshot.js <url> <out.png> [width] [height] [--full]');
  process.exit(2);
}
const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(hgt) } });
page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
await page.goto(url);
await page.waitForTimeout(1500);
await page.screenshot({ path: out, fullPage: full === '--full' });
await browser.close();
