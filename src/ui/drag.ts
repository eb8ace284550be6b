// One pointer-drag helper for everything a page lets the user drag (Red Blob Games' handles): a
// primary-button press that grabs something (the caller's hit test, with a radius larger than the
// drawn dot: nearestHandle) captures the pointer; moves report where the pointer is in the
// element's CSS pixels and how far it went since the last report; pointerup and pointercancel both
// end the drag (the end is told which, for a page that undoes a cancelled gesture). The cursor is
// `grab` over a handle and `grabbing` while dragging; the keyboard's equivalents (arrow-key nudges
// of the same handles) are hooked by the same call. Everything is removed when the signal aborts.
// This is the only file that calls setPointerCapture.

/** The pointer during a drag: CSS pixels from the element's top-left, and the step since the last one. */
export interface DragPoint {
  x: number;
  y: number;
  dx: number;
  dy: number;
  event: PointerEvent;
}

export interface DragOptions<H> {
  signal: AbortSignal;
  /**
   * A primary-button press at (x, y): what it grabs (a handle index, a mode…), or null when the
   * press is not a drag (the page may still have used it, e.g. to add a point).
   */
  grab(at: DragPoint): H | null | undefined;
  /** The pointer moved while h is held. */
  move?(h: H, at: DragPoint): void;
  /** The drag of h ended: released, or cancelled by the browser (pointercancel). */
  end?(h: H, at: DragPoint, cancelled: boolean): void;
  /** Whether a press at (x, y) would grab a handle: the hover cursor is then `grab`. */
  over?(x: number, y: number): boolean;
  /** Cursors: elsewhere (idle; default: the cursor it had before the drag), over a handle (grab), while dragging (grabbing). */
  cursor?: { idle?: string; grab?: string; grabbing?: string | ((h: H) => string) };
  /** Keyboard equivalents on the same element: return true when the key was used (its default is then prevented). */
  key?(e: KeyboardEvent): boolean;
}

export interface Drag<H> {
  /** What is being dragged, or null. */
  readonly held: H | null;
}

/** Index of the handle nearest to (x, y) within `radius` (all in CSS pixels), or -1; ties go to the first (or, with last, the last). */
export function nearestHandle(handles: readonly (readonly [number, number])[], x: number, y: number, radius: number, last = false): number {
  let best = -1,
    bestD = radius;
  handles.forEach(([hx, hy], i) => {
    const d = Math.hypot(hx - x, hy - y);
    if (d < bestD || (d === bestD && (best < 0 || last))) {
      best = i;
      bestD = d;
    }
  });
  return best;
}

/** Makes things on `el` draggable (see the file's comment). */
export function attachDrag<H>(el: HTMLElement, opts: DragOptions<H>): Drag<H> {
  const sig = { signal: opts.signal };
  const c = opts.cursor ?? {};
  let held: { h: H; id: number; x: number; y: number } | null = null;
  const at = (e: PointerEvent): DragPoint => {
    const b = el.getBoundingClientRect();
    const x = e.clientX - b.left,
      y = e.clientY - b.top;
    return { x, y, dx: held ? e.clientX - held.x : 0, dy: held ? e.clientY - held.y : 0, event: e };
  };
  const setCursor = (s: string | undefined) => {
    if (s !== undefined) el.style.cursor = s;
  };
  let before = ''; // the cursor before a drag, for a caller without an idle cursor
  const hover = (x: number, y: number) => setCursor(opts.over?.(x, y) ? (c.grab ?? 'grab') : (c.idle ?? before));
  el.addEventListener(
    'pointerdown',
    (e) => {
      if (e.button !== 0 || held) return;
      const h = opts.grab(at(e));
      if (h === null || h === undefined) return;
      held = { h, id: e.pointerId, x: e.clientX, y: e.clientY };
      before = el.style.cursor;
      el.setPointerCapture(e.pointerId);
      setCursor(typeof c.grabbing === 'function' ? c.grabbing(h) : (c.grabbing ?? 'grabbing'));
    },
    sig,
  );
  el.addEventListener(
    'pointermove',
    (e) => {
      if (!held) {
        if (opts.over) {
          const p = at(e);
          hover(p.x, p.y);
        }
        return;
      }
      if (e.pointerId !== held.id) return;
      const p = at(e);
      held.x = e.clientX;
      held.y = e.clientY;
      opts.move?.(held.h, p);
    },
    sig,
  );
  const end = (e: PointerEvent) => {
    if (!held || e.pointerId !== held.id) return;
    const p = at(e);
    const h = held.h;
    held = null;
    if (el.hasPointerCapture?.(e.pointerId)) el.releasePointerCapture(e.pointerId);
    hover(p.x, p.y);
    opts.end?.(h, p, e.type === 'pointercancel');
  };
  el.addEventListener('pointerup', end, sig);
  el.addEventListener('pointercancel', end, sig);
  if (opts.key) {
    const key = opts.key;
    el.addEventListener(
      'keydown',
      (e) => {
        if (e.altKey || e.ctrlKey || e.metaKey) return; // Ctrl + / − is the browser's zoom
        if (key(e)) e.preventDefault();
      },
      sig,
    );
  }
  return {
    get held() {
      return held ? held.h : null;
    },
  };
}
