// The planes of a convex body one at a time (planeSide, src/geometry/inside.ts): VR_i at V and its
// sign, which the step-through walks and the planes table colours; their signs give pointInBody's
// verdict (4.12, 4.13) for bodies of any size.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { createBody, type Body } from '../../../src/geometry/body.ts';
import { planeSide, pointInBody } from '../../../src/geometry/inside.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';

/** The verdict the walk's last step says: some VR_i > 0 outside, every VR_i < 0 inside, else on the surface. */
function walkVerdict(b: Body, p: readonly number[]): string {
  let worst = -1;
  for (let f = 0; f < b.faceCount; f++) worst = Math.max(worst, planeSide(b, f, p).sign);
  return worst > 0 ? 'outside' : worst < 0 ? 'inside' : 'surface';
}

const scaled = (b: Body, s: number): Body => createBody({ vertices: b.vertices.map((x) => x * s), faces: b.faces }, `${b.name} ×${s}`);

describe('planeSide', () => {
  it('on the unit cube: VR_i = A x + B y + C z + D of each face, negative inside, zero on a face', async () => {
    const cube = await loadBundledBody('cube');
    for (let f = 0; f < cube.faceCount; f++) {
      const [A, B, C, D] = cube.planes.subarray(f * 4, f * 4 + 4);
      expect(planeSide(cube, f, [0.3, 0.4, 0.6]).vr).toBe(A * 0.3 + B * 0.4 + C * 0.6 + D);
      expect(planeSide(cube, f, [0.3, 0.4, 0.6]).sign).toBe(-1);
    }
    expect(walkVerdict(cube, [1, 0.5, 0.5])).toBe('surface');
  });

  it('a point 1e-10 outside a cube of side 1e-3 is outside, as pointInBody says (not "on the surface")', async () => {
    const small = scaled(await loadBundledBody('cube'), 1e-3);
    const p = [1e-3 + 1e-10, 5e-4, 5e-4];
    expect(pointInBody(small, p).verdict).toBe('outside');
    expect(walkVerdict(small, p)).toBe('outside');
  });

  it('property: for convex bodies of sizes 1e-4 … 1e4 the signs give pointInBody’s verdict, near the faces too', async () => {
    const bodies = [await loadBundledBody('cube'), await loadBundledBody('tetrahedron'), await loadBundledBody('icosphere')];
    fc.assert(
      fc.property(
        fc.constantFrom(...bodies),
        fc.constantFrom(1e-4, 1e-2, 1, 100, 1e4),
        fc.tuple(
          fc.double({ min: -1.5, max: 1.5, noNaN: true }),
          fc.double({ min: -1.5, max: 1.5, noNaN: true }),
          fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        ),
        fc.constantFrom(0, 1e-12, 1e-10, -1e-10, 1e-7),
        (body, s, q, nudge) => {
          const b = scaled(body, s);
          // a vertex pushed out or in by a relative nudge, or a point of the box around the body
          const v = b.vertices.subarray(0, 3);
          const p = nudge === 0 ? q.map((x) => x * s) : Array.from(v, (x) => x + nudge * s * Math.sign(x || 1));
          expect(walkVerdict(b, p)).toBe(pointInBody(b, p).verdict);
        },
      ),
      { numRuns: 500 },
    );
  });
});
