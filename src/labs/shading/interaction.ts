// Pointer input on our view of lab 7, through the orbit control of labs 5 and 7
// (src/ui/orbit-control.ts): drag to orbit the eye about the gaze, drag the light's marker to
// swing the light on a sphere about the body's centre (src/shading/light-sphere.ts: at the image
// centre it shines from the eye's side, half-way to a corner from the side, at a corner from
// behind), wheel to zoom (the viewport's extent). The keyboard's equivalents are keyAction
// (arrows, Shift + arrows, + / −).
import type { CanvasView } from '../../ui/canvas-view.ts';
import { attachOrbitControl } from '../../ui/orbit-control.ts';
import { orbitEye, KEY_ANGLE, KEY_ZOOM } from '../../view/orbit.ts';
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
/** The page's elevation limit, for the pointer and the keys (lab 5 goes to 89°). */
const MAX_ELEVATION = (85 * Math.PI) / 180;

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
  const orbit = attachOrbitControl(view.canvas, {
    signal,
    get: state,
    set: (eye, dragging) => {
      const s = state();
      for (let i = 0; i < 3; i++) s.eye[i] = eye[i];
      onChange('eye', dragging);
    },
    maxElevation: MAX_ELEVATION,
    keys: false, // the page's keydown (keyAction and the switches)
    cursor: 'move',
    handle: {
      over: (x, y) => {
        const m = lightMarker();
        return !!m && Math.hypot(m[0] - x, m[1] - y) <= HIT;
      },
      move: ({ event }) => {
        // the handle under the pointer; the light keeps its distance from the body's centre
        const s = state();
        const fb = view.framebuffer,
          k = handleScale();
        const p = view.toPixel(event);
        const L = lightAtHandle(s.eye, s.gaze, [(p.fx - fb.width / 2) / k, (p.fy - fb.height / 2) / k], lightRadius(s));
        if (!L) return;
        for (let i = 0; i < 3; i++) s.light[i] = L[i];
        onChange('light', true);
      },
      end: () => onChange('light', false),
    },
    wheel: (e) => {
      const s = state();
      s.extent = Math.max(0.05, Math.min(50, s.extent * Math.exp(e.deltaY * 0.001)));
      onChange('extent', false);
    },
  });
  return { lightMarker, draggingLight: orbit.draggingHandle };
}

// the orbit's KEY_ANGLE and KEY_ZOOM are those of #/projection; the light swings 9° per press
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
    const e = orbitEye(s.eye, s.gaze, a[0] * KEY_ANGLE, a[1] * KEY_ANGLE, 1, MAX_ELEVATION);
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
