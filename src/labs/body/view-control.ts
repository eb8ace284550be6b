// How #/body's drawing is seen and turned: from the direction `eye` (the body standing on its up
// axis, the default) or along an axis (the assignment's z = 0 drawing, or y = 0, x = 0). A drag
// turns the view with lab 5's orbit control (src/ui/orbit-control.ts); from an axis drawing the
// drag starts at that axis's direction. The keys: in the eye view ←/→/↑/↓ turn it as on
// #/projection (Shift: three times as far); in an axis drawing they move V in the drawn plane.
import type { DropAxis, OrthoDirection } from '../../view/ortho.ts';
import { orbitEye, orbitKey } from '../../view/orbit.ts';
import { attachOrbitControl } from '../../ui/orbit-control.ts';

export type BodyView = 'eye' | DropAxis;

/**
 * The direction an axis drawing is seen from, as an eye: z = 0 from above with x right and y up
 * (89° up, where the orbit stops), y = 0 from −y and x = 0 from +x, z up.
 */
export const AXIS_EYE: Record<DropAxis, number[]> = { z: [0, -0.0174551, 1], y: [0, -1, 0], x: [1, 0, 0] };

/** What drawOrthographic is given for the page's choice. */
export const direction = (view: BodyView, eye: readonly number[]): OrthoDirection => (view === 'eye' ? eye : view);

/** An orbited coordinate to 6 significant digits (short in the link; the direction moves by at most 1e-6). */
const short = (x: number) => Number(x.toPrecision(6)) + 0;

/** The eye after an arrow key (dx, dy: ±1, ±10 with Shift, y up) in the eye view, as #/projection's keys turn it. */
export function keyTurn(eye: readonly number[], dx: number, dy: number): number[] | null {
  const key = dx < 0 ? 'ArrowLeft' : dx > 0 ? 'ArrowRight' : dy > 0 ? 'ArrowUp' : dy < 0 ? 'ArrowDown' : '';
  const k = orbitKey(key, Math.abs(dx) + Math.abs(dy) > 1);
  return k ? orbitEye(eye, [0, 0, 0], k[0], k[1], k[2]).map(short) : null;
}

export interface BodyViewState {
  p: { drop: string; eye: number[] };
  /** `live`: a drag still going on (saved at the kit's live rate). */
  changed(live: boolean): void;
  signal: AbortSignal;
}

/** A drag on the drawing turns the eye (an axis drawing becomes the eye view from that axis); the wheel scrolls the page. */
export function attachBodyOrbit(canvas: HTMLElement, s: BodyViewState): void {
  attachOrbitControl(canvas, {
    signal: s.signal,
    get: () => ({ eye: s.p.drop === 'eye' ? s.p.eye : AXIS_EYE[s.p.drop as DropAxis], gaze: [0, 0, 0] }),
    set: (eye, dragging) => {
      s.p.drop = 'eye';
      s.p.eye = eye.map(short);
      s.changed(dragging);
    },
    keys: false, // the page's keys (canvasKeys): the arrows turn the eye view, move V in an axis drawing
    wheel: null, // a parallel drawing scaled to fit: nearer or farther would change nothing
  });
}
