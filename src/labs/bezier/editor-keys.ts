// The keyboard on the views (the keys themselves: keys.ts): arrows nudge the selected point in the
// focused view's plane (Shift: by 1, else 0.1) or, with none selected, move the keyboard cursor
// of the top view; [ ] select the previous / next point, Escape none; Enter (or Insert, A) adds a
// point at the cursor; Space plays / pauses; Home / End put t at 0 / 1; Delete or Backspace over
// the page removes the selected point. The cursor is drawn only while the top view has keyboard
// focus, so mouse users and screenshots see the same picture.
import { canvasKeys, type CanvasKeys } from '../../ui/canvas-keys.ts';
import { editorKey, nudge } from './keys.ts';
import { fmt, type BezierKit } from './params.ts';
import type { Editing } from './editing.ts';
import type { Editors } from './editors.ts';

/** What the keys do to the flight. */
export interface Transport {
  readonly playing: boolean;
  toggle(): void;
  setT(t: number): void;
  /** t as the status says it. */
  readonly t: number;
}

export interface EditorKeys {
  /** The keyboard cursor while the top view shows it, else null. */
  cursor(): [number, number] | null;
}

const clampTo = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));
const EDITABLE = new Set(['INPUT', 'TEXTAREA', 'SELECT']);

export function editorKeys(kit: BezierKit, ed: Editing, views: Editors, camera: HTMLCanvasElement, transport: Transport): EditorKeys {
  const p = kit.p;
  const signal = kit.signal;
  let cursor: [number, number] = [0, 0];
  const point = (i: number) => p.pts[i].map(fmt).join(', ');

  function pageKey(e: KeyboardEvent, where: 'top' | 'side' | 'camera', say: (t: string) => void): boolean {
    const a = editorKey(e.key, ed.selected, p.pts.length);
    if (!a) return false;
    switch (a.kind) {
      case 'select':
        ed.select(a.index);
        say(a.index === null ? 'no point selected' : `point ${a.index} selected: ${point(a.index)}`);
        if (a.index !== null && where === 'top') cursor = [p.pts[a.index][0], p.pts[a.index][1]];
        return true;
      case 'add':
        if (where !== 'top') return false;
        if (ed.addAt(cursor[0], cursor[1])) say(`point ${p.pts.length - 1} added at x = ${cursor[0]}, y = ${cursor[1]}`);
        return true;
      case 'play':
        transport.toggle();
        say(transport.playing ? 'playing' : `paused at t = ${transport.t.toFixed(3)}`);
        return true;
      case 't':
        transport.setT(a.t);
        say(`t = ${a.t}`);
        return true;
    }
  }

  let topKeys: CanvasKeys | null = null;
  for (const ev of [views.top, views.side]) {
    const isTop = ev === views.top;
    const keys: CanvasKeys = canvasKeys(ev.view, {
      signal,
      say: kit.say,
      onArrow: (dx, dy) => {
        const i = ed.selected;
        if (i !== null) {
          const q = nudge(p.pts[i], ev.axes, dx / 10, dy / 10);
          ed.move(i, ev.axes, q[ev.axes[0]], q[ev.axes[1]], true);
          if (isTop) cursor = [q[0], q[1]]; // the cursor follows the point
          keys.announce(`point ${i}: ${point(i)}`);
        } else if (isTop) {
          const [u0, u1, v0, v1] = ev.range;
          cursor = [
            clampTo(Math.round((cursor[0] + dx / 10) * 100) / 100, u0, u1),
            clampTo(Math.round((cursor[1] + dy / 10) * 100) / 100, v0, v1),
          ];
          ed.touch();
          keys.announce(`cursor x = ${cursor[0]}, y = ${cursor[1]}`);
        }
      },
      onKey: (e) => pageKey(e, isTop ? 'top' : 'side', (text) => keys.announce(text)),
      onActiveChange: () => ed.touch(),
    });
    if (isTop) topKeys = keys;
  }
  camera.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      if (pageKey(e, 'camera', () => {})) e.preventDefault();
    },
    { signal },
  );
  window.addEventListener(
    'keydown',
    (e) => {
      const t = e.target as HTMLElement | null;
      if (ed.selected === null || (e.key !== 'Delete' && e.key !== 'Backspace')) return;
      if (t && (EDITABLE.has(t.tagName) || t.isContentEditable)) return;
      e.preventDefault();
      ed.remove(ed.selected);
    },
    { signal },
  );
  return { cursor: () => (topKeys?.active && ed.selected === null ? cursor : null) };
}
