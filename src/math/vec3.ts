// 3D vectors as row vectors (x y z), formulas (1.1)–(1.6). Functions write into `out` and return it.
export type Vec3 = Float64Array | number[];
export type ReadonlyVec3 = Readonly<Float64Array> | readonly number[];

export function create(): Float64Array {
  return new Float64Array(3);
}
export function fromValues(x: number, y: number, z: number): Float64Array {
  const out = new Float64Array(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}
export function set<T extends Vec3>(out: T, x: number, y: number, z: number): T {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}
export function copy<T extends Vec3>(out: T, a: ReadonlyVec3): T {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}
/** formula (1.1) */
export function add<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): T {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}
export function subtract<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): T {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}
export function scale<T extends Vec3>(out: T, a: ReadonlyVec3, s: number): T {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}
/** out = a + b·s */
export function scaleAndAdd<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, s: number): T {
  out[0] = a[0] + b[0] * s;
  out[1] = a[1] + b[1] * s;
  out[2] = a[2] + b[2] * s;
  return out;
}
export function negate<T extends Vec3>(out: T, a: ReadonlyVec3): T {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  return out;
}
/** formula (1.2) */
export function dot(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/** formula (1.6) */
export function cross<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): T {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    bx = b[0],
    by = b[1],
    bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}
export function length(a: ReadonlyVec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}
export function distance(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
/** The unit vector of a; the zero vector stays zero (never NaN). */
export function normalize<T extends Vec3>(out: T, a: ReadonlyVec3): T {
  const len = length(a);
  if (!(len > 0)) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    return out;
  }
  out[0] = a[0] / len;
  out[1] = a[1] / len;
  out[2] = a[2] / len; // divide: 1/len overflows for tiny vectors
  return out;
}
/** cos θ between a and b, formula (1.3); 0 when either is the zero vector. */
export function cosAngle(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const d = length(a) * length(b);
  return d > 0 ? dot(a, b) / d : 0;
}
/** The vector projection of a on b, formula (1.5). */
export function project<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): T {
  const bb = dot(b, b);
  return scale(out, b, bb > 0 ? dot(a, b) / bb : 0);
}
export function lerp<T extends Vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, t: number): T {
  out[0] = a[0] + (b[0] - a[0]) * t;
  out[1] = a[1] + (b[1] - a[1]) * t;
  out[2] = a[2] + (b[2] - a[2]) * t;
  return out;
}
/** Row vector times 3x3 matrix (row-major): out = a M. */
export function transformMat3<T extends Vec3>(out: T, a: ReadonlyVec3, m: ArrayLike<number>): T {
  const x = a[0],
    y = a[1],
    z = a[2];
  out[0] = x * m[0] + y * m[3] + z * m[6];
  out[1] = x * m[1] + y * m[4] + z * m[7];
  out[2] = x * m[2] + y * m[5] + z * m[8];
  return out;
}
/** The point (x y z 1) times a 4x4 matrix (row-major), divided by the homogeneous coordinate h (2.2). */
export function transformPoint<T extends Vec3>(out: T, a: ReadonlyVec3, m: ArrayLike<number>): T {
  const x = a[0],
    y = a[1],
    z = a[2];
  const h = x * m[3] + y * m[7] + z * m[11] + m[15];
  const s = h !== 0 ? 1 / h : 0;
  out[0] = (x * m[0] + y * m[4] + z * m[8] + m[12]) * s;
  out[1] = (x * m[1] + y * m[5] + z * m[9] + m[13]) * s;
  out[2] = (x * m[2] + y * m[6] + z * m[10] + m[14]) * s;
  return out;
}
export { subtract as sub, scale as mulScalar, distance as dist, length as len };
