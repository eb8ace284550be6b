// #/line by mouse and keys: press at V1, drag, release at V2 (pressing on an end point drags that
// end point); on the focused canvas 1 / 2 (or Space, which toggles) pick the end point and the
// arrows move it.
import type { CanvasView } from '../../ui/canvas-view.ts';
import { canvasKeys } from '../../ui/canvas-keys.ts';
import { attachDrag } from '../../ui/drag.ts';
import type { LineParams, Selection } from './picture.ts';
import { WIDTH, HEIGHT } from './params.ts';

const clampX = (x: number) => Math.max(0, Math.min(WIDTH - 1, x)),
  clampY = (y: number) => Math.max(0, Math.min(HEIGHT - 1, y));

export interface LineInput {
  readonly p: LineParams;
  /** The end points moved during a drag: show them and draw (a live change: the link follows at the kit's live rate). */
  moved(): void;
  /** The end points changed for good: save and draw. */
  changed(): void;
  signal: AbortSignal;
  /** The page's live region (kit.say). */
  say(text: string): void;
}

export function lineInput(view: CanvasView, sel: Selection, input: LineInput): void {
  const { p, signal } = input;
  attachDrag<'v1' | 'v2'>(view.canvas, {
    signal,
    cursor: { idle: 'crosshair' },
    grab: ({ x, y, event }) => {
      const q = view.toPixel(event);
      if (!q.inside) return null;
      const ends = [view.pixelCentre(p.x2, p.y2), view.pixelCentre(p.x1, p.y1)];
      const r = Math.max(event.pointerType === 'touch' ? 20 : 8, view.scale * 1.5); // a finger is wider than a cursor
      const i = ends.findIndex(([cx, cy]) => Math.hypot(cx - x, cy - y) <= r); // V2 first
      const drag = i === 1 ? 'v1' : 'v2';
      if (i < 0) {
        p.x1 = p.x2 = q.x;
        p.y1 = p.y2 = q.y;
      }
      sel.end = drag; // the arrow keys go on with the end point last dragged
      input.moved();
      event.preventDefault();
      return drag;
    },
    move: (drag, { event }) => {
      const q = view.toPixel(event);
      const x = clampX(q.x),
        y = clampY(q.y);
      if (x === p[drag === 'v1' ? 'x1' : 'x2'] && y === p[drag === 'v1' ? 'y1' : 'y2']) return;
      if (drag === 'v1') [p.x1, p.y1] = [x, y];
      else [p.x2, p.y2] = [x, y];
      input.moved();
    },
    end: () => input.changed(),
  });

  const say = () =>
    keys.announce(`${sel.end === 'v1' ? 'V1' : 'V2'} = (${sel.end === 'v1' ? p.x1 : p.x2}, ${sel.end === 'v1' ? p.y1 : p.y2})`);
  const keys = canvasKeys(view, {
    signal,
    say: input.say,
    onActiveChange: (on) => {
      sel.keyboard = on;
      view.drawOverlay();
      if (on) say();
    },
    onArrow: (dx, dy) => {
      if (sel.end === 'v1') [p.x1, p.y1] = [clampX(p.x1 + dx), clampY(p.y1 + dy)];
      else [p.x2, p.y2] = [clampX(p.x2 + dx), clampY(p.y2 + dy)];
      input.changed();
      say();
    },
    onKey: (e) => {
      if (e.key !== '1' && e.key !== '2' && e.key !== ' ') return false;
      sel.end = e.key === '1' ? 'v1' : e.key === '2' ? 'v2' : sel.end === 'v1' ? 'v2' : 'v1';
      view.drawOverlay();
      say();
      return true;
    },
  });
}
