// The keyboard of #/bezier: the editor keys (select, add, play, t) and the nudge.
import { describe, it, expect } from 'vitest';
import { editorKey, nudge } from '../../../src/labs/bezier/keys.ts';

describe('#/bezier: the editor keys', () => {
  it('[ and ] walk the points and wrap; from none, ] is the first and [ the last; Escape deselects', () => {
    expect(editorKey(']', null, 5)).toEqual({ kind: 'select', index: 0 });
    expect(editorKey('[', null, 5)).toEqual({ kind: 'select', index: 4 });
    expect(editorKey(']', 4, 5)).toEqual({ kind: 'select', index: 0 });
    expect(editorKey('[', 0, 5)).toEqual({ kind: 'select', index: 4 });
    expect(editorKey('Escape', 2, 5)).toEqual({ kind: 'select', index: null });
    expect(editorKey('Escape', null, 5)).toBeNull();
  });
  it('Enter adds, Space plays, Home / End set t', () => {
    expect(editorKey('Enter', null, 3)).toEqual({ kind: 'add' });
    expect(editorKey(' ', 1, 3)).toEqual({ kind: 'play' });
    expect(editorKey('Home', 1, 3)).toEqual({ kind: 't', t: 0 });
    expect(editorKey('End', null, 3)).toEqual({ kind: 't', t: 1 });
    expect(editorKey('q', null, 3)).toBeNull();
  });
  it('nudge moves only the view’s two axes, rounded to 0.01', () => {
    expect(nudge([1, 2, 3], [0, 1], 0.1, -1)).toEqual([1.1, 1, 3]);
    expect(nudge([1, 2, 3], [0, 2], 0, 0.1)).toEqual([1, 2, 3.1]);
  });
});
