// The gestures of a FractalPanel's canvas: wheel zoom about the cursor (one history entry per wheel
// gesture), the coordinates under the pointer, drag to pan (live, once a frame), shift-drag a
// rectangle to zoom into it, click (or Alt-hover) to pick a point, and the keyboard with its
// focus-visible cursor mode.
import { planePoint, type FractalView } from '../../fractal/index.ts';
import type { DeepView } from '../../fractal/deep/index.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { attachDrag } from '../../ui/drag.ts';

export type ViewChange = 'zoom' | 'pan' | 'rect' | 'live-pan';

/** What a panel shows: the float view, and the exact one while past float64. */
export interface ViewState {
  float: FractalView;
  deep: DeepView | null;
}

/** A gesture, for the panel to apply in float64 or, past it, in exact decimals. */
export type GestureOp =
  | { op: 'zoom'; fx: number; fy: number; factor: number }
  | { op: 'pan'; from: ViewState; dx: number; dy: number }
  | { op: 'rect'; r: [number, number, number, number] }
  | { op: 'home'; view: FractalView }
  | { op: 'restore'; from: ViewState };

/** What the gestures need of the panel. */
export interface GestureHost {
  readonly cv: CanvasView;
  readonly coords: HTMLElement;
  /** The view shown now. */
  view(): FractalView;
  /** The float and the exact view shown now (a drag pans from it). */
  state(): ViewState;
  /** A gesture (the panel makes the new view and checks it before passing it on). */
  propose(op: GestureOp, how: ViewChange, commit: boolean): void;
  /** The text of the coordinates under the pointer. */
  coordsText?(x: number, y: number, fx: number, fy: number): string | null;
  onPick?(x0: number, y0: number, live: boolean): void;
  /** The view R / Home goes back to, if any. */
  home?(): FractalView | undefined;
}

export interface PanelGestures {
  /** The canvas has the focus from the keyboard (Tab or a key), not from a click. */
  readonly keyboard: boolean;
  /** The shift-drag rectangle in framebuffer pixels (x0, y0, x1, y1), while one is being drawn. */
  rect(): [number, number, number, number] | null;
  dispose(): void;
}

/** The rectangle of a shift-drag, widened to the view's aspect so that the area is not stretched. */
function aspectRect(view: FractalView, fx0: number, fy0: number, fx1: number, fy1: number): [number, number, number, number] {
  let w = Math.abs(fx1 - fx0),
    hh = Math.abs(fy1 - fy0);
  const aspect = view.width / view.height;
  if (w / Math.max(hh, 1e-9) < aspect) w = hh * aspect;
  else hh = w / aspect;
  const cx = (fx0 + fx1) / 2,
    cy = (fy0 + fy1) / 2;
  return [cx - w / 2, cy - hh / 2, cx + w / 2, cy + hh / 2];
}

interface Gesture {
  x: number;
  y: number;
  fx: number;
  fy: number;
  start: ViewState;
  rect: boolean;
  moved: boolean;
}

export function listenGestures(host: GestureHost): PanelGestures {
  const { cv } = host;
  const c = cv.canvas;
  const abort = new AbortController(); // ends the drag helper's listeners
  let drag: Gesture | null = null;
  let rectEnd: [number, number] | null = null;
  let livePan = 0;
  let pendingPan: GestureOp | null = null;
  let keyboard = false;

  const stopWheel = listenWheel(host);
  listenCoords(host, () => drag !== null);
  attachDrag<Gesture>(c, {
    signal: abort.signal,
    cursor: { idle: 'crosshair', grabbing: (d) => (d.rect ? 'crosshair' : 'grabbing') },
    grab: ({ event: e }) => {
      const p = cv.toPixel(e);
      drag = { x: e.clientX, y: e.clientY, fx: p.fx, fy: p.fy, start: host.state(), rect: e.shiftKey, moved: false };
      rectEnd = null;
      return drag;
    },
    move: (d, { event: e }) => {
      const p = cv.toPixel(e);
      if (!d.moved && Math.hypot(e.clientX - d.x, e.clientY - d.y) < 4) return;
      d.moved = true;
      if (d.rect) {
        rectEnd = [p.fx, p.fy];
        cv.drawOverlay();
      } else {
        // pan live, at most once per frame; the history entry is written on release
        pendingPan = { op: 'pan', from: d.start, dx: p.fx - d.fx, dy: p.fy - d.fy };
        if (!livePan)
          livePan = requestAnimationFrame(() => {
            livePan = 0;
            if (pendingPan && drag) host.propose(pendingPan, 'live-pan', false);
          });
      }
    },
    end: (d, { event: e }, cancelled) => {
      drag = null;
      const p = cv.toPixel(e);
      if (cancelled) {
        // the browser took the gesture: the view goes back to where the drag began
        rectEnd = null;
        cv.drawOverlay();
        if (d.moved && !d.rect) host.propose({ op: 'restore', from: d.start }, 'pan', false);
        return;
      }
      if (!d.moved) {
        if (p.inside) host.onPick?.(p.x, p.y, false);
        return;
      }
      if (d.rect) {
        const r = aspectRect(host.view(), d.fx, d.fy, p.fx, p.fy);
        rectEnd = null;
        cv.drawOverlay();
        host.propose({ op: 'rect', r }, 'rect', true);
      } else {
        host.propose({ op: 'pan', from: d.start, dx: p.fx - d.fx, dy: p.fy - d.fy }, 'pan', true);
      }
    },
  });

  const setKeyboard = (on: boolean) => {
    if (on !== keyboard) {
      keyboard = on;
      cv.drawOverlay();
    }
  };
  listenKeyboard(host, setKeyboard);

  return {
    get keyboard() {
      return keyboard;
    },
    rect: () => (drag?.rect && rectEnd ? aspectRect(host.view(), drag.fx, drag.fy, rectEnd[0], rectEnd[1]) : null),
    dispose: () => {
      abort.abort();
      cancelAnimationFrame(livePan);
      stopWheel();
    },
  };
}

