// The script of bench/browser.html, the one page of the Chromium benches: browser.html?bench=NAME
// runs bench/NAME-browser-entry.ts (bench/browser-page.ts builds and serves the page).
import { fail } from './browser-kit.ts';

const entries: Record<string, () => Promise<unknown>> = {
  fractal: () => import('./fractal-browser-entry.ts'),
  'fractal-heavy': () => import('./fractal-heavy-browser-entry.ts'),
  shading: () => import('./shading-browser-entry.ts'),
};
const name = new URLSearchParams(location.search).get('bench') ?? '';
document.title = `${name} browser bench`;
if (Object.hasOwn(entries, name)) entries[name]().catch(fail);
else fail(`no browser bench "${name}": ?bench= takes ${Object.keys(entries).join(', ')}`);
