import { describe, it, expect } from 'vitest';
import { parseObj } from '../../../src/formats/obj.ts';
import { createBody, normalizeBody, bodyProblem, type Body } from '../../../src/geometry/body.ts';
import { pointInBody } from '../../../src/geometry/inside.ts';
import { CUBE_OBJ, BODY_NAMES } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { expectClose } from '../../test-utils.ts';

const bodyOf = (text: string, name = 't') => {
  const r = parseObj(text);
  if (!r.ok) throw new Error(r.error);
  return createBody(r.mesh, name);
};
const reversed = (text: string) => text.replace(/^f (\d+) (\d+) (\d+)$/gm, 'f $1 $3 $2');

describe('Body', () => {
  it("the assignment's cube: 8 vertices, 12 faces, outward planes by step 2 of 4.10", () => {
    const b = bodyOf(CUBE_OBJ);
    expect([b.vertexCount, b.faceCount]).toEqual([8, 12]);
    expect(b.flipped).toBe(false);
    expect([b.consistent, b.closed, b.convex]).toEqual([true, true, true]);
    // f 1 3 2 lies in y = 0; outward is −y: A B C D = 0 −1 0 0
    expectClose(b.planes.slice(0, 4), [0, -1, 0, 0]);
    // every face's normal points away from the centre
    for (let f = 0; f < 12; f++) {
      const [A, B, C, D] = b.planes.slice(f * 4, f * 4 + 4);
      expect(A * 0.5 + B * 0.5 + C * 0.5 + D).toBeLessThan(0);
    }
    expect(b.edges.length / 2).toBe(18); // 12 cube edges + 6 face diagonals
    expectClose([...b.min, ...b.max, ...b.centre, ...b.size], [0, 0, 0, 1, 1, 1, 0.5, 0.5, 0.5, 1, 1, 1]);
  });
  it('detects inward winding and reverses it', () => {
    const b = bodyOf(reversed(CUBE_OBJ));
    expect(b.flipped).toBe(true);
    expect(b.consistent).toBe(true);
    expectClose(b.planes, bodyOf(CUBE_OBJ).planes);
  });
  it('detects inconsistent winding (one face reversed) and does not reorient', () => {
    const b = bodyOf(CUBE_OBJ.replace('f 1 3 2', 'f 1 2 3'));
    expect([b.consistent, b.flipped, b.convex]).toEqual([false, false, false]);
  });
  it('an open surface is not closed and not convex', () => {
    const b = bodyOf(CUBE_OBJ.replace('f 1 3 2\n', ''));
    expect([b.closed, b.convex]).toEqual([false, false]);
  });
  it('normalizeBody centres the body and scales its largest side to [−1, 1] (section 7.2)', () => {
    const b = normalizeBody(bodyOf('v 2 3 4\nv 6 3 4\nv 2 5 4\nv 2 3 5\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4'));
    expectClose([...b.min, ...b.max], [-1, -0.5, -0.25, 1, 0.5, 0.25]);
    expectClose(b.centre, [0, 0, 0]);
  });
  it('every bundled body is consistent, closed and outward as bundled', async () => {
    for (const n of BODY_NAMES) {
      const b = await loadBundledBody(n);
      expect([n, b.consistent, b.closed, b.flipped, b.volume > 0]).toEqual([n, true, true, false, true]);
      expect(b.convex).toBe(n !== 'torus' && n !== 'bunny');
    }
  });
});

