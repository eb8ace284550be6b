// Section 7.2's normalisation (normalizeBody) is a similarity: it moves and scales the vertices and
// recomputes what depends on them (box, planes, volume), and keeps the surface's topology (edges,
// winding, closedness, convexity) of the input instead of building it again, so that a course model
// is normalised on the page's thread in a few milliseconds. Every field equals a full build's.
import { describe, it, expect } from 'vitest';
import { createBody, normalizeBody, type Body } from '../../../src/geometry/body.ts';
import { BODY_NAMES } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { withUpAxis } from '../../../src/geometry/up-axis.ts';

/** A body built from scratch on the normalised vertices (what normalizeBody did before). */
const rebuilt = (n: Body) => createBody({ vertices: n.vertices, faces: n.faces }, n.name);

const edgeSet = (b: Body) => Array.from({ length: b.edges.length / 2 }, (_, i) => `${b.edges[2 * i]},${b.edges[2 * i + 1]}`).sort();

const FIELDS = ['vertexCount', 'faceCount', 'min', 'max', 'centre', 'size', 'consistent', 'closed', 'convex', 'degenerateFaces'] as const;

function expectSameAsBuilt(b: Body) {
  const n = normalizeBody(b);
  const r = rebuilt(n);
  for (const k of FIELDS) expect(n[k], `${b.name}: ${k}`).toEqual(r[k]);
  expect(n.faces).toEqual(r.faces);
  expect(n.planes).toEqual(r.planes);
  // the same edges (their order is the input's) and every face's sides naming them
  expect(edgeSet(n)).toEqual(edgeSet(r));
  for (let f = 0; f < n.faceCount; f++)
    for (let k = 0; k < 3; k++) {
      const e = n.faceEdges[f * 3 + k],
        a = n.faces[f * 3 + k],
        b = n.faces[f * 3 + ((k + 1) % 3)];
      expect([n.edges[e * 2], n.edges[e * 2 + 1]]).toEqual([Math.min(a, b), Math.max(a, b)]);
    }
  expect(n.volume).toBeCloseTo(r.volume, 12);
  expect(n.flipped).toBe(b.flipped || r.flipped);
  expect(Math.max(...n.size)).toBe(2);
}

describe('normalizeBody', () => {
  it('gives every bundled body (and turned y-up) the fields a full build gives', async () => {
    for (const name of BODY_NAMES) {
      const b = await loadBundledBody(name);
      expectSameAsBuilt(b);
      expectSameAsBuilt(withUpAxis(b, 'y'));
    }
  });

  it('keeps an open, an inconsistent and an inward-wound body as a build would', () => {
    const v = Float64Array.from([0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0, 4]);
    expectSameAsBuilt(createBody({ vertices: v, faces: Uint32Array.from([0, 2, 1, 0, 1, 3, 0, 3, 2]) }, 'open'));
    expectSameAsBuilt(createBody({ vertices: v, faces: Uint32Array.from([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 3, 2]) }, 'inconsistent'));
    const inward = createBody({ vertices: v, faces: Uint32Array.from([0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2]) }, 'inward');
    expect(inward.flipped).toBe(true);
    expectSameAsBuilt(inward);
  });

  it('shares the input’s topology instead of building it again (the edges of a course model are not recounted)', async () => {
    const b = await loadBundledBody('bunny');
    const n = normalizeBody(b);
    expect(n.edges).toBe(b.edges);
    expect(n.faceEdges).toBe(b.faceEdges);
    expect(n.faces).toBe(b.faces);
    expect(b.vertices).not.toBe(n.vertices); // the input is unchanged
  });
});
