// The view transformation T = T1 T2 T3 T4 T5 of section 5.1 and the perspective projection P of
// section 5.2, for row vectors (A_o = A_s T, formula 5.1). Matrices are 4x4 row-major Float64Array,
// which is also the memory layout gl-matrix / WebGL expect (see mat.ts), with no transpose.
//
// The eye system is left-handed: x right, y up, z along the view, from O towards G. T equals
// gl-matrix's lookAt(O, G, up = (0, 0, 1)) with its z column negated.
//
// Eye straight above or below the gaze (x_g1 = y_g1 = 0 exactly): α of formula 5.3 is undefined. We
// take α = 0 (cos α = 1, sin α = 0), i.e. T2 = I. Then β = 180° (eye above) or 0 (eye below);
// looking down, the scene's +x axis points up on the screen and +y to the left; looking up, −x
// points up. It is the limit of the general case as the eye approaches the vertical from the −x
// side, rather than an error. Anywhere else, however close to the vertical, α is the assignment's:
// snapping a near-vertical eye to α = 0 would turn the picture over as it crosses the threshold.
// gl-matrix's lookAt(O, G, (0, 0, 1)) has no answer on the vertical (up ∥ view direction):
// viewUp(T) gives the up vector that makes lookAt agree with T for every eye, vertical ones included.
//
// α and β depend on the direction of G − O only, so they are computed from G − O scaled by a power
// of two (exact) into the middle of the doubles: eye and gaze may be 1e-300 apart, or 1e300.

export type Vec3In = ArrayLike<number>;

export type ViewResult =
  | {
      ok: true;
      T1: Float64Array;
      T2: Float64Array;
      T3: Float64Array;
      T4: Float64Array;
      T5: Float64Array;
      T: Float64Array;
      H: number;
      /** The eye is exactly above or below the gaze (x_g1 = y_g1 = 0): α of 5.3 is undefined and taken as 0. */
      vertical: boolean;
    }
  | { ok: false; error: string };

const rows = (...r: number[][]): Float64Array => Float64Array.from(r.flat());

/** a b for 4x4 row-major. */
function mul(a: Float64Array, b: Float64Array): Float64Array {
  const o = new Float64Array(16);
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[i * 4 + k] * b[k * 4 + j];
      o[i * 4 + j] = s;
    }
  return o;
}

/** A vector times a power of two that brings its largest component near 1: the same direction, exactly. */
function unitScale(...v: number[]): number[] {
  const e = Math.floor(Math.log2(Math.max(...v.map(Math.abs)))); // −1074 … 1023
  const k1 = 2 ** -Math.trunc(e / 2),
    k2 = 2 ** (Math.trunc(e / 2) - e); // 2^−e in two factors that are doubles (2^1074 is not)
  return v.map((c) => c * k1 * k2);
}

/** T1..T5 and T = T1 T2 T3 T4 T5 (formulas 5.2 to 5.6) for eye O and gaze G; H = |O − G| (5.8). */
export function viewTransform(eye: Vec3In, gaze: Vec3In): ViewResult {
  const [xo, yo, zo] = [eye[0], eye[1], eye[2]];
  const [xg, yg, zg] = [gaze[0], gaze[1], gaze[2]];
  for (const c of [xo, yo, zo, xg, yg, zg])
    if (!Number.isFinite(c)) return { ok: false, error: 'the eye and the gaze need finite coordinates' };
  if (xo === xg && yo === yg && zo === zg)
    return { ok: false, error: 'the eye and the gaze are the same point: there is no view direction' };
  // formula 5.2
  const T1 = rows([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-xo, -yo, -zo, 1]);
  const H = Math.hypot(xg - xo, yg - yo, zg - zo); // formula 5.8
  if (!(1 / H < Infinity))
    return { ok: false, error: `the eye and the gaze are too close together (H = ${H}): 1/H of P (formula 5.10) overflows` };
  const [xg1, yg1, zg1] = unitScale(xg - xo, yg - yo, zg - zo); // the direction of G1 = G T1
  // formula 5.3; α = 0 only when the eye is exactly above or below the gaze (α undefined there).
  // α is the direction of (x_g1, y_g1) alone, scaled on its own: 1e-300 beside z_g1 is subnormal.
  const r1 = Math.hypot(xg1, yg1);
  const straight = xg === xo && yg === yo;
  const [xa, ya] = straight ? [1, 0] : unitScale(xg - xo, yg - yo);
  const ra = Math.hypot(xa, ya);
  const sinA = ya / ra,
    cosA = xa / ra;
  const T2 = rows([cosA, -sinA, 0, 0], [sinA, cosA, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]);
  const xg2 = r1,
    zg2 = zg1;
  // formula 5.4
  const r2 = Math.hypot(xg2, zg2);
  const sinB = xg2 / r2,
    cosB = zg2 / r2;
  const T3 = rows([cosB, 0, sinB, 0], [0, 1, 0, 0], [-sinB, 0, cosB, 0], [0, 0, 0, 1]);
  // formula 5.5
  const T4 = rows([0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]);
  const T5 = rows([-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]);
  // formula 5.6
  const T = mul(mul(mul(mul(T1, T2), T3), T4), T5);
  return { ok: true, T1, T2, T3, T4, T5, T, H, vertical: straight };
}

/**
 * The scene direction that is up on the screen: the eye system's +y axis in scene coordinates,
 * column 2 of T's rotation (orthogonal, so its inverse is its transpose). Given to gl-matrix's
 * lookAt as `up` it reproduces T exactly, also with the eye straight above or below the gaze,
 * where (0 0 1) is parallel to the view: there it is (1 0 0) looking down and (−1 0 0) looking up
 * (α = 0). Elsewhere it is (0 0 1) made perpendicular to the view, which lookAt does itself.
 */
export function viewUp(T: ArrayLike<number>): [number, number, number] {
  return [T[1] + 0, T[5] + 0, T[9] + 0];
}

/** H = |O − G|, the distance of the projection plane from the eye (formula 5.8). */
export function eyeDistance(eye: Vec3In, gaze: Vec3In): number {
  return Math.hypot(eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]);
}

/** P of formula 5.10: [x y z 1] P = [x_o  y_o  0  z_o / H]. */
export function perspective(H: number): Float64Array {
  return rows([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1 / H], [0, 0, 0, 0]);
}

/** A 4x4 row-major matrix as an array of 4 rows (for printing and --json). */
export function matrixRows(m: ArrayLike<number>): number[][] {
  return [0, 1, 2, 3].map((i) => [m[i * 4], m[i * 4 + 1], m[i * 4 + 2], m[i * 4 + 3]]);
}
