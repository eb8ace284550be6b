// Pointer input on our view of lab 7: drag to orbit the eye about the gaze, drag the light's
// marker to swing the light on a sphere about the body's centre (src/shading/light-sphere.ts: at
// the image centre it shines from the eye's side, half-way to a corner from the side, at a corner
// from behind), wheel to zoom (the viewport's extent). Pointer capture; pointercancel ends a drag
// like pointerup. The keyboard's equivalents are keyAction (arrows, Shift + arrows, + / −).
import type { CanvasView } from '../../ui/canvas-view.ts';
import { orbitEye } from '../../view/orbit.ts';
import { lightHandle, lightAtHandle } from '../../shading/light-sphere.ts';

export interface InteractionState {
  eye: number[];
  gaze: number[];
  light: number[];
  extent: number;
}

export interface Interaction {
  /** Where the light's marker is, in canvas CSS pixels, or null when the view is undefined. */
  lightMarker(): [number, number] | null;
  /** The light is being dragged (the page then draws the circle where the light is at the side). */
  draggingLight(): boolean;
}

const HIT = 14; // CSS pixels: larger than the drawn marker
const MAX_ELEVATION = (85 * Math.PI) / 180; // lookAt has no answer straight above the gaze

/** Distance of the light from the body's centre; a light at the centre is dragged out to the eye's distance. */
function lightRadius(s: InteractionState): number {
  const r = Math.hypot(s.light[0], s.light[1], s.light[2]);
  return r > 1e-9 ? r : Math.max(1, Math.hypot(s.eye[0], s.eye[1], s.eye[2]));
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

  // the handle's unit is half the image's diagonal, from the image's centre (light-sphere.ts)
  const handleScale = () => Math.hypot(view.framebuffer.width, view.framebuffer.height) / 2;
  const lightMarker = (): [number, number] | null => {
    const s = state();
    const u = lightHandle(s.eye, s.gaze, s.light);
    if (!u) return null;
    const fb = view.framebuffer,
      k = handleScale();
    return view.toCss(fb.width / 2 + u[0] * k, fb.height / 2 + u[1] * k);
  };

  const cssOf = (e: PointerEvent): [number, number] => {
    const b = c.getBoundingClientRect();
    return [e.clientX - b.left, e.clientY - b.top];
  };

  c.addEventListener(
    'pointerdown',
    (e) => {
      if (e.button !== 0) return;
      const [x, y] = cssOf(e);
      const m = lightMarker();
      const kind = m && Math.hypot(m[0] - x, m[1] - y) <= HIT ? 'light' : 'orbit';
      drag = { kind, x: e.clientX, y: e.clientY, id: e.pointerId };
      c.setPointerCapture(e.pointerId);
      c.style.cursor = 'grabbing';
      e.preventDefault();
    },
    opts,
  );

  c.addEventListener(
    'pointermove',
    (e) => {
      if (!drag || e.pointerId !== drag.id) {
        const m = lightMarker();
        const [x, y] = cssOf(e);
        c.style.cursor = m && Math.hypot(m[0] - x, m[1] - y) <= HIT ? 'grab' : 'move';
        return;
      }
      const s = state();
      if (drag.kind === 'orbit') {
        const dx = e.clientX - drag.x,
          dy = e.clientY - drag.y;
        drag.x = e.clientX;
        drag.y = e.clientY;
        const g = s.gaze,
          d = [s.eye[0] - g[0], s.eye[1] - g[1], s.eye[2] - g[2]];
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
        // the handle under the pointer; the light keeps its distance from the body's centre
        const fb = view.framebuffer,
          k = handleScale();
        const p = view.toPixel(e);
        const L = lightAtHandle(s.eye, s.gaze, [(p.fx - fb.width / 2) / k, (p.fy - fb.height / 2) / k], lightRadius(s));
        if (!L) return;
        for (let i = 0; i < 3; i++) s.light[i] = L[i];
        onChange('light', true);
      }
    },
    opts,
  );

  const end = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    const kind = drag.kind;
    drag = null;
    c.style.cursor = '';
    onChange(kind === 'orbit' ? 'eye' : 'light', false);
  };
  c.addEventListener('pointerup', end, opts);
  c.addEventListener('pointercancel', end, opts);

  c.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const s = state();
      s.extent = Math.max(0.05, Math.min(50, s.extent * Math.exp(e.deltaY * 0.001)));
      onChange('extent', false);
    },
    { signal, passive: false },
  );

  return { lightMarker, draggingLight: () => drag?.kind === 'light' };
}

/** Orbit angle per arrow press (radians), as on #/projection; the light swings 9° per press. */
export const KEY_ANGLE = (5 * Math.PI) / 180;
export const KEY_ZOOM = 0.9;
const LIGHT_STEP = 0.05; // of the handle's disc: π × 0.05 = 9°

/**
 * Keyboard on our view (it is focusable): arrows orbit the eye about the gaze (←/→ azimuth,
 * ↑/↓ elevation), Shift + arrows move the light's handle as the pointer would (the light swings
 * about the body's centre towards that side of the image, 9° per press; past the side it goes
 * behind the body), + / − zoom (the viewport's extent, like the wheel). Returns what the key did
 * (for the live region), or null when the key is not one.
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
    const u = lightHandle(s.eye, s.gaze, s.light);
    if (!u) return null;
    const L = lightAtHandle(s.eye, s.gaze, [u[0] + a[0] * LIGHT_STEP, u[1] + a[1] * LIGHT_STEP], lightRadius(s));
    if (!L) return null;
    for (let i = 0; i < 3; i++) s.light[i] = L[i];
    return { what: 'light', said: `light ${s.light.map((x) => x.toFixed(2)).join(', ')}` };
  }
  if (key === '+' || key === '=' || key === '-' || key === '_') {
    const k = key === '+' || key === '=' ? KEY_ZOOM : 1 / KEY_ZOOM;
    s.extent = Math.max(0.05, Math.min(50, s.extent * k));
    return { what: 'extent', said: `extent ${s.extent.toFixed(3)}` };
  }
  return null;
}
