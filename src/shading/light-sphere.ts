// Where the light of lab 7 is, as a handle on the image: the light moves on a sphere about the
// body's centre (the origin once the body is placed into [−1, 1], section 7.2). The handle is a
// point u of the unit disc, in units of half the image's diagonal from the image's centre, y up.
// Its distance from the centre is the angle θ between the light and the eye seen from the body's
// centre, θ = π |u|: at the centre the light shines from the eye's side, half-way out (|u| = ½)
// from the side, at the image's corners (|u| = 1) from straight behind the body. Its direction is
// the light's direction across the image: the eye system's x (right) and y (up) axes.
import { viewTransform } from '../view/transform.ts';

const ORIGIN: readonly number[] = [0, 0, 0];

/** The eye system's axes X, Y, Z in the scene (the columns of T's rotation), or null without a view. */
function axes(eye: ArrayLike<number>, gaze: ArrayLike<number>): number[][] | null {
  const v = viewTransform(eye, gaze);
  if (!v.ok) return null;
  return [0, 1, 2].map((j) => [v.T[j], v.T[4 + j], v.T[8 + j]]);
}

/** The handle of a light at `light` (see the file's comment); the centre for a light at the body's centre. */
export function lightHandle(
  eye: ArrayLike<number>,
  gaze: ArrayLike<number>,
  light: ArrayLike<number>,
  centre: ArrayLike<number> = ORIGIN,
): [number, number] | null {
  const ax = axes(eye, gaze);
  if (!ax) return null;
  const d = [light[0] - centre[0], light[1] - centre[1], light[2] - centre[2]];
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0) || !Number.isFinite(r)) return [0, 0];
  const [a, b, c] = ax.map((e) => (d[0] * e[0] + d[1] * e[1] + d[2] * e[2]) / r);
  const across = Math.hypot(a, b);
  const rho = Math.atan2(across, -c) / Math.PI; // θ / π; −Z points from the body towards the eye
  return across > 0 ? [(rho * a) / across, (rho * b) / across] : [rho, 0];
}

/** The light at handle u (clamped to the unit disc), at distance r from the body's centre. */
export function lightAtHandle(
  eye: ArrayLike<number>,
  gaze: ArrayLike<number>,
  u: ArrayLike<number>,
  r: number,
  centre: ArrayLike<number> = ORIGIN,
): number[] | null {
  const ax = axes(eye, gaze);
  if (!ax) return null;
  const len = Math.hypot(u[0], u[1]);
  const theta = Math.PI * Math.min(1, len);
  const s = Math.sin(theta);
  const a = len > 0 ? (s * u[0]) / len : 0,
    b = len > 0 ? (s * u[1]) / len : 0,
    c = -Math.cos(theta);
  return [0, 1, 2].map((i) => centre[i] + r * (a * ax[0][i] + b * ax[1][i] + c * ax[2][i]));
}
