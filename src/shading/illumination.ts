// Phong's illumination model of section 7.4, for one point of a surface, per colour channel:
//   ambient  I_a k_a                                  (7.5)
//   diffuse  I_i k_d (L·N), 0 when L·N < 0            (7.6), together (7.7)
//   specular I_i k_s (R·V)^n                          (7.8), all three (7.9)
//   distance I_i / (r + k) instead of I_i             (7.10)
// Intensities are in 0..255; a result beyond 255 is given 255 ("the maximum value is associated
// to that result"), one below 0 becomes 0. With RGB, the body colour scales k_a and k_d per channel
// and the light colour scales I_i; the specular highlight takes the light's colour. Grey is the
// default: a white body under a white light, so the three channels are the assignment's one I.

export interface Lighting {
  /** Position of the point light in the scene system. */
  light: ArrayLike<number>;
  /** The eye O, for V in the specular term. */
  eye: ArrayLike<number>;
  /** I_a: the intensity wanted for surfaces the light does not reach (0–255). */
  Ia: number;
  ka: number;
  /** I_i: the light source's intensity (0–255). */
  Ii: number;
  kd: number;
  /** Specular term of (7.9) on/off, its k_s and roughness index n. */
  specular: boolean;
  ks: number;
  n: number;
  /** Distance term of (7.10) on/off and its k; r is the distance from the point to the light. */
  distance: boolean;
  k: number;
  /** Body and light colours, each channel 0..1 (1, 1, 1 for grey). */
  body: ArrayLike<number>;
  lightColor: ArrayLike<number>;
}

export function defaultLighting(light: ArrayLike<number>, eye: ArrayLike<number>): Lighting {
  return {
    light,
    eye,
    Ia: 255,
    ka: 0.2,
    Ii: 255,
    kd: 0.8,
    specular: false,
    ks: 0.5,
    n: 20,
    distance: false,
    k: 1,
    body: [1, 1, 1],
    lightColor: [1, 1, 1],
  };
}

const clamp255 = (x: number): number => (x > 255 ? 255 : x > 0 ? x : 0);

/**
 * The intensities I_r, I_g, I_b (each 0..255, clamped) at point P with unit normal N; L is the
 * unit vector from P towards the light, V from P towards the eye, R the reflection of L about N.
 */
export function illuminate(
  out: Float64Array | number[],
  m: Lighting,
  px: number,
  py: number,
  pz: number,
  nx: number,
  ny: number,
  nz: number,
): void {
  const s = scalars;
  s[0] = px;
  s[1] = py;
  s[2] = pz;
  s[3] = nx;
  s[4] = ny;
  s[5] = nz;
  illuminateAt(out, m, s, 0, s, 3);
}
const scalars = new Float64Array(6);

/**
 * illuminate with P = (p[i], p[i + 1], p[i + 2]) and N = (n[j], n[j + 1], n[j + 2]) read from
 * arrays (a body's vertices and normals): the same numbers, without passing six of them to a call
 * (which costs an allocation each in V8 when the call is not inlined).
 */
export function illuminateAt(
  out: Float64Array | number[],
  m: Lighting,
  p: ArrayLike<number>,
  i: number,
  n: ArrayLike<number>,
  j: number,
): void {
  const px = p[i],
    py = p[i + 1],
    pz = p[i + 2];
  const nx = n[j],
    ny = n[j + 1],
    nz = n[j + 2];
  let lx = m.light[0] - px,
    ly = m.light[1] - py,
    lz = m.light[2] - pz;
  const r = Math.sqrt(lx * lx + ly * ly + lz * lz);
  if (r > 0) {
    lx /= r;
    ly /= r;
    lz /= r;
  }
  const ln = lx * nx + ly * ny + lz * nz;
  const diffuse = ln > 0 ? ln : 0; // φ > 90°: the light is behind the surface, no diffuse part
  let spec = 0;
  if (m.specular && ln > 0) {
    let vx = m.eye[0] - px,
      vy = m.eye[1] - py,
      vz = m.eye[2] - pz;
    const vl = Math.sqrt(vx * vx + vy * vy + vz * vz);
    if (vl > 0) {
      vx /= vl;
      vy /= vl;
      vz /= vl;
    }
    const rx = 2 * ln * nx - lx,
      ry = 2 * ln * ny - ly,
      rz = 2 * ln * nz - lz; // R = 2(L·N)N − L
    const rv = rx * vx + ry * vy + rz * vz;
    if (rv > 0) spec = m.ks * Math.pow(rv, m.n);
  }
  const Ii = m.distance ? m.Ii / (r + m.k) : m.Ii; // (7.10)
  const amb = m.Ia * m.ka;
  const b = m.body,
    c = m.lightColor;
  out[0] = clamp255(amb * b[0] + Ii * c[0] * (m.kd * b[0] * diffuse + spec));
  out[1] = clamp255(amb * b[1] + Ii * c[1] * (m.kd * b[1] * diffuse + spec));
  out[2] = clamp255(amb * b[2] + Ii * c[2] * (m.kd * b[2] * diffuse + spec));
}
