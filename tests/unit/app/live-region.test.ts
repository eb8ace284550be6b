// What a key or a drag on a canvas did is said in one polite live region per page, the kit's
// (kit.say); no canvas widget or lab makes its own (several regions speaking at once are read in
// an order no one chose). The visible status lines that are live for their own sake are listed.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

const ROOT = join(__dirname, '../../..');
const ALLOWED = new Set(['src/labs/fractals/panel.ts']); // the panel's visible status line (rendering, zoom limit)

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

describe('one live region for what the canvas did', () => {
  it('src/ui and src/labs make no polite live region of their own (the kit has the page’s)', () => {
    const own = [...files(join(ROOT, 'src/ui')), ...files(join(ROOT, 'src/labs'))]
      .map((f) => relative(ROOT, f))
      .filter((f) => !ALLOWED.has(f) && /'aria-live': 'polite'/.test(readFileSync(join(ROOT, f), 'utf8')));
    expect(own).toEqual([]);
  });
});
