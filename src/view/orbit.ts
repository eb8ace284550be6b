// Orbiting an eye around the gaze (lab 5's drag and wheel, usable by any 3D page): azimuth about
// the scene's z axis, elevation clamped short of straight up/down (where α of 5.3 is undefined),
// distance scaled and kept above a minimum.
export const MAX_ELEVATION = (89 * Math.PI) / 180;

/** The eye after turning by dAz, dEl (radians) and scaling its distance by k, about the gaze. */
export function orbitEye(eye: readonly number[], gaze: readonly number[], dAz: number, dEl: number, k = 1): number[] {
  const d = [eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]];
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0)) return [...eye];
  const az = Math.atan2(d[1], d[0]) + dAz;
  const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, Math.asin(Math.max(-1, Math.min(1, d[2] / r))) + dEl));
  const r2 = Math.max(1e-3, r * k);
  const round = (x: number) => Number(x.toPrecision(10)); // short numbers in the fields and the link
  return [round(gaze[0] + r2 * Math.cos(el) * Math.cos(az)), round(gaze[1] + r2 * Math.cos(el) * Math.sin(az)), round(gaze[2] + r2 * Math.sin(el))];
}

