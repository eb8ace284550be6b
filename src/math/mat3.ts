// 3x3 matrices, row-major, row-vector convention. Thin names over the generic square-matrix module.
import * as mat from './mat.ts';
export type Mat3 = Float64Array;
export const create = (): Mat3 => mat.create(3);
export const identity = (): Mat3 => mat.identity(3);
export const fromRows = mat.fromRows;
export const toRows = mat.toRows;
export const add = mat.add;
export const subtract = mat.subtract;
export const multiply = mat.multiply;
export const transpose = mat.transpose;
export const determinant = mat.determinant;
export const invert = mat.invert;
export const scale = mat.scale;
export const negate = mat.negate;
export { multiply as mul, subtract as sub };
