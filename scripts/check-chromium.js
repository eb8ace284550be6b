// `npm test` stops here with one clear line when no Chromium can be found.
import { chromiumPath } from './chromium.js';

if (!chromiumPath()) {
  console.error(
    'icg: no Chromium found for the e2e tests: install one (Debian: apt-get install chromium; elsewhere: npx playwright install chromium) or set CHROMIUM_PATH.',
  );
  process.exit(1);
}
