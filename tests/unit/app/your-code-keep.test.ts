// "Your code" never loses a version: what an import, a reset, another tab or an emptied editor
// replaces goes into the page's code history (shown in "Earlier work"), too long a text is refused
// instead of cut, and a write the browser refuses leaves the last good version kept.
import { describe, it, expect, beforeEach } from 'vitest';
import { loadCode, saveCode, MAX_CODE_CHARS, loadChosen, saveChosen } from '../../../src/app/your-code/store.ts';
import { codeKeeper, keepCode, loadCodeHistory, restoreCode, importCode } from '../../../src/app/your-code/keep.ts';

class MemoryStorage {
  m = new Map<string, string>();
  /** Writes of more characters than this throw QuotaExceededError (a full storage still takes small writes). */
  limit = Infinity;
  get length() {
    return this.m.size;
  }
  key(i: number) {
    return [...this.m.keys()][i] ?? null;
  }
  getItem(k: string) {
    return this.m.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    if (v.length > this.limit) throw Object.assign(new Error('The quota has been exceeded.'), { name: 'QuotaExceededError' });
    this.m.set(k, v);
  }
  removeItem(k: string) {
    this.m.delete(k);
  }
}
let store: MemoryStorage;
beforeEach(() => {
  store = new MemoryStorage();
  (globalThis as { localStorage?: unknown }).localStorage = store;
});

const STARTER = 'function line() {}\n';

describe('saving the editor’s text', () => {
  it('refuses code over 200,000 characters instead of cutting it; the kept version stays', () => {
    const k = codeKeeper('line', 'line', STARTER);
    expect(k.save('// short')).toBeNull();
    const why = k.save('x'.repeat(MAX_CODE_CHARS + 1));
    expect(why).toMatch(/200,001 characters.*over the 200,000/);
    expect(loadCode('line', 'line')).toBe('// short');
    expect(saveCode('line', 'line', 'y'.repeat(MAX_CODE_CHARS + 1))).toMatch(/over the 200,000/);
    expect(loadCode('line', 'line')).toBe('// short');
  });

  it('keeps another tab’s newer code in the history before this tab’s write replaces it', () => {
    const mine = codeKeeper('line', 'line', STARTER);
    expect(mine.save('// mine')).toBeNull();
    saveCode('line', 'line', '// the other tab’s'); // another tab wrote, this one did not hear it
    expect(mine.save('// mine, one more character')).toBeNull();
    expect(loadCode('line', 'line')).toBe('// mine, one more character');
    expect(loadCodeHistory('line')).toMatchObject([{ name: 'line', code: '// the other tab’s', why: 'other-tab' }]);
    // once heard (the editor shows it), it is this tab's own again
    saveCode('line', 'line', '// heard');
    mine.heard('// heard');
    expect(mine.save('// heard!')).toBeNull();
    expect(loadCodeHistory('line')).toHaveLength(1);
  });

  it('an emptied editor keeps the code it replaces; with storage full the last good version stays', () => {
    const k = codeKeeper('line', 'line', STARTER);
    expect(k.save('// good')).toBeNull();
    store.limit = 100;
    expect(k.save('')).toBeNull(); // select all, Delete: allowed, the good code goes into the history
    expect(loadCodeHistory('line')).toMatchObject([{ code: '// good', why: 'cleared' }]);
    const why = k.save('// big\n'.repeat(50));
    expect(why).toMatch(/full/);
    expect(loadCode('line', 'line')).toBe('// good'); // not the empty edit on the way
    expect(loadCodeHistory('line')).toEqual([]); // it is the kept code again, not twice
  });

  it('an emptied editor is not kept when its code cannot go into the history first', () => {
    const k = codeKeeper('line', 'line', STARTER);
    expect(k.save('// good code of some length')).toBeNull();
    store.limit = 40; // the history entry does not fit
    expect(k.save('')).toMatch(/full/);
    expect(loadCode('line', 'line')).toBe('// good code of some length');
  });
});

describe('replacing the code', () => {
  it('Reset keeps the replaced code (not the starter) and restoring brings it back, keeping the current in turn', () => {
    const k = codeKeeper('line', 'line', STARTER);
    k.save('// mine');
    expect(k.replace('// mine', null, 'reset')).toBeNull();
    expect(loadCode('line', 'line')).toBeNull();
    expect(k.kept).toBeNull();
    expect(loadCodeHistory('line')).toMatchObject([{ code: '// mine', why: 'reset' }]);
    expect(k.replace(STARTER, null, 'reset')).toBeNull(); // the starter is nothing to keep
    expect(loadCodeHistory('line')).toHaveLength(1);
    saveCode('line', 'line', '// later');
    const [e] = loadCodeHistory('line');
    expect(restoreCode('line', e)).toBeNull();
    expect(loadCode('line', 'line')).toBe('// mine');
    expect(loadCodeHistory('line')).toMatchObject([{ code: '// later', why: 'restore' }]);
  });

  it('an import keeps the code it replaces; the same code is kept once', () => {
    saveCode('polygon', 'edges', '// mine');
    expect(importCode('polygon', { edges: '// imported', fillPolygon: '// new' })).toEqual([]);
    expect(loadCode('polygon', 'edges')).toBe('// imported');
    expect(loadCode('polygon', 'fillPolygon')).toBe('// new');
    expect(loadCodeHistory('polygon')).toMatchObject([{ name: 'edges', code: '// mine', why: 'import' }]);
    keepCode('polygon', 'edges', '// mine', 'reset');
    expect(loadCodeHistory('polygon')).toMatchObject([{ name: 'edges', code: '// mine', why: 'reset' }]);
  });

  it('a reset is refused when the code cannot be kept first', () => {
    const k = codeKeeper('line', 'line', STARTER);
    k.save('// mine, long enough not to fit');
    store.limit = 20;
    expect(k.replace('// mine, long enough not to fit', null, 'reset')).toMatch(/full/);
    expect(loadCode('line', 'line')).toBe('// mine, long enough not to fit');
  });

  it('a damaged history reads as empty', () => {
    store.setItem('icg:code-history:line', '{not json');
    expect(loadCodeHistory('line')).toEqual([]);
    store.setItem('icg:code-history:line', JSON.stringify([{ name: 'line', code: 3, t: 0, why: 'reset' }, null]));
    expect(loadCodeHistory('line')).toEqual([]);
  });
});

describe('the chosen function', () => {
  it('is kept per page', () => {
    expect(loadChosen('polygon')).toBeNull();
    saveChosen('polygon', 'fillPolygon');
    expect(loadChosen('polygon')).toBe('fillPolygon');
    expect(loadChosen('line')).toBeNull();
  });
});
