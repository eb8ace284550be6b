// Orbiting an eye around the gaze (the drag, wheel and keys of labs 5 and 7; the DOM side is
// src/ui/orbit-control.ts): azimuth about the scene's z axis, elevation clamped short of straight
// up/down (where α of 5.3 is undefined; a page may stop earlier), distance scaled and kept above a
// minimum, and the eye within ±MAX_ORBIT_COORD (what the links and fields of the 3D pages
// accept), however far the wheel is turned.
export const MAX_ELEVATION = (89 * Math.PI) / 180;
/** Orbit angle per arrow press (radians; Shift: three times as much where Shift is not taken). */
export const KEY_ANGLE = (5 * Math.PI) / 180;
/** Distance factor per + / − press. */
export const KEY_ZOOM = 0.9;
/** Orbit angle per CSS pixel of a drag (radians). */
const DRAG_ANGLE = 0.01;
/** Largest |coordinate| the orbit gives the eye (the scene coordinate limit of the pages, ±1e6). */
export const MAX_ORBIT_COORD = 1e6;

/** The eye after turning by dAz, dEl (radians) and scaling its distance by k, about the gaze; elevation within ±maxElevation. */
export function orbitEye(
  eye: readonly number[],
  gaze: readonly number[],
  dAz: number,
  dEl: number,
  k = 1,
  maxElevation = MAX_ELEVATION,
): number[] {
  const d = [eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]];
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0)) return [...eye];
  const az = Math.atan2(d[1], d[0]) + dAz;
  const el = Math.max(-maxElevation, Math.min(maxElevation, Math.asin(Math.max(-1, Math.min(1, d[2] / r))) + dEl));
  const u = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
  let r2 = Math.max(1e-3, r * k);
  if (k > 1) {
    // farther, but not past ±MAX_ORBIT_COORD on any axis (nor nearer than it was)
    let room = Infinity;
    for (let i = 0; i < 3; i++) if (u[i] !== 0) room = Math.min(room, (Math.sign(u[i]) * MAX_ORBIT_COORD - gaze[i]) / u[i]);
    r2 = Math.min(r2, Math.max(r, room));
  }
  const round = (x: number) => Math.max(-MAX_ORBIT_COORD, Math.min(MAX_ORBIT_COORD, Number(x.toPrecision(10)))); // short numbers in the fields and the link
  return [round(gaze[0] + r2 * u[0]), round(gaze[1] + r2 * u[1]), round(gaze[2] + r2 * u[2])];
}

/** The orbit of a drag by (dx, dy) CSS pixels: right turns the eye left about the gaze, down raises it. Returns [dAz, dEl]. */
export function dragOrbit(dx: number, dy: number): [number, number] {
  return [-dx * DRAG_ANGLE, dy * DRAG_ANGLE];
}

/** The distance factor of a wheel step (deltaY in pixels; one huge step is bounded). */
export function wheelZoom(deltaY: number): number {
  return Math.exp(Math.max(-100, Math.min(100, deltaY)) * 0.002);
}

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
