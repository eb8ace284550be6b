// Pointer input on our view of lab 7: drag to orbit the eye about the gaze, drag the light's
// marker to move the light in the plane parallel to the projection plane, wheel to zoom (the
// viewport's extent). Pointer capture; pointercancel ends a drag like pointerup. The keyboard's
// equivalents are keyAction (arrows, Shift + arrows, + / −).
import type { CanvasView } from '../../ui/canvas-view.ts';
import { viewTransform } from '../../view/transform.ts';
import { makeViewport, fromPixel, pixelX, pixelY } from '../../view/viewport.ts';
import { nearPlane } from '../../view/project.ts';
import { orbitEye } from '../../view/orbit.ts';

export interface InteractionState {
  eye: number[];
  gaze: number[];
  light: number[];
  extent: number;
}

export interface Interaction {
  /** Where the light's marker is, in canvas CSS pixels, or null when the light is behind the eye. */
  lightMarker(): [number, number] | null;
}

const HIT = 14; // CSS pixels: larger than the drawn marker
const MAX_ELEVATION = (85 * Math.PI) / 180; // lookAt has no answer straight above the gaze

/** Eye-system coordinates of a scene point, or null when the view is undefined. */
function toEyeSystem(s: InteractionState, p: number[]): { e: number[]; T: Float64Array; H: number } | null {
  const v = viewTransform(s.eye, s.gaze);
  if (!v.ok) return null;
  const T = v.T;
  const e = [0, 1, 2].map((j) => p[0] * T[j] + p[1] * T[4 + j] + p[2] * T[8 + j] + T[12 + j]);
  return { e, T, H: v.H };
}

export function attachInteraction(
  view: CanvasView,
  state: () => InteractionState,
  onChange: (what: 'eye' | 'light' | 'extent', dragging: boolean) => void,
  signal: AbortSignal,
): Interaction {
  const c = view.canvas;
  const opts = { signal };
  let drag: { kind: 'orbit' | 'light'; x: number; y: number; id: number } | null = null;

  const lightMarker = (): [number, number] | null => {
    const s = state();
    const r = toEyeSystem(s, s.light);
    if (!r || !(r.e[2] > nearPlane(r.H))) return null;
    const fb = view.framebuffer;
    const vp = makeViewport(fb.width, fb.height, s.extent);
    const px = pixelX(vp, (r.e[0] * r.H) / r.e[2]), py = pixelY(vp, (r.e[1] * r.H) / r.e[2]);
    return view.pixelCentre(px, py);
  };

  const cssOf = (e: PointerEvent): [number, number] => {
    const b = c.getBoundingClientRect();
    return [e.clientX - b.left, e.clientY - b.top];
  };

  c.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    const [x, y] = cssOf(e);
    const m = lightMarker();
    const kind = m && Math.hypot(m[0] - x, m[1] - y) <= HIT ? 'light' : 'orbit';
    drag = { kind, x: e.clientX, y: e.clientY, id: e.pointerId };
    c.setPointerCapture(e.pointerId);
    c.style.cursor = 'grabbing';
    e.preventDefault();
  }, opts);

  c.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) {
      const m = lightMarker();
      const [x, y] = cssOf(e);
      c.style.cursor = m && Math.hypot(m[0] - x, m[1] - y) <= HIT ? 'grab' : 'move';
      return;
    }
    const s = state();
    if (drag.kind === 'orbit') {
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX; drag.y = e.clientY;
      const g = s.gaze, d = [s.eye[0] - g[0], s.eye[1] - g[1], s.eye[2] - g[2]];
      const r = Math.hypot(d[0], d[1], d[2]);
      if (!(r > 0)) return;
      let az = Math.atan2(d[1], d[0]);
      let el = Math.asin(Math.max(-1, Math.min(1, d[2] / r)));
      az -= dx * 0.01;
      el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, el + dy * 0.01));
      s.eye[0] = g[0] + r * Math.cos(el) * Math.cos(az);
      s.eye[1] = g[1] + r * Math.cos(el) * Math.sin(az);
      s.eye[2] = g[2] + r * Math.sin(el);
      onChange('eye', true);
    } else {
      // keep the light's depth in the eye system; move it under the pointer
      const r = toEyeSystem(s, s.light);
      if (!r) return;
      const fb = view.framebuffer;
      const vp = makeViewport(fb.width, fb.height, s.extent);
      const p = view.toPixel(e);
      const [xp, yp] = fromPixel(vp, p.fx - 0.5, p.fy - 0.5);
      const z = r.e[2];
      const xe = (xp * z) / r.H, ye = (yp * z) / r.H;
      // back to the scene: p = O + x_o X + y_o Y + z_o Z, the axes being the columns of T
      const T = r.T;
      for (let i = 0; i < 3; i++) s.light[i] = s.eye[i] + xe * T[4 * i] + ye * T[4 * i + 1] + z * T[4 * i + 2];
      onChange('light', true);
    }
  }, opts);

  const end = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    const kind = drag.kind;
    drag = null;
    c.style.cursor = '';
    onChange(kind === 'orbit' ? 'eye' : 'light', false);
  };
  c.addEventListener('pointerup', end, opts);
  c.addEventListener('pointercancel', end, opts);

  c.addEventListener('wheel', (e) => {
    e.preventDefault();
    const s = state();
    s.extent = Math.max(0.05, Math.min(50, s.extent * Math.exp(e.deltaY * 0.001)));
    onChange('extent', false);
  }, { signal, passive: false });

  return { lightMarker };
}

