// Our math module against gl-matrix on random inputs (property tests) and on the singular cases.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { vec3 as gv3, vec4 as gv4, mat3 as gm3, mat4 as gm4, glMatrix } from 'gl-matrix';
import * as vec3 from '../../../src/math/vec3.ts';
import * as vec4 from '../../../src/math/vec4.ts';
import * as mat from '../../../src/math/mat.ts';
import * as mat4 from '../../../src/math/mat4.ts';
import { expectClose } from '../../test-utils.ts';

glMatrix.setMatrixArrayType(Array); // gl-matrix in float64, so the comparison is exact to rounding
const num = fc.integer({ min: -100000, max: 100000 }).map((k) => k / 1000);
const v3 = fc.tuple(num, num, num);
const v4 = fc.tuple(num, num, num, num);
const m3 = fc.array(num, { minLength: 9, maxLength: 9 });
const m4 = fc.array(num, { minLength: 16, maxLength: 16 });
const runs = { numRuns: 300 };

describe('vec3 against gl-matrix', () => {
  it('add, subtract, scale, negate, dot, cross, length, normalize', () =>
    fc.assert(
      fc.property(v3, v3, num, (a, b, s) => {
        expectClose(vec3.add([0, 0, 0], a, b), gv3.add([0, 0, 0] as unknown as gv3, a, b) as number[]);
        expectClose(vec3.subtract([0, 0, 0], a, b), gv3.subtract([0, 0, 0] as unknown as gv3, a, b) as number[]);
        expectClose(vec3.scale([0, 0, 0], a, s), gv3.scale([0, 0, 0] as unknown as gv3, a, s) as number[]);
        expectClose(vec3.negate([0, 0, 0], a), gv3.negate([0, 0, 0] as unknown as gv3, a) as number[]);
        expectClose(vec3.dot(a, b), gv3.dot(a, b), 1e-9);
        expectClose(vec3.cross([0, 0, 0], a, b), gv3.cross([0, 0, 0] as unknown as gv3, a, b) as number[], 1e-9);
        expectClose(vec3.length(a), gv3.length(a));
        expectClose(vec3.normalize([0, 0, 0], a), gv3.normalize([0, 0, 0] as unknown as gv3, a) as number[]);
      }),
      runs,
    ));
  it('the zero vector normalizes to zero, never NaN', () => {
    expect(Array.from(vec3.normalize([1, 1, 1], [0, 0, 0]))).toEqual([0, 0, 0]);
  });
  it('row vector times 3x3 equals gl-matrix transformMat3 of the same memory', () =>
    fc.assert(
      fc.property(v3, m3, (a, m) => {
        expectClose(
          vec3.transformMat3([0, 0, 0], a, m),
          gv3.transformMat3([0, 0, 0] as unknown as gv3, a, m as unknown as gm3) as number[],
          1e-9,
        );
      }),
      runs,
    ));
});

describe('vec4 against gl-matrix', () => {
  it('add, subtract, scale, dot, length, normalize, v·M', () =>
    fc.assert(
      fc.property(v4, v4, num, m4, (a, b, s, m) => {
        expectClose(vec4.add([0, 0, 0, 0], a, b), gv4.add([0, 0, 0, 0] as unknown as gv4, a, b) as number[]);
        expectClose(vec4.subtract([0, 0, 0, 0], a, b), gv4.subtract([0, 0, 0, 0] as unknown as gv4, a, b) as number[]);
        expectClose(vec4.scale([0, 0, 0, 0], a, s), gv4.scale([0, 0, 0, 0] as unknown as gv4, a, s) as number[]);
        expectClose(vec4.dot(a, b), gv4.dot(a, b), 1e-9);
        expectClose(vec4.normalize([0, 0, 0, 0], a), gv4.normalize([0, 0, 0, 0] as unknown as gv4, a) as number[]);
        // A row-major M has gl-matrix's column-major layout of the same transform: v M = transformMat4(v, M).
        expectClose(
          vec4.transformMat4([0, 0, 0, 0], a, m),
          gv4.transformMat4([0, 0, 0, 0] as unknown as gv4, a, m as unknown as gm4) as number[],
          1e-9,
        );
      }),
      runs,
    ));
});

