import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { visibleFacesByAngle, visibleFacesByPlane, visibleFacesByProjection, backFaces, countRear } from '../../../src/view/backface.ts';

// The cube of 4.6, placed into [-1, 1] (section 7.2: centre (0.5 0.5 0.5), scale 2).
const cubeV = new Float64Array([0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 1, 0, 0, 1, 1].map((c) => 2 * c - 1));
const cubeF = new Uint32Array(
  [1, 3, 2, 3, 4, 2, 3, 5, 4, 5, 6, 4, 5, 7, 6, 7, 8, 6, 7, 1, 8, 1, 2, 8, 1, 5, 3, 1, 7, 5, 2, 4, 6, 2, 6, 8].map((i) => i - 1),
);

/** Step 2 of 4.10 written out again, independently of src/geometry. */
function planesOf(v: Float64Array, f: Uint32Array): Float64Array {
  const out = new Float64Array((f.length / 3) * 4);
  for (let k = 0; k < f.length / 3; k++) {
    const [a, b, c] = [f[3 * k] * 3, f[3 * k + 1] * 3, f[3 * k + 2] * 3];
    const e1 = [v[b] - v[a], v[b + 1] - v[a + 1], v[b + 2] - v[a + 2]];
    const e2 = [v[c] - v[a], v[c + 1] - v[a + 1], v[c + 2] - v[a + 2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    out.set([n[0], n[1], n[2], -(n[0] * v[a] + n[1] * v[a + 1] + n[2] * v[a + 2])], 4 * k);
  }
  return out;
}

/** T of 5.6 built from its definition (eye system: x right, y up, z along the gaze) for tests. */
function viewMatrix(eye: number[], gaze: number[]): { T: Float64Array; H: number } {
  const z = [gaze[0] - eye[0], gaze[1] - eye[1], gaze[2] - eye[2]];
  const H = Math.hypot(z[0], z[1], z[2]);
  const zn = z.map((c) => c / H);
  const up = [0, 0, 1];
  // left-handed eye system: x = z × up (points right), y = x × z... chosen so that x right, y up
  let x = [zn[1] * up[2] - zn[2] * up[1], zn[2] * up[0] - zn[0] * up[2], zn[0] * up[1] - zn[1] * up[0]];
  const xl = Math.hypot(x[0], x[1], x[2]);
  x = x.map((c) => c / xl);
  const y = [x[1] * zn[2] - x[2] * zn[1], x[2] * zn[0] - x[0] * zn[2], x[0] * zn[1] - x[1] * zn[0]];
  const T = new Float64Array(16);
  for (let i = 0; i < 3; i++) {
    T[4 * i] = x[i];
    T[4 * i + 1] = y[i];
    T[4 * i + 2] = zn[i];
  }
  T[12] = -(eye[0] * x[0] + eye[1] * x[1] + eye[2] * x[2]);
  T[13] = -(eye[0] * y[0] + eye[1] * y[1] + eye[2] * y[2]);
  T[14] = -(eye[0] * zn[0] + eye[1] * zn[1] + eye[2] * zn[2]);
  T[15] = 1;
  return { T, H };
}

describe('back faces (7.1, 4.9, 7.2/7.3)', () => {
  const planes = planesOf(cubeV, cubeF);

  it("from the assignment's eye O = (1, 1, 3) the normalised cube shows its top only: the sides x = 1, y = 1 are edge-on, rear by all three tests", () => {
    const eye = [1, 1, 3];
    const { T, H } = viewMatrix(eye, [0, 0, 0]);
    const c = backFaces(cubeV, cubeF, planes, eye, T, H, 'projection', new Uint8Array(12));
    expect(c).toEqual({ faces: 12, angle: 10, plane: 10, projection: 10, disagree: 0 });
  });

  it('from the +x axis only the two triangles of the face x = 1 are visible', () => {
    const eye = [5, 0, 0];
    const vis = visibleFacesByAngle(cubeV, cubeF, planes, eye);
    const visibleFaces = [...vis].flatMap((v, f) => (v ? [f] : []));
    // faces P3, P4 (V2 V3 V4, V4 V3 V5) lie in x = 1
    expect(visibleFaces).toEqual([2, 3]);
    expect(countRear(vis)).toBe(10);
  });

  it('from the eye (1.5, 1.2, 3) three sides of the cube (six triangles) are visible, by all three tests', () => {
    // (the assignment's O = (1, 1, 3) lies in the planes x = 1 and y = 1 of the normalised cube:
    // those faces are seen edge-on, where rounding may decide either way)
    const eye = [1.5, 1.2, 3];
    const { T, H } = viewMatrix(eye, [0, 0, 0]);
    const a = visibleFacesByAngle(cubeV, cubeF, planes, eye);
    const p = visibleFacesByPlane(planes, eye);
    const q = visibleFacesByProjection(cubeV, cubeF, T, H);
    expect([...a]).toEqual([...p]);
    expect([...a]).toEqual([...q]);
    expect(countRear(a)).toBe(6);
    // the top face z = 1 is visible (P11, P12), the bottom z = -1 is not (P9, P10)
    expect([a[8], a[9], a[10], a[11]]).toEqual([0, 0, 1, 1]);
  });

  it('the three tests agree for random eyes outside the cube', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: 2, max: 20, noNaN: true }),
        ),
        ([dx, dy, dz, r]) => {
          const l = Math.hypot(dx, dy, dz);
          if (l < 1e-3 || Math.hypot(dx, dy) / l < 1e-3) return true; // straight above: T has no defined α
          const eye = [(dx / l) * r, (dy / l) * r, (dz / l) * r];
          const { T, H } = viewMatrix(eye, [0, 0, 0]);
          const out = new Uint8Array(12);
          const c = backFaces(cubeV, cubeF, planes, eye, T, H, 'angle', out);
          expect(c.disagree).toBe(0);
          expect(c.angle).toBe(c.plane);
          expect(c.angle).toBe(c.projection);
          return true;
        },
      ),
    );
  });

  it('a triangle with a vertex behind the eye still gets an orientation', () => {
    // eye at the origin looking along +y... use the test matrix with eye (0,-1,0), gaze (0,0,0)
    const eye = [0, -1, 0.5];
    const { T, H } = viewMatrix(eye, [0, 0, 0]);
    const v = new Float64Array([-1, 1, -1, 1, 1, -1, 0, -3, 1]); // third vertex behind the eye
    for (const f of [new Uint32Array([0, 1, 2]), new Uint32Array([0, 2, 1])]) {
      const pl = planesOf(v, f);
      const q = visibleFacesByProjection(v, f, T, H);
      const a = visibleFacesByAngle(v, f, pl, eye);
      const p = visibleFacesByPlane(pl, eye);
      expect(q[0]).toBe(p[0]);
      expect(a[0]).toBe(p[0]);
    }
  });
});

