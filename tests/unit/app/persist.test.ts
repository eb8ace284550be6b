import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { loadState, saveState } from '../../../src/app/persist.ts';
import { stateFile, parseStateFile } from '../../../src/formats/state-file.ts';

describe('page state files', () => {
  it('round-trip: export then import gives the same parameters', () => {
    const q = new URLSearchParams('points=50,200 150,350&test=150,200');
    const r = parseStateFile(JSON.stringify(stateFile('polygon', q)), 'polygon');
    expect(r.ok && r.query.toString()).toBe(q.toString());
  });
  it('refuse a file for another page, non-JSON and foreign JSON with a message', () => {
    const good = JSON.stringify(stateFile('line', new URLSearchParams('x1=1')));
    expect(parseStateFile(good, 'polygon')).toEqual({ ok: false, error: 'the file is for the page #/line, not #/polygon' });
    expect(parseStateFile('{', 'line')).toMatchObject({ ok: false, error: expect.stringMatching(/not JSON/) });
    expect(parseStateFile('{"a":1}', 'line')).toMatchObject({ ok: false, error: expect.stringMatching(/not an ICG Lab state file/) });
    expect(parseStateFile('{"app":"icg-lab","route":"line","params":{"x":{"y":1}}}', 'line')).toMatchObject({ ok: false });
  });
  it('never throws on any text (property)', () =>
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.json()), (t) => {
        parseStateFile(t, 'line');
      }),
      { numRuns: 500 },
    ));
  it('without localStorage (Node, disabled storage) nothing is kept and nothing throws', () => {
    saveState('line', 'x1=3');
    expect(loadState('line')).toBeNull();
  });
});
