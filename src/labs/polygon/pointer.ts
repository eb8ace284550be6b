// The mouse on the canvas: a click adds a vertex (on V0 it closes), Shift-click or the test mode
// places V, a vertex is dragged with the shared drag helper, a double click closes.
import type { CanvasView } from '../../ui/canvas-view.ts';
import { attachDrag, nearestHandle } from '../../ui/drag.ts';
import { WIDTH, HEIGHT, type PolyKit } from './params.ts';
import type { Edits } from './model.ts';
import type { Cursor } from './keys.ts';

const clamp = (v: number, hi: number) => Math.max(0, Math.min(hi, v));

export function attachPointer(kit: PolyKit, view: CanvasView, edit: Edits, cursor: Cursor, hint: (text: string) => void): void {
  const p = kit.p;
  const hit = (x: number, y: number, touch: boolean): number =>
    nearestHandle(
      p.pts.map(([px, py]) => view.pixelCentre(px, py)),
      x,
      y,
      Math.max(touch ? 20 : 8, view.scale * 2), // a finger is wider than a cursor
    );
  attachDrag<number>(view.canvas, {
    signal: kit.signal,
    cursor: { idle: 'crosshair' },
    grab: ({ x, y, event }) => {
      const q = view.toPixel(event);
      if (!q.inside) return null;
      view.canvas.focus({ preventScroll: true });
      cursor.x = q.x;
      cursor.y = q.y; // the keyboard cursor continues from the last click
      if (event.shiftKey || p.mode === 'test') {
        edit.test(q.x, q.y);
        return null;
      }
      const i = hit(x, y, event.pointerType === 'touch');
      if (i === 0 && edit.canClose()) {
        edit.close();
        return null;
      }
      if (i >= 0) return i;
      const why = edit.add(q.x, q.y);
      if (why) hint(why === 'closed' ? 'The polygon is closed: drag a vertex, Shift-click to move V, or Clear to start a new one.' : why);
      return null;
    },
    move: (drag, { event }) => {
      const q = view.toPixel(event);
      edit.move(drag, clamp(q.x, WIDTH - 1), clamp(q.y, HEIGHT - 1), false);
    },
    end: () => kit.changed(),
  });
  view.canvas.addEventListener('dblclick', () => edit.close(), { signal: kit.signal });
}
