// Orienting a body's faces consistently (src/geometry/orient.ts): across shared edges, then
// outward by the sign of the volume for a closed piece; open, disconnected, non-manifold and
// non-orientable meshes are handled and reported.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseObj } from '../../../src/formats/obj.ts';
import { createBody, type Mesh } from '../../../src/geometry/body.ts';
import { CUBE_OBJ, BODY_NAMES } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { orientFaces, orientBody } from '../../../src/geometry/orient.ts';

const meshOf = (text: string): Mesh => {
  const r = parseObj(text);
  if (!r.ok) throw new Error(r.error);
  return r.mesh;
};
const cube = meshOf(CUBE_OBJ);

/** The faces with those in `which` reversed (v0 v1 v2 → v0 v2 v1). */
function flip(faces: ArrayLike<number>, which: Iterable<number>): Uint32Array {
  const out = Uint32Array.from(faces);
  for (const f of which) {
    const t = out[3 * f + 1];
    out[3 * f + 1] = out[3 * f + 2];
    out[3 * f + 2] = t;
  }
  return out;
}
/** Each face as its cyclic order starting at its smallest index (so rotations compare equal). */
function canonical(faces: ArrayLike<number>): string[] {
  const out: string[] = [];
  for (let f = 0; f < faces.length; f += 3) {
    const t = [faces[f], faces[f + 1], faces[f + 2]];
    const k = t.indexOf(Math.min(...t));
    out.push([t[k], t[(k + 1) % 3], t[(k + 2) % 3]].join(' '));
  }
  return out;
}
/** The same triangles regardless of winding. */
const unordered = (faces: ArrayLike<number>) =>
  canonical(faces).map((s) =>
    s
      .split(' ')
      .map(Number)
      .sort((a, b) => a - b)
      .join(' '),
  );
/** Two cubes side by side: the second one's vertices are the first's + 8, moved 3 along x. */
function twoCubes(): Mesh {
  const v = new Float64Array(48);
  v.set(cube.vertices);
  for (let i = 0; i < 24; i += 3) {
    v[24 + i] = cube.vertices[i] + 3;
    v[25 + i] = cube.vertices[i + 1];
    v[26 + i] = cube.vertices[i + 2];
  }
  const f = new Uint32Array(72);
  f.set(cube.faces);
  for (let i = 0; i < 36; i++) f[36 + i] = cube.faces[i] + 8;
  return { vertices: v, faces: f };
}
/** A strip of n quads (2n triangles) in z = 0, open, all counter-clockwise seen from +z. */
function strip(n: number): Mesh {
  const v: number[] = [],
    f: number[] = [];
  for (let i = 0; i <= n; i++) v.push(i, 0, 0, i, 1, 0);
  for (let i = 0; i < n; i++) {
    const a = 2 * i,
      b = a + 1,
      c = a + 2,
      d = a + 3;
    f.push(a, c, d, a, d, b);
  }
  return { vertices: Float64Array.from(v), faces: Uint32Array.from(f) };
}
/** A Möbius strip of n quads: the last quad joins the first with a half twist. */
function mobius(n: number): Mesh {
  const v: number[] = [],
    f: number[] = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n,
      w = 0.3;
    for (const s of [-1, 1]) {
      const r = 1 + s * w * Math.cos(t / 2);
      v.push(r * Math.cos(t), r * Math.sin(t), s * w * Math.sin(t / 2));
    }
  }
  for (let i = 0; i < n; i++) {
    const a = 2 * i,
      b = a + 1;
    // after a full turn the two rails have swapped: the last quad joins (a, b) to (1, 0)
    const [c, d] = i === n - 1 ? [1, 0] : [a + 2, a + 3];
    f.push(a, c, d, a, d, b);
  }
  return { vertices: Float64Array.from(v), faces: Uint32Array.from(f) };
}

