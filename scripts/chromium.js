// Which Chromium the e2e tests, benchmarks and screenshots use, and the flags it needs here.
// Order: CHROMIUM_PATH, the system's Chromium, Playwright's own managed Chromium (installed with
// Playwright's installer when it is missing). Debian's package is what CI's machines can reach.
import { existsSync } from 'node:fs';

export const chromiumArgs = [
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

const SYSTEM_PATHS = ['/usr/bin/chromium', '/usr/bin/chromium-browser'];

/** The system Chromium (CHROMIUM_PATH first), or null: then Playwright's managed one is used. */
export function chromiumPath(env = process.env, exists = existsSync) {
  for (const c of [env.CHROMIUM_PATH, ...SYSTEM_PATHS]) if (c && exists(c)) return c;
  return null;
}

/**
 * Finds a browser for the tests: the system's, else Playwright's managed Chromium, installing that
 * when missing. Returns `{ source, path }` or null when no browser can be had. Dependencies are
 * passed in so the order can be tested without touching the machine.
 */
export function resolveBrowser({ env = process.env, exists = existsSync, managedPath, install }) {
  const system = chromiumPath(env, exists);
  if (system) return { source: 'system', path: system };
  const managed = managedPath();
  if (managed && exists(managed)) return { source: 'managed', path: managed };
  if (!install()) return null;
  const after = managedPath();
  return after && exists(after) ? { source: 'installed', path: after } : null;
}