describe('matrices against gl-matrix', () => {
  // gl-matrix multiply(out, a, b) computes a·b on column-major memory; on our row-major memory that is
  // (aᵀ·bᵀ) read back transposed = (b·a) in our terms. So ours(a, b) = gl(b, a).
  it('3x3: add, multiply, transpose, determinant, inverse', () =>
    fc.assert(
      fc.property(m3, m3, (a, b) => {
        expectClose(mat.add(mat.create(3), a, b), gm3.add(gm3.create(), a as unknown as gm3, b as unknown as gm3) as number[]);
        expectClose(
          mat.multiply(mat.create(3), a, b),
          gm3.multiply(gm3.create(), b as unknown as gm3, a as unknown as gm3) as number[],
          1e-9,
        );
        expectClose(mat.transpose(mat.create(3), a), gm3.transpose(gm3.create(), a as unknown as gm3) as number[]);
        expectClose(mat.determinant(a), gm3.determinant(a as unknown as gm3), 1e-7);
        const ours = mat.invert(mat.create(3), a);
        const theirs = gm3.invert(gm3.create(), a as unknown as gm3);
        if (ours && Math.abs(mat.determinant(a)) > 1e-3) expectClose(ours, theirs as number[], 1e-6);
      }),
      runs,
    ));
  it('4x4: multiply, transpose, determinant, inverse, and M·M⁻¹ = I', () =>
    fc.assert(
      fc.property(m4, m4, (a, b) => {
        expectClose(
          mat.multiply(mat.create(4), a, b),
          gm4.multiply(gm4.create(), b as unknown as gm4, a as unknown as gm4) as number[],
          1e-9,
        );
        expectClose(mat.transpose(mat.create(4), a), gm4.transpose(gm4.create(), a as unknown as gm4) as number[]);
        expectClose(mat.determinant(a), gm4.determinant(a as unknown as gm4), 1e-6);
        const inv = mat.invert(mat.create(4), a);
        if (inv && Math.abs(mat.determinant(a)) > 1) {
          expectClose(inv, gm4.invert(gm4.create(), a as unknown as gm4) as number[], 1e-6);
          expectClose(mat.multiply(mat.create(4), a, inv), mat.identity(4), 1e-6);
        }
      }),
      runs,
    ));
  it('a singular matrix has no inverse: null, never Infinity entries', () => {
    expect(mat.invert(mat.create(3), [1, 2, 3, 2, 4, 6, 7, 8, 9])).toBeNull();
    expect(mat.invert(mat.create(3), new Array(9).fill(0))).toBeNull();
    expect(mat.invert(mat.create(4), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1])).toBeNull();
    expect(mat.invert(mat.create(3), [1, 2, 3, 4, 5, 6, 7, 8, 9])).toBeNull(); // det 0 up to rounding
    expect(mat.determinant([1, 2, 3, 2, 4, 6, 7, 8, 9])).toBe(0);
  });
  it('multiply may write into one of its operands', () => {
    const a = mat.fromRows([
      [1, 2],
      [3, 4],
    ]);
    mat.multiply(a, a, a);
    expect(Array.from(a)).toEqual([7, 10, 15, 22]);
  });
});

describe('row-vector convention', () => {
  it('translation sits in the last row and moves a point by v M', () => {
    const T = mat4.translation(1, 2, 3);
    expect(mat.toRows(T)[3]).toEqual([1, 2, 3, 1]);
    expectClose(vec3.transformPoint([0, 0, 0], [5, 5, 5], T), [6, 7, 8]);
  });
  it('a row-major Float64 matrix converted to Float32 is gl-matrix’s matrix of the same transform (no transpose)', () => {
    const T = mat.product(
      mat4.translation(1, 2, 3),
      mat.fromRows([
        [0, 1, 0, 0],
        [-1, 0, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
    const f32 = mat4.toFloat32(T);
    // In row-vector terms T first translates, then rotates by +90° about z. gl-matrix (column
    // vectors) writes the same transform as R · Tr.
    const both = gm4.multiply(
      gm4.create(),
      gm4.fromRotation(gm4.create(), Math.PI / 2, [0, 0, 1]),
      gm4.fromTranslation(gm4.create(), [1, 2, 3]),
    );
    expectClose(Array.from(f32), both as number[], 1e-6);
    // And applying both to a point agrees.
    const p = vec3.transformPoint([0, 0, 0], [1, 0, 0], T);
    const q = gv3.transformMat4([0, 0, 0] as unknown as gv3, [1, 0, 0], both);
    expectClose(p, q as number[], 1e-9);
  });
});
