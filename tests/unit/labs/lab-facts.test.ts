// Each lab's facts live once, in src/labs/<id>/lab.ts: the manifest lists them in the assignment's
// order, every lab has its help, keys and picture, and the keys are not written a second time in
// the help panel's controls.
import { describe, it, expect } from 'vitest';
import { readdirSync, existsSync } from 'node:fs';
import { labs, findLab } from '../../../src/labs/index.ts';

const labsDir = new URL('../../../src/labs/', import.meta.url);

describe('the lab manifest (src/labs/index.ts)', () => {
  it('lists the eight labs in the order of the assignments, one per folder with a lab.ts', () => {
    expect(labs.map((l) => l.lab)).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    expect(labs.map((l) => l.id)).toEqual(['vectors', 'line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals']);
    const folders = readdirSync(labsDir, { withFileTypes: true })
      .filter((d) => d.isDirectory())
      .map((d) => d.name);
    expect(folders.sort()).toEqual(labs.map((l) => l.id).sort());
    for (const id of folders) expect(existsSync(new URL(`${id}/lab.ts`, labsDir)), id).toBe(true);
    expect(findLab('bezier')?.lab).toBe(6);
    expect(findLab('coming')).toBeUndefined();
  });

  it('every lab has a title, a summary, its help, a picture and a loader', () => {
    for (const l of labs) {
      expect(l.title.length, l.id).toBeGreaterThan(3);
      expect(l.summary.length, l.id).toBeGreaterThan(20);
      expect(l.help.asks, l.id).toMatch(/assignment/);
      expect(l.help.formulas.length, l.id).toBeGreaterThanOrEqual(2);
      for (const f of l.help.formulas) expect(f.tex && f.note, l.id).toBeTruthy();
      expect(l.help.tryThis.length, l.id).toBeGreaterThanOrEqual(2);
      expect(typeof l.thumbnail, l.id).toBe('function');
      expect(typeof l.load, l.id).toBe('function');
    }
  });
});

describe('the keys of each lab are written once, in lab.ts', () => {
  it('every lab lists its keys: where they work, then each key with what it does', () => {
    for (const l of labs) {
      expect(l.keys.focus, l.id).toMatch(/Tab/);
      expect(l.keys.keys.length, l.id).toBeGreaterThanOrEqual(1);
      for (const [key, does] of l.keys.keys) {
        expect(key.trim(), l.id).not.toBe('');
        expect(does.trim(), l.id).not.toBe('');
      }
      expect(new Set(l.keys.keys.map(([k]) => k)).size, `${l.id}: a key listed twice`).toBe(l.keys.keys.length);
    }
  });

  it('the help panel controls do not describe the keyboard again', () => {
    for (const l of labs)
      for (const c of l.help.controls) {
        expect(c, l.id).not.toMatch(/^Keyboard/);
        expect(c, l.id).not.toMatch(/← → ↑ ↓|←\/→|Shift\+arrows|Shift \+ arrows/);
      }
  });

  it('the labs with a canvas name their arrow keys; #/line names 1 / 2 and Space', () => {
    for (const id of ['line', 'polygon', 'body', 'projection', 'bezier', 'shading', 'fractals'])
      expect(
        findLab(id)!.keys.keys.some(([k]) => /[←→↑↓]/.test(k)),
        id,
      ).toBe(true);
    expect(findLab('line')!.keys.keys.map(([k]) => k)).toEqual(expect.arrayContaining(['1 / 2', 'Space']));
  });
});
