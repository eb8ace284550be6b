// Orbiting an eye around the gaze (lab 5's drag and wheel, usable by any 3D page): azimuth about
// the scene's z axis, elevation clamped short of straight up/down (where α of 5.3 is undefined),
// distance scaled and kept above a minimum, and the eye within ±MAX_ORBIT_COORD (what the links
// and fields of the 3D pages accept), however far the wheel is turned.
export const MAX_ELEVATION = (89 * Math.PI) / 180;
/** Largest |coordinate| the orbit gives the eye (the scene coordinate limit of the pages, ±1e6). */
export const MAX_ORBIT_COORD = 1e6;

/** The eye after turning by dAz, dEl (radians) and scaling its distance by k, about the gaze. */
export function orbitEye(eye: readonly number[], gaze: readonly number[], dAz: number, dEl: number, k = 1): number[] {
  const d = [eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]];
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0)) return [...eye];
  const az = Math.atan2(d[1], d[0]) + dAz;
  const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, Math.asin(Math.max(-1, Math.min(1, d[2] / r))) + dEl));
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
