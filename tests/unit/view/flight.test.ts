// The camera flight of lab 6: rear faces removed from a moving eye, and the default path.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { BezierCurve, tValues } from '../../../src/geometry/bezier.ts';
import { BODY_NAMES } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody, type Body } from '../../../src/geometry/body.ts';
import { pointInBody } from '../../../src/geometry/inside.ts';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { makeViewport } from '../../../src/view/viewport.ts';
import { drawWireframe } from '../../../src/view/wireframe.ts';
import { flightCamera, renderFlight, visibleFaces, type Camera } from '../../../src/view/flight.ts';
import { DEFAULT_POINTS, parsePoints, formatPoints } from '../../../src/labs/bezier/params.ts';

const cube = async () => normalizeBody(await loadBundledBody('cube'));
const COLORS = { background: rgba(0, 0, 0), body: rgba(255, 255, 255), path: rgba(0, 0, 255) };
const newCam = (): Camera => ({ eye: new Float64Array(3), gaze: new Float64Array(3) });

/** The faces whose plane has the eye on its outer side: A x + B y + C z + D > 0 (outward normals). */
function outerSide(body: Body, eye: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let f = 0; f < body.faceCount; f++) {
    const [A, B, C, D] = body.planes.subarray(f * 4, f * 4 + 4);
    if (A * eye[0] + B * eye[1] + C * eye[2] + D > 0) out.push(f);
  }
  return out;
}
const ones = (m: Uint8Array) => Array.from(m).flatMap((v, f) => (v ? [f] : []));

describe('rear faces from a moving eye (6.3 step 5, formula 7.1)', () => {
  it('for the cube on the default path, exactly the faces with the eye on their outer side are drawn, at every t', async () => {
    const body = await cube();
    expect(body.faceCount).toBe(12);
    const curve = new BezierCurve(DEFAULT_POINTS);
    const cam = newCam();
    const fb = new Framebuffer(160, 160),
      ref = new Framebuffer(160, 160);
    const seen = new Set<string>();
    for (const t of tValues(0.01)) {
      flightCamera(curve, t, 'bernstein', 'eye', [0, 0, 0], cam);
      const want = outerSide(body, cam.eye);
      expect(ones(visibleFaces(body, cam.eye)), `t = ${t}`).toEqual(want);
      seen.add(want.join(','));
      // What renderFlight draws equals the wireframe of just those faces.
      const r = renderFlight(fb, body, cam, 2.6, COLORS, null);
      expect(r.ok && r.visible).toBe(want.length);
      const v = viewTransform(cam.eye, cam.gaze);
      if (!v.ok) throw new Error(v.error);
      ref.clear(COLORS.background);
      const keep = new Set(want);
      drawWireframe(ref, body, v.T, v.H, makeViewport(160, 160, 2.6), COLORS.body, (f) => keep.has(f));
      expect(
        Array.from(fb.color).every((c, i) => c === ref.color[i]),
        `t = ${t}`,
      ).toBe(true);
    }
    // The flight really changes the set: it sees the cube from above, the sides and below.
    expect(seen.size).toBeGreaterThan(4);
  });

  it('on random paths around the cube, and for the gaze moving while the eye stays', async () => {
    const body = await cube();
    const far = fc.double({ min: 1.2, max: 10, noNaN: true });
    const sign = fc.constantFrom(-1, 1);
    const pt = fc.tuple(far, far, far, sign, sign, sign).map(([a, b, c, s1, s2, s3]) => [a * s1, b * s2, c * s3]);
    fc.assert(
      fc.property(fc.array(pt, { minLength: 2, maxLength: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), (pts, t) => {
        const cam = flightCamera(new BezierCurve(pts), t, 'casteljau', 'eye', [0, 0, 0], newCam());
        if (pointInBody(body, cam.eye).verdict !== 'outside') return; // a convex hull may cross the cube
        expect(ones(visibleFaces(body, cam.eye))).toEqual(outerSide(body, cam.eye));
      }),
    );
    const cam = flightCamera(new BezierCurve(DEFAULT_POINTS), 0.3, 'weights', 'gaze', [7, -7, 5], newCam());
    expect(Array.from(cam.eye)).toEqual([7, -7, 5]);
    expect(ones(visibleFaces(body, cam.eye))).toEqual(outerSide(body, [7, -7, 5]));
  });

  it('an eye on the gaze is a message, not NaN', async () => {
    const body = await cube();
    const cam = flightCamera(
      new BezierCurve([
        [0, 0, 0],
        [0, 0, 0],
      ]),
      0.5,
      'bernstein',
      'eye',
      [0, 0, 0],
      newCam(),
    );
    const r = renderFlight(new Framebuffer(20, 20), body, cam, 2.6, COLORS, null);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/same point/);
  });
});

describe('the default path', () => {
  it('circles every bundled body and never passes through it', async () => {
    const curve = new BezierCurve(DEFAULT_POINTS);
    const p = [0, 0, 0];
    let turn = 0,
      prev: number | null = null;
    const ts = tValues(0.002);
    for (const name of BODY_NAMES) {
      const body = normalizeBody(await loadBundledBody(name));
      for (const t of ts) {
        curve.point(t, 'bernstein', p);
        expect(pointInBody(body, p).verdict, `${name} at t = ${t}`).toBe('outside');
        // at least 1.5 away from the box [−1, 1]³ the normalised body fits in
        const d = Math.hypot(...p.map((c) => Math.max(0, Math.abs(c) - 1)));
        expect(d).toBeGreaterThan(1.5);
      }
    }
    for (const t of ts) {
      curve.point(t, 'bernstein', p);
      const a = Math.atan2(p[1], p[0]);
      if (prev !== null) turn += Math.atan2(Math.sin(a - prev), Math.cos(a - prev));
      prev = a;
    }
    expect(Math.abs(turn / (2 * Math.PI))).toBeCloseTo(1, 6); // once around the z axis
    expect(DEFAULT_POINTS[0]).toEqual(DEFAULT_POINTS[DEFAULT_POINTS.length - 1]); // closed: loops without a jump
  });

  it('round-trips through the URL text, which also takes 2D points and refuses garbage', () => {
    expect(parsePoints(formatPoints(DEFAULT_POINTS))).toEqual(DEFAULT_POINTS);
    expect(parsePoints('1,2;3,4,5')).toEqual([
      [1, 2, 0],
      [3, 4, 5],
    ]);
    for (const bad of ['', '1,2,3', '1,2,x;3,4,5', '1;2', '1,2,3,4;5,6,7', 'NaN,1,2;3,4,5']) expect(parsePoints(bad)).toBeNull();
  });
});