describe('orientFaces', () => {
  it("the assignment's cube, consistent and outward already, is left as it is", () => {
    const o = orientFaces(cube.vertices, cube.faces);
    expect(Array.from(o.faces)).toEqual(Array.from(cube.faces));
    expect(o).toMatchObject({ flipped: 0, components: 1, closedComponents: 1, nonOrientable: 0, nonManifoldEdges: 0, consistent: true });
  });

  it('a cube with three faces reversed: exactly those three are turned back', () => {
    const faces = flip(cube.faces, [0, 5, 9]);
    expect(createBody({ vertices: cube.vertices, faces }).consistent).toBe(false);
    const o = orientFaces(cube.vertices, faces);
    expect(o.flipped).toBe(3);
    expect(o.consistent).toBe(true);
    expect(Array.from(o.faces)).toEqual(Array.from(cube.faces));
  });

  it('a cube wound inward everywhere but one face comes back outward (sign of the volume), not to the majority', () => {
    const all = Array.from({ length: 12 }, (_, f) => f);
    const faces = flip(
      cube.faces,
      all.filter((f) => f !== 4),
    ); // 11 of 12 reversed
    const o = orientFaces(cube.vertices, faces);
    expect(o.flipped).toBe(11);
    expect(Array.from(o.faces)).toEqual(Array.from(cube.faces));
    const b = createBody({ vertices: cube.vertices, faces: o.faces });
    expect([b.consistent, b.flipped, b.volume > 0]).toEqual([true, false, true]);
  });

  it('two disconnected cubes, one inward with a face reversed, one with two faces reversed: both outward', () => {
    const m = twoCubes();
    const inward = Array.from({ length: 12 }, (_, f) => f).filter((f) => f !== 3);
    const faces = flip(m.faces, [...inward, 12 + 2, 12 + 7]);
    const o = orientFaces(m.vertices, faces);
    expect(o.components).toBe(2);
    expect(o.closedComponents).toBe(2);
    expect(o.flipped).toBe(13);
    expect(o.consistent).toBe(true);
    expect(Array.from(o.faces)).toEqual(Array.from(m.faces));
  });

  it('an open strip: consistent, and the winding most of its faces had in the file is kept', () => {
    const m = strip(4);
    const o1 = orientFaces(m.vertices, flip(m.faces, [1, 6]));
    expect([o1.flipped, o1.closedComponents, o1.consistent]).toEqual([2, 0, true]);
    expect(Array.from(o1.faces)).toEqual(Array.from(m.faces));
    const mostly = flip(m.faces, [0, 1, 2, 3, 4, 5]); // 6 of 8 reversed: the reversed winding wins
    const o2 = orientFaces(m.vertices, mostly);
    expect(o2.flipped).toBe(2);
    expect(Array.from(o2.faces)).toEqual(Array.from(flip(m.faces, [0, 1, 2, 3, 4, 5, 6, 7])));
  });

  it('a Möbius strip cannot be oriented: reported, and it returns', () => {
    const m = mobius(12);
    const o = orientFaces(m.vertices, m.faces);
    expect(o.nonOrientable).toBe(1);
    expect(o.consistent).toBe(false);
    expect(o.components).toBe(1);
    expect(unordered(o.faces)).toEqual(unordered(m.faces));
  });

  it('an edge of three faces is not crossed and is reported; the rest is still oriented', () => {
    // three fins on the edge (0, 1); fin 2 is also joined to a fourth triangle across (1, 4), reversed
    const vertices = Float64Array.from([0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1, 1.5, 0.5, 1]);
    const faces = Uint32Array.from([0, 1, 2, 1, 0, 3, 0, 1, 4, 1, 4, 5]);
    const o = orientFaces(vertices, faces);
    expect(o.nonManifoldEdges).toBe(1);
    expect(o.consistent).toBe(false);
    // the fourth triangle now runs (4, 1) against fin 2's (1, 4)
    const f3 = canonical(o.faces)[3],
      f2 = canonical(o.faces)[2];
    expect(f2).toBe(canonical(faces)[2]);
    expect(f3).toBe('1 5 4');
  });

  it('degenerate triangles (a repeated vertex) and an empty mesh do not break it', () => {
    const vertices = Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const o = orientFaces(vertices, Uint32Array.from([0, 1, 2, 0, 0, 1, 2, 1, 2]));
    expect(o.faces.length).toBe(9);
    expect(Number.isFinite(o.flipped)).toBe(true);
    const e = orientFaces(new Float64Array(0), new Uint32Array(0));
    expect(e).toMatchObject({ flipped: 0, components: 0, consistent: true });
  });

  it('random flips of every bundled closed body come back consistent and outward (fast-check)', async () => {
    const bodies = await Promise.all(BODY_NAMES.filter((n) => n !== 'bunny').map((n) => loadBundledBody(n)));
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: bodies.length - 1 }),
        fc.array(fc.nat(), { maxLength: 200 }),
        fc.array(fc.integer({ min: 0, max: 2 }), { maxLength: 200 }),
        (bi, picks, rotations) => {
          const b = bodies[bi];
          const m = b.faceCount;
          const which = new Set(picks.map((k) => k % m));
          const faces = flip(b.faces, which);
          // rotate the vertex order of some faces: the same winding, another first vertex
          rotations.forEach((r, i) => {
            const f = i % m,
              t = [faces[3 * f], faces[3 * f + 1], faces[3 * f + 2]];
            for (let k = 0; k < 3; k++) faces[3 * f + k] = t[(k + r) % 3];
          });
          const o = orientFaces(b.vertices, faces);
          expect(o.flipped).toBe(which.size);
          expect(o.consistent).toBe(true);
          expect(o.closedComponents).toBe(o.components);
          expect(canonical(o.faces)).toEqual(canonical(b.faces));
          const ob = createBody({ vertices: b.vertices, faces: o.faces });
          expect([ob.consistent, ob.flipped, ob.volume > 0]).toEqual([true, false, true]);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('random open patches with random faces flipped come back consistent (fast-check)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 12 }), fc.array(fc.nat(), { maxLength: 30 }), (n, picks) => {
        const m = strip(n);
        const which = new Set(picks.map((k) => k % (2 * n)));
        const o = orientFaces(m.vertices, flip(m.faces, which));
        expect(o.consistent).toBe(true);
        expect(o.components).toBe(1);
        expect(o.flipped).toBe(Math.min(which.size, 2 * n - which.size));
        expect(createBody({ vertices: m.vertices, faces: o.faces }).consistent).toBe(true);
      }),
    );
  });
});

describe('orientBody', () => {
  it('a body not consistently wound becomes a consistent, outward body; the input is unchanged', () => {
    const faces = flip(cube.faces, [1, 2, 8]);
    const raw = createBody({ vertices: cube.vertices, faces }, 'temple');
    const before = Array.from(raw.faces);
    const { body, orientation } = orientBody(raw);
    expect(orientation.flipped).toBe(3);
    expect([body.consistent, body.closed, body.convex, body.name]).toEqual([true, true, true, 'temple']);
    expect(Array.from(raw.faces)).toEqual(before);
  });
});