describe('the three tests agree for every bundled body', () => {
  it('on random eyes around each normalised body', async () => {
    const { BODY_NAMES } = await import('../../../src/geometry/bodies.ts');
    const { loadBundledBody } = await import('../../../src/formats/obj-build.ts');
    const { normalizeBody } = await import('../../../src/geometry/body.ts');
    const { viewTransform } = await import('../../../src/view/transform.ts');
    let s = 12345;
    const rnd = () => ((s = (s * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff) * 2 - 1;
    for (const name of BODY_NAMES) {
      const body = normalizeBody(await loadBundledBody(name));
      const out = new Uint8Array(body.faceCount);
      let some = 0;
      for (let trial = 0; trial < 20; trial++) {
        const d = [rnd(), rnd(), rnd()];
        const l = Math.hypot(...d);
        const r = 2 + 6 * Math.abs(rnd());
        const eye = d.map((c) => (c / l) * r);
        const view = viewTransform(eye, [rnd() * 0.3, rnd() * 0.3, rnd() * 0.3]);
        if (!view.ok) continue;
        const c = backFaces(body.vertices, body.faces, body.planes, eye, view.T, view.H, 'angle', out);
        // a face seen exactly edge-on may go either way by rounding; none is on random eyes
        expect(c.disagree, `${name} from ${eye}`).toBe(0);
        expect(c.plane).toBe(c.angle);
        expect(c.projection).toBe(c.angle);
        if (c.angle > 0 && c.angle < body.faceCount) some++;
      }
      expect(some, name).toBeGreaterThan(15);
    }
  });
});
