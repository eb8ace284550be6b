// Homogeneous row vectors (x y z h). v' = v M with M a row-major 4x4 matrix.
export type Vec4 = Float64Array | number[];
export type ReadonlyVec4 = Readonly<Float64Array> | readonly number[];

export function create(): Float64Array {
  return new Float64Array(4);
}
export function fromValues(x: number, y: number, z: number, h: number): Float64Array {
  const out = new Float64Array(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = h;
  return out;
}
export function add<T extends Vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): T {
  for (let i = 0; i < 4; i++) out[i] = a[i] + b[i];
  return out;
}
export function subtract<T extends Vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): T {
  for (let i = 0; i < 4; i++) out[i] = a[i] - b[i];
  return out;
}
export function scale<T extends Vec4>(out: T, a: ReadonlyVec4, s: number): T {
  for (let i = 0; i < 4; i++) out[i] = a[i] * s;
  return out;
}
export function negate<T extends Vec4>(out: T, a: ReadonlyVec4): T {
  for (let i = 0; i < 4; i++) out[i] = -a[i];
  return out;
}
export function dot(a: ReadonlyVec4, b: ReadonlyVec4): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}
export function length(a: ReadonlyVec4): number {
  return Math.hypot(a[0], a[1], a[2], a[3]);
}
export function normalize<T extends Vec4>(out: T, a: ReadonlyVec4): T {
  const len = length(a);
  for (let i = 0; i < 4; i++) out[i] = len > 0 ? a[i] / len : 0;
  return out;
}
/** Row vector times a row-major 4x4 matrix: out = a M. */
export function transformMat4<T extends Vec4>(out: T, a: ReadonlyVec4, m: ArrayLike<number>): T {
  const x = a[0],
    y = a[1],
    z = a[2],
    w = a[3];
  out[0] = x * m[0] + y * m[4] + z * m[8] + w * m[12];
  out[1] = x * m[1] + y * m[5] + z * m[9] + w * m[13];
  out[2] = x * m[2] + y * m[6] + z * m[10] + w * m[14];
  out[3] = x * m[3] + y * m[7] + z * m[11] + w * m[15];
  return out;
}
/** Projection of a homogeneous point to 3D by formula (2.2); null when h = 0 (a point at infinity). */
export function toCartesian(a: ReadonlyVec4): [number, number, number] | null {
  const h = a[3];
  if (h === 0 || !Number.isFinite(h)) return null;
  return [a[0] / h, a[1] / h, a[2] / h];
}
export { subtract as sub };