/** Wheel zoom about the cursor, one history entry per wheel gesture; returns what stops its timer. */
function listenWheel(host: GestureHost): () => void {
  const { cv } = host;
  let wheelTimer = 0;
  let wheelGesture = false;
  cv.canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const p = cv.toPixel(e);
      const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
      const factor = Math.exp(Math.max(-300, Math.min(300, dy)) * 0.002);
      // one history entry per wheel gesture: the first event pushes, the ones that follow replace
      host.propose({ op: 'zoom', fx: p.fx, fy: p.fy, factor }, 'zoom', !wheelGesture);
      wheelGesture = true;
      clearTimeout(wheelTimer);
      wheelTimer = window.setTimeout(() => (wheelGesture = false), 400);
    },
    { passive: false },
  );
  return () => clearTimeout(wheelTimer);
}

/** The coordinates under the pointer (and Alt-hover picks the point), blank once it leaves. */
function listenCoords(host: GestureHost, dragging: () => boolean): void {
  const { cv, coords } = host;
  const c = cv.canvas;
  c.addEventListener('pointermove', (e) => {
    const p = cv.toPixel(e);
    const [u, w] = planePoint(host.view(), p.fx, p.fy);
    const text = host.coordsText?.(p.x, p.y, p.fx, p.fy) ?? `u = ${u.toPrecision(8)}, v = ${w.toPrecision(8)}`;
    coords.textContent = p.inside ? `x0 = ${p.x}, y0 = ${p.y}   ${text}` : '\u00a0';
    if (!dragging() && e.altKey && p.inside) host.onPick?.(p.x, p.y, true);
  });
  c.addEventListener('pointerleave', () => {
    if (!dragging()) coords.textContent = '\u00a0';
  });
}

/** The keyboard on the canvas, with its focus-visible cursor mode (setKeyboard). */
function listenKeyboard(host: GestureHost, setKeyboard: (on: boolean) => void): void {
  const c = host.cv.canvas;
  // keyboard: + / − zoom about the centre, arrows pan by a tenth of the view (Shift: half),
  // Enter picks the centre, R / Home back to the example; the centre is marked while in use
  c.parentElement?.classList.add('kb-canvas');
  c.addEventListener('focus', () => {
    let v = false;
    try {
      v = c.matches(':focus-visible');
    } catch {
      v = false;
    }
    setKeyboard(v);
  });
  c.addEventListener('blur', () => setKeyboard(false));
  c.addEventListener('pointerdown', () => setKeyboard(false));
  c.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return; // Ctrl + / − is the browser's zoom
    if (!keyGesture(host, e.key, e.shiftKey)) return;
    e.preventDefault();
    setKeyboard(true);
  });
}

/** A key's gesture; false when the key is none of ours. */
function keyGesture(host: GestureHost, key: string, shift: boolean): boolean {
  const view = host.view();
  const { width: w, height: hh } = view;
  const f = shift ? 2 : 10;
  const pan = (dx: number, dy: number) => host.propose({ op: 'pan', from: host.state(), dx, dy }, 'pan', true);
  switch (key) {
    case '+':
    case '=':
      host.propose({ op: 'zoom', fx: w / 2, fy: hh / 2, factor: 0.8 }, 'zoom', true);
      break;
    case '-':
    case '_':
      host.propose({ op: 'zoom', fx: w / 2, fy: hh / 2, factor: 1.25 }, 'zoom', true);
      break;
    case 'ArrowLeft':
      pan(w / f, 0);
      break; // the content moves right: we look further left
    case 'ArrowRight':
      pan(-w / f, 0);
      break;
    case 'ArrowUp':
      pan(0, -hh / f);
      break;
    case 'ArrowDown':
      pan(0, hh / f);
      break;
    case 'Enter':
      host.onPick?.(Math.floor(w / 2), Math.floor(hh / 2), false);
      break;
    case 'r':
    case 'R':
    case 'Home': {
      const v = host.home?.();
      if (!v) return false;
      host.propose({ op: 'home', view: v }, 'zoom', true);
      break;
    }
    default:
      return false;
  }
  return true;
}