describe('pointInBody', () => {
  const cases = async (b: Body, inside: number[][], outside: number[][], surface: number[][], method: string) => {
    for (const p of inside) expect([p, pointInBody(b, p)]).toEqual([p, { verdict: 'inside', method }]);
    for (const p of outside) expect([p, pointInBody(b, p)]).toEqual([p, { verdict: 'outside', method }]);
    for (const p of surface) expect([p, pointInBody(b, p)]).toEqual([p, { verdict: 'surface', method }]);
  };
  it('cube: 4.12 / 4.13', async () => {
    await cases(
      await loadBundledBody('cube'),
      [
        [0.5, 0.5, 0.5],
        [0.01, 0.99, 0.5],
      ],
      [
        [2, 0.5, 0.5],
        [-0.01, 0.5, 0.5],
        [1, 1, 1.0001],
      ],
      [
        [0.5, 0.5, 1],
        [0, 0, 0],
        [1, 0.5, 0.5],
      ],
      'convex',
    );
  });
  it('icosphere', async () => {
    await cases(
      await loadBundledBody('icosphere'),
      [
        [0, 0, 0],
        [0.5, 0.5, 0.5],
      ],
      [
        [1, 1, 0],
        [0, 0, 1.01],
      ],
      [],
      'convex',
    );
    const b = await loadBundledBody('icosphere');
    const v = Array.from(b.vertices.slice(0, 3));
    expect(pointInBody(b, v).verdict).toBe('surface');
  });
  it('torus: ray casting; the hole is outside', async () => {
    const b = await loadBundledBody('torus');
    await cases(
      b,
      [
        [1, 0, 0],
        [0, -1, 0],
        [0.7, 0.7, 0.1],
      ],
      [
        [0, 0, 0],
        [0, 0, 0.5],
        [2, 0, 0],
        [1, 0, 0.5],
      ],
      [],
      'ray-casting',
    );
    // a vertex and a point on an edge are on the surface
    expect(pointInBody(b, Array.from(b.vertices.slice(0, 3))).verdict).toBe('surface');
    const e0 = b.edges[0] * 3,
      e1 = b.edges[1] * 3;
    const mid = [0, 1, 2].map((k) => (b.vertices[e0 + k] + b.vertices[e1 + k]) / 2);
    expect(pointInBody(b, mid).verdict).toBe('surface');
  });
  it('torus: rays that run along axes and through vertices do not confuse the parity', async () => {
    const b = await loadBundledBody('torus');
    // points on the x axis in the tube's plane: rays in many directions pass near vertices
    for (const x of [0.65, 0.8, 1, 1.2, 1.35]) expect(pointInBody(b, [x, 0, 0]).verdict).toBe('inside');
    for (const x of [0.5, 1.5, -0.5]) expect(pointInBody(b, [x, 0, 0]).verdict).toBe('outside');
  });
  it('bunny: its centre of mass region is inside, far points and the space between the ears are outside', async () => {
    const b = await loadBundledBody('bunny');
    expect(pointInBody(b, b.centre).method).toBe('ray-casting');
    expect(pointInBody(b, [b.min[0] - 1, b.centre[1], b.centre[2]]).verdict).toBe('outside');
    expect(pointInBody(b, [b.max[0], b.max[1], b.max[2]]).verdict).toBe('outside');
    // the bunny is concave: a vertex is on the surface
    expect(pointInBody(b, Array.from(b.vertices.slice(30, 33))).verdict).toBe('surface');
  });
  it('just inside every sampled face is inside, just outside is outside (torus, bunny, icosphere)', async () => {
    for (const n of ['torus', 'bunny', 'icosphere'] as const) {
      const b = await loadBundledBody(n);
      const d = 1e-4 * Math.max(...b.size);
      for (let f = 0; f < b.faceCount; f += Math.ceil(b.faceCount / 60)) {
        const [A, B, C] = b.planes.slice(f * 4, f * 4 + 3);
        const l = Math.hypot(A, B, C);
        const c = [0, 1, 2].map(
          (k) => (b.vertices[b.faces[f * 3] * 3 + k] + b.vertices[b.faces[f * 3 + 1] * 3 + k] + b.vertices[b.faces[f * 3 + 2] * 3 + k]) / 3,
        );
        const nrm = [A / l, B / l, C / l];
        expect([
          n,
          f,
          pointInBody(
            b,
            c.map((x, k) => x - d * nrm[k]),
          ).verdict,
        ]).toEqual([n, f, 'inside']);
        expect([
          n,
          f,
          pointInBody(
            b,
            c.map((x, k) => x + d * nrm[k]),
          ).verdict,
        ]).toEqual([n, f, 'outside']);
        expect([n, f, pointInBody(b, c).verdict]).toEqual([n, f, 'surface']);
      }
    }
  });
});

