import { describe, expect, it } from 'vitest';
import * as fc from 'fast-check';
import { CUBE_FACES, CUBE_VERTICES, SURFACE_NOTE } from '../../../src/check/specs/body.ts';
import { createBody } from '../../../src/geometry/body.ts';
import { checkCode as check, specNamed } from '../../check-utils.ts';

const PLANES = `function planes(vertices, faces) {
  return faces.map(([i, j, k]) => {
    const [x1, y1, z1] = vertices[i], [x2, y2, z2] = vertices[j], [x3, y3, z3] = vertices[k];
    const A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1);
    const B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1);
    const C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
    return [A, B, C, -x1 * A - y1 * B - z1 * C];
  });
}`;

// Newell's sums (4.2): a positive multiple of 4.1's plane.
const NEWELL = `function planes(vertices, faces) {
  return faces.map((f) => {
    let A = 0, B = 0, C = 0;
    f.forEach((vi, n) => { const [xi, yi, zi] = vertices[vi], [xj, yj, zj] = vertices[f[(n + 1) % 3]];
      A += (yi - yj) * (zi + zj); B += (zi - zj) * (xi + xj); C += (xi - xj) * (yi + yj); });
    const [x, y, z] = vertices[f[0]];
    return [A, B, C, -A * x - B * y - C * z];
  });
}`;

const INSIDE = `${PLANES}
function insideBody(vertices, faces, point) {
  const [x, y, z] = point;
  return planes(vertices, faces).every(([A, B, C, D]) => A * x + B * y + C * z + D <= 0);
}`;

describe('the generated bodies', () => {
  it('are convex with outward faces, the assignment’s cube among them', () => {
    const arb = specNamed('planes').arbitrary(fc);
    for (const [v, f] of [[CUBE_VERTICES, CUBE_FACES], ...fc.sample(arb, { seed: 3, numRuns: 60 })] as number[][][][]) {
      const b = createBody({ vertices: Float64Array.from(v.flat()), faces: Uint32Array.from(f.flat()) });
      expect(b).toMatchObject({ convex: true, flipped: false, closed: true });
    }
  });
});

describe('planes', () => {
  it('passes 4.1 and Newell’s 4.2 (a positive multiple) on every case', async () => {
    expect(await check('planes', PLANES)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
    expect(await check('planes', NEWELL)).toMatchObject({ cases: 300, passed: 300, firstFailure: null });
  });

  it('fails flipped normals, saying so', async () => {
    const v = await check(
      'planes',
      PLANES.replace('return [A, B, C, -x1 * A - y1 * B - z1 * C]', 'return [-A, -B, -C, x1 * A + y1 * B + z1 * C]'),
    );
    expect(v.firstFailure?.why).toMatch(/^the normal of face 0 .* points the other way/);
  });

  it('fails a wrong D and says which face and what was expected', async () => {
    const v = await check('planes', PLANES.replace('-x1 * A - y1 * B - z1 * C', '-x1 * A - y1 * B'));
    expect(v.firstFailure?.why).toMatch(/^face \d+ \[.*\] is \[.*\], expected \[.*\] \(or a positive multiple\)$/);
  });

  it('shrinks a failing body to the fewest faces that still fail: a tetrahedron, not the 12-face cube', async () => {
    const v = await check('planes', PLANES.replace('-x1 * A - y1 * B - z1 * C', '-x1 * A - y1 * B'));
    const [vertices, faces] = v.firstFailure!.input as number[][][];
    expect(faces).toHaveLength(4);
    expect(vertices).toHaveLength(4);
  });

  it('fails NaN and a missing face, saying what was wrong', async () => {
    const nan = await check('planes', 'function planes(v, f) { return f.map(() => [0, 0, NaN, 0]); }', 3);
    expect(nan.firstFailure?.why).toBe('returned NaN at [0][2]');
    const short = await check('planes', PLANES.replace('return faces.map', 'return faces.slice(1).map'), 3);
    expect(short.firstFailure?.why).toMatch(/^returned \d+ rows, expected \d+$/);
  });
});

describe('insideBody', () => {
  it('passes a right solution on every case', async () => {
    expect(await check('insideBody', INSIDE)).toMatchObject({ cases: 300, passed: 300, note: null, firstFailure: null });
  });

  it('passes the strict 4.12 (the surface outside) with a note', async () => {
    expect(await check('insideBody', INSIDE.replace('<= 0', '< 0'))).toMatchObject({ passed: 300, note: SURFACE_NOTE });
  });

  it('fails a test with the sign the wrong way (normals taken inward)', async () => {
    const v = await check('insideBody', INSIDE.replace('<= 0', '>= 0'));
    expect(v.firstFailure?.why).toMatch(/^returned (true|false), expected (false|true): \(.*\) is (inside|outside)$/);
  });

  it('fails a test that looks at one face only, on a small case', async () => {
    const v = await check('insideBody', INSIDE.replace('.every(', '.slice(0, 1).every('));
    expect(v.firstFailure?.why).toMatch(/expected false: .* is outside/);
  });

  it('fails a value that is not a boolean', async () => {
    const v = await check('insideBody', 'function insideBody() { return "yes"; }', 3);
    expect(v.firstFailure?.why).toBe('returned "yes", expected true or false');
  });
});
