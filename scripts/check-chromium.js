// `npm test` first makes sure there is a browser for the e2e tests: the system's Chromium, else
// Playwright's managed Chromium, installed here with Playwright's own installer when missing.
// Only when neither can be had does it stop, with one line saying what to do.
import { spawnSync } from 'node:child_process';
import { chromium } from '@playwright/test';
import { resolveBrowser } from './chromium.js';

const found = resolveBrowser({
  managedPath: () => {
    try {
      return chromium.executablePath();
    } catch {
      return null;
    }
  },
  install: () => {
    console.error("icg: no system Chromium; installing Playwright's Chromium (npx playwright install chromium)…");
    const r = spawnSync(
      process.execPath,
      [new URL('../node_modules/@playwright/test/cli.js', import.meta.url).pathname, 'install', 'chromium'],
      {
        stdio: 'inherit',
        timeout: 10 * 60_000,
      },
    );
    return r.status === 0;
  },
});

if (!found) {
  console.error(
    'icg: no Chromium found for the e2e tests: install one (Debian: apt-get install chromium; elsewhere: npx playwright install chromium) or set CHROMIUM_PATH.',
  );
  process.exit(1);
}
if (found.source !== 'system') console.error(`icg: e2e tests use Playwright's Chromium at ${found.path}`);
