// Keyboard use of a CanvasView's canvas (it is focusable: tabindex 0). Arrow keys move by one
// pixel (Shift: ten) in window coordinates, so ↑ is +y; other keys go to the page. "Active" means
// the canvas has the focus and the keyboard is in use (reached by Tab or a key was pressed on it):
// pages draw their keyboard cursor / selection only then, so a mouse user sees no keyboard marks
// on the picture. What a key did is said in the page's polite live region (the kit's say).
import type { CanvasView } from './canvas-view.ts';
import './canvas-keys.css';

export interface CanvasKeysOptions {
  signal: AbortSignal;
  /** The page's live region (kit.say): what a key did, for screen readers. */
  say(text: string): void;
  /** Arrow keys: dx, dy in pixels, y up. */
  onArrow: (dx: number, dy: number) => void;
  /**
   * Any other key on the canvas. Return true when the page used it as a cursor key (the canvas
   * becomes active), 'handled' when it used it without needing the cursor (the state stays), false
   * when not. A used key's default is prevented.
   */
  onKey?: (e: KeyboardEvent, wasActive: boolean) => boolean | 'handled';
  /** Called when the canvas becomes active or inactive (redraw the overlay). */
  onActiveChange?: (active: boolean) => void;
}

export interface CanvasKeys {
  /** The canvas has the focus and the keyboard is being used on it. */
  readonly active: boolean;
  /** Says `text` to screen readers (and shows it in the view's coordinate line). */
  announce(text: string): void;
}

const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

export function canvasKeys(view: CanvasView, opts: CanvasKeysOptions): CanvasKeys {
  const canvas = view.canvas;
  canvas.parentElement?.classList.add('kb-canvas');
  let active = false;
  const set = (on: boolean) => {
    if (on === active) return;
    active = on;
    opts.onActiveChange?.(on);
  };
  const sig = { signal: opts.signal };
  canvas.addEventListener(
    'focus',
    () => {
      let visible = false;
      try {
        visible = canvas.matches(':focus-visible');
      } catch {
        visible = false;
      }
      set(visible);
    },
    sig,
  );
  canvas.addEventListener('blur', () => set(false), sig);
  canvas.addEventListener('pointerdown', () => set(false), sig);
  canvas.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const wasActive = active;
      const a = ARROWS[e.key];
      if (a) {
        e.preventDefault();
        set(true);
        const step = e.shiftKey ? 10 : 1;
        opts.onArrow(a[0] * step, a[1] * step);
        return;
      }
      const used = opts.onKey?.(e, wasActive) ?? false;
      if (used) {
        e.preventDefault();
        e.stopPropagation();
        if (used === true) set(true);
      }
    },
    sig,
  );
  return {
    get active() {
      return active;
    },
    announce(text: string) {
      opts.say(text);
      view.coords.textContent = text;
    },
  };
}

/** The keyboard cursor: a ring of pixels around pixel (x, y) and a short cross through it. */
export function drawKeyboardCursor(o: CanvasRenderingContext2D, view: CanvasView, x: number, y: number, colour = '#e06a00'): void {
  const z = view.zoom;
  const [cx, cy] = view.pixelCentre(x, y);
  const r = Math.max(7, z * 1.5);
  o.save();
  o.lineWidth = 2;
  o.strokeStyle = 'rgba(255,255,255,0.85)';
  o.strokeRect(cx - r - 1, cy - r - 1, 2 * r + 2, 2 * r + 2);
  o.strokeStyle = colour;
  o.strokeRect(cx - r, cy - r, 2 * r, 2 * r);
  o.beginPath();
  o.moveTo(cx - r - 6, cy);
  o.lineTo(cx - r + 3, cy);
  o.moveTo(cx + r - 3, cy);
  o.lineTo(cx + r + 6, cy);
  o.moveTo(cx, cy - r - 6);
  o.lineTo(cx, cy - r + 3);
  o.moveTo(cx, cy + r - 3);
  o.lineTo(cx, cy + r + 6);
  o.stroke();
  o.font = '11px system-ui, sans-serif';
  o.fillStyle = colour;
  o.fillText(`(${x}, ${y})`, cx + r + 4, cy + r + 12);
  o.restore();
}