/** Orbit angle per arrow press (radians), as on #/projection; the light moves a tenth of the view per press. */
export const KEY_ANGLE = (5 * Math.PI) / 180;
export const KEY_ZOOM = 0.9;
const LIGHT_STEP = 0.1;

/**
 * Keyboard on our view (it is focusable): arrows orbit the eye about the gaze (←/→ azimuth,
 * ↑/↓ elevation), Shift + arrows move the light in the plane parallel to the projection plane
 * (a tenth of the view per press, its depth kept), + / − zoom (the viewport's extent, like the
 * wheel). Returns what the key did (for the live region), or null when the key is not one.
 */
export function keyAction(s: InteractionState, key: string, shift: boolean): { what: 'eye' | 'light' | 'extent'; said: string } | null {
  const arrows: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  const a = arrows[key];
  if (a && !shift) {
    const e = orbitEye(s.eye, s.gaze, a[0] * KEY_ANGLE, a[1] * KEY_ANGLE);
    for (let i = 0; i < 3; i++) s.eye[i] = e[i];
    return { what: 'eye', said: `eye ${s.eye.map((x) => x.toFixed(2)).join(', ')}` };
  }
  if (a) {
    const r = toEyeSystem(s, s.light);
    if (!r) return null;
    // the light's depth stays; x_o, y_o move by a tenth of the plane's half-width at that depth
    const z = r.e[2] > 0 ? r.e[2] : r.H;
    const step = (LIGHT_STEP * s.extent * z) / r.H;
    const xe = r.e[0] + a[0] * step, ye = r.e[1] + a[1] * step, ze = r.e[2];
    const T = r.T;
    // back to the scene: p = O + x_o X + y_o Y + z_o Z, the axes being the columns of T
    for (let i = 0; i < 3; i++) s.light[i] = s.eye[i] + xe * T[4 * i] + ye * T[4 * i + 1] + ze * T[4 * i + 2];
    return { what: 'light', said: `light ${s.light.map((x) => x.toFixed(2)).join(', ')}` };
  }
  if (key === '+' || key === '=' || key === '-' || key === '_') {
    const k = key === '+' || key === '=' ? KEY_ZOOM : 1 / KEY_ZOOM;
    s.extent = Math.max(0.05, Math.min(50, s.extent * k));
    return { what: 'extent', said: `extent ${s.extent.toFixed(3)}` };
  }
  return null;
}