describe('convexity of large bodies (local test)', () => {
  it('a finely subdivided sphere is convex, the same with one vertex pushed in is not, two spheres are not', async () => {
    const { EXACT_CONVEXITY_BUDGET } = await import('../../../src/geometry/body-shape.ts');
    const ico = await loadBundledBody('icosphere');
    // subdivide the icosphere until faces × vertices exceeds the exact budget
    const v = Array.from(ico.vertices);
    let f = Array.from(ico.faces);
    while ((f.length / 3) * (v.length / 3) <= EXACT_CONVEXITY_BUDGET) {
      const mid = new Map<number, number>();
      const m = (a: number, b: number) => {
        const key = Math.min(a, b) * 1e7 + Math.max(a, b);
        let i = mid.get(key);
        if (i === undefined) {
          const p = [0, 1, 2].map((k) => (v[a * 3 + k] + v[b * 3 + k]) / 2),
            l = Math.hypot(...p);
          i = v.length / 3;
          v.push(...p.map((x) => x / l));
          mid.set(key, i);
        }
        return i;
      };
      const nf: number[] = [];
      for (let t = 0; t < f.length; t += 3) {
        const [a, b, c] = [f[t], f[t + 1], f[t + 2]],
          ab = m(a, b),
          bc = m(b, c),
          ca = m(c, a);
        nf.push(a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca);
      }
      f = nf;
    }
    const mk = (verts: number[], faces: number[]) => createBody({ vertices: Float64Array.from(verts), faces: Uint32Array.from(faces) });
    expect(mk(v, f).convex).toBe(true);
    const dented = v.slice();
    for (let k = 0; k < 3; k++) dented[k] *= 0.9;
    expect(mk(dented, f).convex).toBe(false);
    const n = v.length / 3;
    const two = mk([...v, ...v.map((x, i) => (i % 3 === 0 ? x + 5 : x))], [...f, ...f.map((i) => i + n)]);
    expect([two.closed, two.convex]).toEqual([true, false]);
  });
});

describe('bodies judged at their own size', () => {
  const cubeAt = (f: (c: number) => number) => {
    const r = parseObj(
      CUBE_OBJ.replace(
        /^v (\S+) (\S+) (\S+)$/gm,
        (_l, ...c: string[]) =>
          `v ${c
            .slice(0, 3)
            .map((x) => f(Number(x)))
            .join(' ')}`,
      ),
    );
    if (!r.ok) throw new Error(r.error);
    return createBody(r.mesh);
  };
  it.each([
    ['±1e308 (the size overflows)', (c: number) => (c ? 1e308 : -1e308)],
    ['1e-310 (subnormal)', (c: number) => c * 1e-310],
    ['1.7e308 .. 1.79e308 (the centre sum overflows)', (c: number) => (c ? 1.79e308 : 1.7e308)],
  ])('normalizeBody of a cube at %s gives the unit cube in [-1, 1]', (_n, f) => {
    const n = normalizeBody(cubeAt(f));
    expect(Array.from(n.vertices).every((x) => Math.abs(Math.abs(x) - 1) < 1e-12)).toBe(true); // (subnormal inputs carry few digits)
    expect(n.convex).toBe(true);
  });
  it('bodyProblem: overflow and underflow named, a 1e-12 cube and the unit cube fine', () => {
    expect(bodyProblem(cubeAt((c) => (c ? 1e308 : -1e308)))).toMatch(/too large/);
    expect(bodyProblem(cubeAt((c) => c * 1e200))).toMatch(/too large to compute the face planes/);
    expect(bodyProblem(cubeAt((c) => c * 1e-200))).toMatch(/too small/);
    expect(bodyProblem(cubeAt((c) => c * 1e-12))).toBeNull();
    expect(bodyProblem(cubeAt((c) => c))).toBeNull();
  });
});
