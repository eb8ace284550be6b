// backFacesShared (src/view/backface.ts), the frame's one pass over the faces, gives exactly what
// the three separate tests give (backFaces): the same face marked, the same counts, for eyes all
// around the bodies, eyes in the planes of faces (edge-on), eyes near and behind faces.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody, type Body } from '../../../src/geometry/body.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { transformVertices } from '../../../src/view/project.ts';
import { backFaces, backFacesShared, type BackFaceTest } from '../../../src/view/backface.ts';
import { faceCentres } from '../../../src/shading/normals.ts';

function same(b: Body, eye: number[], gaze: number[], use: BackFaceTest): void {
  const v = viewTransform(eye, gaze);
  if (!v.ok) return;
  const m = b.faceCount;
  const a = new Uint8Array(m),
    s = new Uint8Array(m);
  const want = backFaces(b.vertices, b.faces, b.planes, eye, v.T, v.H, use, a);
  const eyeV = transformVertices(b.vertices, v.T);
  const got = backFacesShared(
    b.faces,
    b.planes,
    faceCentres(b.vertices, b.faces),
    eyeV,
    eye,
    v.H,
    use,
    s,
    new Float64Array(3 * b.vertexCount),
  );
  expect(got, `eye ${eye}`).toEqual(want);
  expect(Array.from(s), `eye ${eye}`).toEqual(Array.from(a));
}

describe('backFacesShared equals backFaces', () => {
  it('on random eyes around each normalised body, for each test', async () => {
    for (const name of ['cube', 'tetrahedron', 'icosphere', 'torus', 'bunny'] as const) {
      const b = normalizeBody(await loadBundledBody(name));
      fc.assert(
        fc.property(
          fc.tuple(
            fc.double({ min: -6, max: 6, noNaN: true }),
            fc.double({ min: -6, max: 6, noNaN: true }),
            fc.double({ min: -6, max: 6, noNaN: true }),
          ),
          fc.constantFrom<BackFaceTest>('angle', 'plane', 'projection'),
          (eye, use) => same(b, eye, [0, 0, 0], use),
        ),
        { numRuns: name === 'bunny' ? 30 : 150 },
      );
    }
  });

  it('edge-on and close: eyes in the planes of the cube faces, at a vertex, just off a face, with the gaze aside', async () => {
    const cube = normalizeBody(await loadBundledBody('cube'));
    const eyes = [
      [1, 1, 3],
      [3, 1, 1],
      [1, 3, 0.2],
      [2, 2, 2],
      [1 + 1e-13, 0.3, 0.2],
      [1 + 1e-9, 0.3, 0.2],
      [0.99999, 0.3, 0.2],
      [0.3, 0.2, 1.05],
    ];
    for (const eye of eyes)
      for (const gaze of [
        [0, 0, 0],
        [0, 0, -5],
        [eye[0] + 1, eye[1], eye[2] + 0.5],
      ])
        for (const use of ['angle', 'plane', 'projection'] as const) same(cube, eye, gaze, use);
  });
});
