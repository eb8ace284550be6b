// Orbiting the eye around the gaze: dragging turns it (azimuth about the z axis, elevation
// clamped short of straight up/down), the wheel scales its distance; with the keyboard, arrows
// orbit and + / − move closer / farther (attachOrbitKeys). Pointer capture, and
// pointercancel ends a drag like pointerup.
import { orbitEye } from '../../view/orbit.ts';

type V3 = [number, number, number] | number[];

export function attachOrbit(
  target: HTMLElement,
  get: () => { eye: V3; gaze: V3 },
  set: (eye: number[]) => void,
  signal: AbortSignal,
): void {
  let drag: { id: number; x: number; y: number } | null = null;
  const opt = { signal };
  target.addEventListener(
    'pointerdown',
    (e) => {
      if (e.button !== 0) return;
      drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
      target.setPointerCapture(e.pointerId);
      e.preventDefault();
    },
    opt,
  );
  target.addEventListener(
    'pointermove',
    (e) => {
      if (!drag || e.pointerId !== drag.id) return;
      const dx = e.clientX - drag.x,
        dy = e.clientY - drag.y;
      drag.x = e.clientX;
      drag.y = e.clientY;
      const { eye, gaze } = get();
      set(orbitEye(eye, gaze, -dx * 0.01, dy * 0.01));
    },
    opt,
  );
  const end = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) drag = null;
  };
  target.addEventListener('pointerup', end, opt);
  target.addEventListener('pointercancel', end, opt);
  target.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const { eye, gaze } = get();
      set(orbitEye(eye, gaze, 0, 0, Math.exp(Math.max(-100, Math.min(100, e.deltaY)) * 0.002)));
    },
    { signal, passive: false },
  );
}

/** Orbit angle per arrow press (radians; Shift: three times as much). */
export const KEY_ANGLE = (5 * Math.PI) / 180;
/** Distance factor per + / − press. */
export const KEY_ZOOM = 0.9;

/**
 * The keyboard's orbit for a key, or null when the key is not one: ←/→ turn the eye about the
 * gaze's vertical (azimuth), ↑/↓ raise / lower it (elevation), + / = / Page Up closer, − / Page Down
 * farther. Returns [dAz, dEl, k] for orbitEye.
 */
export function orbitKey(key: string, shift: boolean): [number, number, number] | null {
  const a = KEY_ANGLE * (shift ? 3 : 1);
  switch (key) {
    case 'ArrowLeft':
      return [-a, 0, 1];
    case 'ArrowRight':
      return [a, 0, 1];
    case 'ArrowUp':
      return [0, a, 1];
    case 'ArrowDown':
      return [0, -a, 1];
    case '+':
    case '=':
    case 'PageUp':
      return [0, 0, shift && key === 'PageUp' ? KEY_ZOOM ** 3 : KEY_ZOOM];
    case '-':
    case '_':
    case 'PageDown':
      return [0, 0, shift && key === 'PageDown' ? 1 / KEY_ZOOM ** 3 : 1 / KEY_ZOOM];
    default:
      return null;
  }
}

/** Keyboard orbit on a focusable view. */
export function attachOrbitKeys(
  target: HTMLElement,
  get: () => { eye: V3; gaze: V3 },
  set: (eye: number[]) => void,
  signal: AbortSignal,
): void {
  if (!target.hasAttribute('tabindex')) target.tabIndex = 0;
  target.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const k = orbitKey(e.key, e.shiftKey);
      if (!k) return;
      e.preventDefault();
      const { eye, gaze } = get();
      set(orbitEye(eye, gaze, k[0], k[1], k[2]));
    },
    { signal },
  );
}
