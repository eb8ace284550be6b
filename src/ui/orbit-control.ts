// One orbit control for the 3D views (labs 5 and 7), over the DOM-free src/view/orbit.ts: drag
// to turn the eye about the gaze, the wheel to move it closer or farther, and on the focusable
// view the arrow keys (Shift: three times as far), + / − and Page Up / Down. A page may stop the
// elevation earlier, zoom otherwise with the wheel, key the view itself, and name one handle
// drawn on the view that a press grabs instead of orbiting (lab 7's light marker).
import { attachDrag, type DragPoint } from './drag.ts';
import { dragOrbit, orbitEye, orbitKey, wheelZoom, MAX_ELEVATION } from '../view/orbit.ts';

export interface OrbitHandle {
  /** A press at (x, y) CSS pixels grabs the handle. */
  over(x: number, y: number): boolean;
  move(at: DragPoint): void;
  end(): void;
}

export interface OrbitControlOptions {
  signal: AbortSignal;
  get(): { eye: readonly number[]; gaze: readonly number[] };
  /** The orbit's new eye; dragging is true while the pointer is still down. */
  set(eye: number[], dragging: boolean): void;
  /** Largest |elevation| of the eye over the gaze (radians); MAX_ELEVATION (89°) by default. */
  maxElevation?: number;
  /** The wheel; by default it scales the eye's distance (wheelZoom); null leaves the wheel to the page (it scrolls). */
  wheel?: ((e: WheelEvent) => void) | null;
  /** The orbit keys (orbitKey); false when the page keys the view itself. Default true. */
  keys?: boolean;
  handle?: OrbitHandle;
  /** The cursor over the view (default grab; grabbing while dragging). */
  cursor?: string;
}

export interface OrbitControl {
  /** The handle is being dragged. */
  draggingHandle(): boolean;
}

export function attachOrbitControl(target: HTMLElement, o: OrbitControlOptions): OrbitControl {
  const maxEl = o.maxElevation ?? MAX_ELEVATION;
  const turn = (dAz: number, dEl: number, k: number, dragging: boolean) => {
    const { eye, gaze } = o.get();
    o.set(orbitEye(eye, gaze, dAz, dEl, k, maxEl), dragging);
  };
  if (o.keys !== false && !target.hasAttribute('tabindex')) target.tabIndex = 0;
  const drag = attachDrag<'orbit' | 'handle'>(target, {
    signal: o.signal,
    cursor: { idle: o.cursor ?? 'grab' },
    over: o.handle ? (x, y) => o.handle!.over(x, y) : undefined,
    grab: ({ x, y, event }) => {
      event.preventDefault();
      return o.handle?.over(x, y) ? 'handle' : 'orbit';
    },
    move: (h, at) => {
      if (h === 'handle') o.handle!.move(at);
      else turn(...dragOrbit(at.dx, at.dy), 1, true);
    },
    end: (h) => {
      if (h === 'handle') o.handle!.end();
      else o.set([...o.get().eye], false); // the drag is over (a click without a move leaves the eye)
    },
    key:
      o.keys === false
        ? undefined
        : (e) => {
            const k = orbitKey(e.key, e.shiftKey);
            if (k) turn(k[0], k[1], k[2], false);
            return !!k;
          },
  });
  if (o.wheel !== null)
    target.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        if (o.wheel) o.wheel(e);
        else turn(0, 0, wheelZoom(e.deltaY), false);
      },
      { signal: o.signal, passive: false },
    );
  return { draggingHandle: () => drag.held === 'handle' };
}
