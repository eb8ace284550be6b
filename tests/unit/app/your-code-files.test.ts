// "Your code" beside the page's state: kept per lab and function in localStorage (never in the
// link), carried by the exported state file and read back from it; old files without code import.
import { describe, it, expect, beforeEach } from 'vitest';
import { stateFile, parseStateFile } from '../../../src/formats/state-file.ts';
import { codesOf, loadCode, saveCode } from '../../../src/app/your-code/store.ts';

class MemoryStorage {
  private m = new Map<string, string>();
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
    this.m.set(k, v);
  }
  removeItem(k: string) {
    this.m.delete(k);
  }
}

describe('the state file carries the code', () => {
  it('round-trips the code with the parameters', () => {
    const code = { line: 'function line() {}\n' };
    const f = stateFile('line', new URLSearchParams('x1=3'), code);
    expect(f.code).toEqual(code);
    const r = parseStateFile(JSON.stringify(f), 'line');
    expect(r).toEqual({ ok: true, query: new URLSearchParams('x1=3'), code });
  });
  it('round-trips the Python code kept beside the JavaScript (line.py)', () => {
    const code = { line: 'function line() {}\n', 'line.py': 'def line(x1, y1, x2, y2, setPixel):\n    pass\n' };
    const r = parseStateFile(JSON.stringify(stateFile('line', new URLSearchParams(''), code)), 'line');
    expect(r).toEqual({ ok: true, query: new URLSearchParams(''), code });
  });
  it('leaves "code" out when there is none, and reads old files without it', () => {
    expect(stateFile('line', new URLSearchParams('x1=3'), {})).not.toHaveProperty('code');
    const old = '{"app":"icg-lab","version":1,"route":"line","params":{"x1":"3"}}';
    expect(parseStateFile(old, 'line')).toEqual({ ok: true, query: new URLSearchParams('x1=3'), code: {} });
  });
  it('refuses code that is not { name: text }', () => {
    const base = { app: 'icg-lab', version: 1, route: 'line', params: {} };
    const bad = (code: unknown) => parseStateFile(JSON.stringify({ ...base, code }), 'line');
    expect(bad([1])).toMatchObject({ ok: false, error: expect.stringMatching(/not a list/) });
    expect(bad({ line: 3 })).toMatchObject({ ok: false, error: 'the code of "line" is not text' });
    expect(bad({ 'a b': '' })).toMatchObject({ ok: false, error: expect.stringMatching(/not a JavaScript name/) });
    expect(bad({ line: 'x'.repeat(200_001) })).toMatchObject({ ok: false, error: expect.stringMatching(/too long/) });
  });
});

describe('the code kept in the browser', () => {
  beforeEach(() => {
    (globalThis as { localStorage?: unknown }).localStorage = new MemoryStorage();
  });
  it('per lab and function, listed for the export, forgotten on reset', () => {
    expect(loadCode('line', 'line')).toBeNull();
    expect(saveCode('line', 'line', 'A')).toBeNull();
    saveCode('polygon', 'edges', 'B');
    saveCode('polygon', 'fillPolygon', 'C');
    expect(loadCode('line', 'line')).toBe('A');
    expect(localStorage.getItem('icg:code:line:line')).toBe('A');
    expect(codesOf('polygon')).toEqual({ edges: 'B', fillPolygon: 'C' });
    saveCode('line', 'line', null);
    expect(codesOf('line')).toEqual({});
  });
  it('reports a refused write instead of throwing', () => {
    const s = new MemoryStorage();
    s.setItem = () => {
      throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
    };
    (globalThis as { localStorage?: unknown }).localStorage = s;
    expect(saveCode('line', 'line', 'A')).toMatch(/full \(QuotaExceededError\)/);
  });
});
