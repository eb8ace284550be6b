// Two fingers on a fractal panel's canvas: pinch to zoom about the point between them, and move
// them together to pan. The first finger alone is the one-finger drag of panel-gestures.ts; when
// the second lands, that drag is cancelled (the view goes back to where it began) and the pinch
// takes over. One history entry per pinch, as per wheel gesture. At most one view per frame.
import type { CanvasView } from '../../ui/canvas-view.ts';
import type { GestureOp, ViewChange, ViewState } from './panel-gestures.ts';

export interface PinchHost {
  readonly cv: CanvasView;
  state(): ViewState;
  propose(op: GestureOp, how: ViewChange, commit: boolean): void;
}

/** Listens for pinches on the panel's canvas until `signal` aborts. */
export function listenPinch(host: PinchHost, signal: AbortSignal): void {
  const c = host.cv.canvas;
  const touches = new Map<number, { x: number; y: number }>();
  // the pinch so far: the fingers' last midpoint (framebuffer units) and distance (CSS pixels)
  let last: { fx: number; fy: number; d: number } | null = null;
  let pushed = false;
  let frame = 0;
  const on = { signal, passive: true };

  const measure = () => {
    const [a, b] = [...touches.values()];
    const p = host.cv.toPixel({ clientX: (a.x + b.x) / 2, clientY: (a.y + b.y) / 2 });
    return { fx: p.fx, fy: p.fy, d: Math.max(1, Math.hypot(a.x - b.x, a.y - b.y)) };
  };
  const apply = () => {
    frame = 0;
    if (!last || touches.size < 2) return;
    const now = measure();
    if (now.d === last.d && now.fx === last.fx && now.fy === last.fy) return;
    // the point under the fingers' midpoint stays under it: pan by the midpoint's move, then zoom about it
    const dx = now.fx - last.fx,
      dy = now.fy - last.fy;
    const push = !pushed; // the pinch's first view is a new history entry, the rest replace it
    pushed = true;
    if (dx || dy) host.propose({ op: 'pan', from: host.state(), dx, dy }, 'zoom', push);
    host.propose({ op: 'zoom', fx: now.fx, fy: now.fy, factor: last.d / now.d }, 'zoom', push && !(dx || dy));
    last = now;
  };

  c.addEventListener(
    'pointerdown',
    (e) => {
      if (e.pointerType !== 'touch') return;
      touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (touches.size !== 2) return;
      // the first finger's drag ends as the browser would end it: cancelled, its pan undone
      for (const id of touches.keys())
        if (id !== e.pointerId) c.dispatchEvent(new PointerEvent('pointercancel', { pointerId: id, pointerType: 'touch' }));
      last = measure();
      pushed = false;
    },
    on,
  );
  c.addEventListener(
    'pointermove',
    (e) => {
      const t = touches.get(e.pointerId);
      if (!t) return;
      t.x = e.clientX;
      t.y = e.clientY;
      if (last && !frame) frame = requestAnimationFrame(apply);
    },
    on,
  );
  const lift = (e: PointerEvent) => {
    if (!touches.delete(e.pointerId)) return;
    if (touches.size < 2) {
      cancelAnimationFrame(frame);
      frame = 0;
      last = null;
    }
  };
  c.addEventListener('pointerup', lift, on);
  c.addEventListener('pointercancel', (e) => e.isTrusted && lift(e), on);
  signal.addEventListener('abort', () => cancelAnimationFrame(frame));
}
