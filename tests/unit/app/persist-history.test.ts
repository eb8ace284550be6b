// The per-page history of replaced states ("Earlier work") and storage that
// refuses writes, against an in-memory localStorage that can be made full or blocked.
import { describe, it, expect, beforeEach, afterEach } from 'vitest';
import fc from 'fast-check';
import {
  keepState,
  dropState,
  loadHistory,
  loadState,
  saveState,
  onStorageProblem,
  summarize,
  storageProblemText,
  HISTORY_MAX,
} from '../../../src/app/persist.ts';

class MemoryStorage {
  map = new Map<string, string>();
  full = false;
  get length() {
    return this.map.size;
  }
  key(i: number) {
    return [...this.map.keys()][i] ?? null;
  }
  getItem(k: string) {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    if (this.full) throw Object.assign(new Error('The quota has been exceeded.'), { name: 'QuotaExceededError' });
    this.map.set(k, String(v));
  }
  removeItem(k: string) {
    this.map.delete(k);
  }
  clear() {
    this.map.clear();
  }
}
const g = globalThis as Record<string, unknown>;
let mem: MemoryStorage;
let heard: string[];
beforeEach(() => {
  mem = new MemoryStorage();
  g.localStorage = mem;
  heard = [];
  onStorageProblem((w) => heard.push(w));
});
afterEach(() => {
  delete g.localStorage;
  onStorageProblem(() => {});
});

describe('Earlier work: the history of replaced states', () => {
  it('keeps every replaced state newest first, each query once, the defaults not at all', () => {
    keepState('line', 'x1=77', 'link', 1000);
    keepState('line', 'x1=11', 'link', 2000);
    keepState('line', '', 'reset', 3000);
    keepState('line', 'x1=77', 'import', 4000);
    expect(loadHistory('line')).toEqual([
      { q: 'x1=77', t: 4000, why: 'import' },
      { q: 'x1=11', t: 2000, why: 'link' },
    ]);
    expect(loadHistory('polygon')).toEqual([]);
    dropState('line', 'x1=77');
    expect(loadHistory('line').map((e) => e.q)).toEqual(['x1=11']);
  });
  it(`property: whatever is kept, the list holds the last ${HISTORY_MAX} distinct states, newest first`, () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 40 }), { maxLength: 80 }), (qs) => {
        mem.clear();
        qs.forEach((n, i) => keepState('p', `x=${n}`, 'link', i + 1));
        const want: string[] = [];
        for (const n of [...qs].reverse()) if (!want.includes(`x=${n}`)) want.push(`x=${n}`);
        expect(loadHistory('p').map((e) => e.q)).toEqual(want.slice(0, HISTORY_MAX));
      }),
    );
  });
  it('reads the one "previous" slot of the older version, and a damaged list as empty', () => {
    mem.setItem('icg-lab:v1:previous:vectors', 'eq=1,2');
    expect(loadHistory('vectors')).toEqual([{ q: 'eq=1,2', t: 0, why: 'earlier' }]);
    keepState('vectors', 'eq=3', 'link', 5);
    expect(loadHistory('vectors').map((e) => e.q)).toEqual(['eq=3', 'eq=1,2']);
    expect(mem.getItem('icg-lab:v1:previous:vectors')).toBeNull(); // moved into the list
    for (const bad of ['{', '[1,2]', '[{"q":1}]', '[{"q":"a","t":1e300,"why":"link"}]', '[{"q":"a","t":1,"why":"toString"}]']) {
      mem.setItem('icg-lab:v1:history:x', bad);
      expect(loadHistory('x')).toEqual([]);
    }
  });
});

describe('storage that refuses writes', () => {
  it('a full storage: saving reports why, never throws, and reading still works', () => {
    saveState('line', 'x1=1');
    mem.full = true;
    expect(saveState('line', 'x1=2')).toBe(false);
    keepState('line', 'x1=3', 'link');
    expect(loadState('line')).toBe('x1=1');
    expect(heard).toHaveLength(2);
    expect(heard[0]).toMatch(/full \(QuotaExceededError\)/);
  });
  it('blocked storage (the getter throws): reads give nothing, writes report it', () => {
    Object.defineProperty(g, 'localStorage', {
      configurable: true,
      get() {
        throw Object.assign(new Error('insecure'), { name: 'SecurityError' });
      },
    });
    expect(loadState('line')).toBeNull();
    expect(loadHistory('line')).toEqual([]);
    expect(saveState('line', 'x1=2')).toBe(false);
    expect(heard).toEqual([storageProblemText({ name: 'SecurityError' })]);
    expect(heard[0]).toMatch(/blocks storage/);
    Object.defineProperty(g, 'localStorage', { configurable: true, writable: true, value: mem });
  });
});

describe('summarize: a state in one line', () => {
  it('names what differs from the defaults, shortened', () => {
    const base = new URLSearchParams('x1=10&y1=10&algo=integer');
    expect(summarize('x1=77&y1=10&algo=integer', base)).toBe('x1=77');
    expect(summarize('x1=10&y1=10&algo=integer', base)).toBe('the assignment’s example');
    expect(summarize('eq=1,1,1,5,-1,-2,1,-2,2,1,3,13')).toBe('eq=1,1,1,5,-1,-2,1,-2,2,1,…');
    expect(summarize('a=1&b=2&c=3&d=4&e=5&f=6&g=7&h=8&i=9&j=10&k=11&l=12&m=13&n=14&o=15&p=16', undefined, 20)).toBe(
      'a=1, b=2, c=3, d=4, …',
    );
  });
});
