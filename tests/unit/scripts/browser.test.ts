// `npm test` gets a browser itself where it can: the system's Chromium, else
// Playwright's managed Chromium (installed with Playwright's installer when missing); only when
// neither can be had does it stop with one line.
import { describe, it, expect } from 'vitest';
import { resolveBrowser } from '../../../scripts/chromium.js';

const MANAGED = '/home/u/.cache/ms-playwright/chromium-1/chrome';

function world(files: string[], installWorks: boolean) {
  const have = new Set(files);
  const calls: string[] = [];
  return {
    calls,
    deps: {
      env: {} as Record<string, string | undefined>,
      exists: (p: string) => have.has(p),
      managedPath: () => MANAGED,
      install: () => {
        calls.push('install');
        if (installWorks) have.add(MANAGED);
        return installWorks;
      },
    },
  };
}

describe('resolveBrowser', () => {
  it('takes CHROMIUM_PATH first, then /usr/bin/chromium, and installs nothing', () => {
    const w = world(['/opt/c/chrome', '/usr/bin/chromium'], true);
    w.deps.env.CHROMIUM_PATH = '/opt/c/chrome';
    expect(resolveBrowser(w.deps)).toEqual({ source: 'system', path: '/opt/c/chrome' });
    delete w.deps.env.CHROMIUM_PATH;
    expect(resolveBrowser(w.deps)).toEqual({ source: 'system', path: '/usr/bin/chromium' });
    expect(w.calls).toEqual([]);
  });

  it("uses Playwright's managed Chromium when there is no system one", () => {
    const w = world([MANAGED], false);
    expect(resolveBrowser(w.deps)).toEqual({ source: 'managed', path: MANAGED });
    expect(w.calls).toEqual([]);
  });

  it("installs Playwright's Chromium when neither is there, and uses it", () => {
    const w = world([], true);
    expect(resolveBrowser(w.deps)).toEqual({ source: 'installed', path: MANAGED });
    expect(w.calls).toEqual(['install']);
  });

  it('gives up (null) only when the install cannot get a browser either', () => {
    const w = world([], false);
    expect(resolveBrowser(w.deps)).toBeNull();
    expect(w.calls).toEqual(['install']);
  });

  it('a CHROMIUM_PATH that does not exist is passed over, not trusted', () => {
    const w = world(['/usr/bin/chromium'], false);
    w.deps.env.CHROMIUM_PATH = '/nowhere/chrome';
    expect(resolveBrowser(w.deps)).toEqual({ source: 'system', path: '/usr/bin/chromium' });
  });
});
