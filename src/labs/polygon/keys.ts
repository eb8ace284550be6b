// The keys: on the page outside any control, Enter closes and Backspace removes the last vertex;
// on the canvas a keyboard cursor (shown only while the canvas has keyboard focus) adds, picks up
// and carries vertices, places V and walks the scanlines (the list is in lab.ts).
import type { CanvasView } from '../../ui/canvas-view.ts';
import { canvasKeys, type CanvasKeys } from '../../ui/canvas-keys.ts';
import { WIDTH, HEIGHT, type PolyKit } from './params.ts';
import { vertexName, stepText, type Edits } from './model.ts';

/** The keyboard cursor and the vertex it carries (picked up by Enter / Space on it), or -1. */
export interface Cursor {
  x: number;
  y: number;
  grab: number;
}

export function newCursor(kit: PolyKit): Cursor {
  const last = kit.p.pts[kit.p.pts.length - 1];
  return last ? { x: last[0], y: last[1], grab: -1 } : { x: Math.floor(WIDTH / 2), y: Math.floor(HEIGHT / 2), grab: -1 };
}

/** Enter (close) and Backspace (undo) on the page itself (no control focused): a mouse user clicking vertices needs no canvas focus. */
export function pageKeys(kit: PolyKit, edit: Edits, cursor: Cursor): void {
  const onKey = (e: KeyboardEvent) => {
    const t = e.target as HTMLElement | null;
    if (t && t !== document.body && t !== document.documentElement) return;
    if (e.key === 'Enter') edit.close();
    else if (e.key === 'Backspace' && kit.p.pts.length) {
      cursor.grab = -1;
      edit.undo();
    } else return;
    e.preventDefault();
  };
  window.addEventListener('keydown', onKey, { signal: kit.signal });
}

export function canvasCursorKeys(kit: PolyKit, view: CanvasView, edit: Edits, cur: Cursor, hint: (text: string) => void): CanvasKeys {
  const p = kit.p;
  const where = () => `cursor x = ${cur.x}, y = ${cur.y}`;
  const name = (i: number) => vertexName(p, i) || `V${i}`;
  const drop = () => {
    const i = cur.grab;
    cur.grab = -1;
    kit.changed();
    keys.announce(`${name(i)} put down at (${cur.x}, ${cur.y})`);
  };
  const say = (text: string) => {
    hint(text);
    keys.announce(text);
  };
  const test = () => {
    edit.test(cur.x, cur.y);
    keys.announce(`test point V = (${cur.x}, ${cur.y})`);
  };
  /** Enter / Space on the canvas: what a click at the cursor does. */
  const click = () => {
    if (cur.grab >= 0) return drop();
    const { x, y } = cur;
    if (p.mode === 'test') return test();
    if (p.pts.length > 0 && p.pts[0][0] === x && p.pts[0][1] === y && edit.canClose()) {
      edit.close();
      return keys.announce('polygon closed');
    }
    const on = p.pts.findIndex(([vx, vy]) => vx === x && vy === y);
    if (on >= 0) {
      cur.grab = on;
      view.drawOverlay();
      return keys.announce(`${name(on)} picked up: the arrow keys move it, Enter, Space or Escape puts it down`);
    }
    const why = edit.add(x, y);
    if (why === 'closed') say('The polygon is closed: Enter on a vertex picks it up, Delete clears, T moves V, Backspace reopens.');
    else if (why) say(why);
    else keys.announce(`V${p.pts.length - 1} = (${x}, ${y})`);
  };
  const edits = editKeys(p, edit, cur, (t) => keys.announce(t));
  const keys = canvasKeys(view, {
    signal: kit.signal,
    say: kit.say,
    onActiveChange: (on) => {
      if (!on && cur.grab >= 0) drop();
      view.drawOverlay();
      if (on) keys.announce(where());
    },
    onArrow: (dx, dy) => {
      cur.x = Math.max(0, Math.min(WIDTH - 1, cur.x + dx));
      cur.y = Math.max(0, Math.min(HEIGHT - 1, cur.y + dy));
      if (cur.grab >= 0 && cur.grab < p.pts.length) {
        edit.move(cur.grab, cur.x, cur.y, false); // a picked-up vertex goes with the cursor
        return keys.announce(`${name(cur.grab)} = (${cur.x}, ${cur.y})`);
      }
      view.drawOverlay();
      keys.announce(where());
    },
    onKey: (e, wasActive) => {
      const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
      if (k === 'Enter' && !wasActive) return (edit.close(), 'handled'); // focused by the mouse: Enter closes, as on the page
      if (k === 'Enter' || k === ' ') return (click(), true);
      if (k === 'Escape' && cur.grab >= 0) return (drop(), true);
      if (k === 't') return (test(), true);
      if (k === 'Home') {
        if (p.pts.length) {
          [cur.x, cur.y] = p.pts[0];
          view.drawOverlay();
          keys.announce(`${where()} (on V0)`);
        }
        return true;
      }
      if (edits[k]) return (edits[k](), 'handled');
      return false;
    },
  });
  return keys;
}

/** Keys that work on the polygon whether or not the cursor is shown ('handled'). */
function editKeys(p: PolyKit['p'], edit: Edits, cur: Cursor, announce: (text: string) => void): Record<string, () => void> {
  return {
    c: () => (edit.close(), announce(p.closed ? 'polygon closed' : 'a polygon needs three vertices')),
    Backspace: () => {
      if (!p.pts.length) return;
      cur.grab = -1;
      edit.undo();
      announce(`${p.pts.length} vertices`);
    },
    Delete: () => ((cur.grab = -1), edit.clear(), announce('cleared')),
    ']': () => (edit.step(1), announce(stepText(p))),
    '[': () => (edit.step(-1), announce(stepText(p))),
    '\\': () => (edit.allScanlines(), announce('all scanlines')),
  };
}
