// Shared e2e fixture: fails a test on any console error or uncaught page error, and on any request
// that leaves localhost.
import { test as base, expect } from '@playwright/test';

export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: [
    async ({ page }, use) => {
      const errors: string[] = [];
      page.on('console', (m) => {
        if (m.type() === 'error') errors.push(m.text());
      });
      page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
      page.on('request', (r) => {
        const u = new URL(r.url());
        if (!['127.0.0.1', 'localhost', '[::1]'].includes(u.hostname) && !['data:', 'blob:'].includes(u.protocol))
          errors.push(`request left localhost: ${r.url()}`);
      });
      await use(errors);
      expect(errors, 'console errors / outside requests').toEqual([]);
    },
    { auto: true },
  ],
});
export { expect };
