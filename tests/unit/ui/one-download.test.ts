// Every download on every page goes through one function, src/ui/download.ts (a blob URL on a
// temporary link, revoked after a while); the kit hands it to pages as kit.download. No other
// module makes its own blob URL link.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

const ROOT = join(__dirname, '../../..');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

describe('one download for the whole app', () => {
  it('only src/ui/download.ts makes a download link (createObjectURL with a download attribute)', () => {
    const own = files(join(ROOT, 'src'))
      .filter((f) => {
        const s = readFileSync(f, 'utf8');
        return /createObjectURL/.test(s) && /\bdownload\b\s*[:=]/.test(s);
      })
      .map((f) => relative(ROOT, f));
    expect(own).toEqual(['src/ui/download.ts']);
  });
});
