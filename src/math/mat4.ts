// 4x4 matrices, row-major, row-vector convention (translation in the last row, as the assignments write).
import * as mat from './mat.ts';
export type Mat4 = Float64Array;
export const create = (): Mat4 => mat.create(4);
export const identity = (): Mat4 => mat.identity(4);
export const fromRows = mat.fromRows;
export const toRows = mat.toRows;
export const add = mat.add;
export const subtract = mat.subtract;
export const multiply = mat.multiply;
export const product = mat.product;
export const transpose = mat.transpose;
export const determinant = mat.determinant;
export const invert = mat.invert;
export const scale = mat.scale;
export const negate = mat.negate;

/** Translation by (dx dy dz): the last row holds the offsets. */
export function translation(dx: number, dy: number, dz: number): Mat4 {
  const m = mat.identity(4);
  m[12] = dx;
  m[13] = dy;
  m[14] = dz;
  return m;
}
/** A row-major Float64 matrix as the Float32Array gl-matrix / WebGL take (same memory layout, no transpose). */
export function toFloat32(m: ArrayLike<number>): Float32Array {
  return Float32Array.from(m as ArrayLike<number>);
}
export { multiply as mul, subtract as sub };
