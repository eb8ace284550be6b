import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import {
  clipSegmentNear,
  clipPolygonNear,
  projectPoint,
  transformVertices,
  projectScenePoints,
  toEyeAt,
} from '../../../src/view/project.ts';
import { makeViewport, toPixel, fromPixel, pixelX, pixelY } from '../../../src/view/viewport.ts';
import { expectClose } from '../../test-utils.ts';

describe('projection and near-plane clipping', () => {
  it('formula 5.9, and null at or behind the eye', () => {
    expectClose(projectPoint([1, -2, 4], 2)!, [0.5, -1]);
    expect(projectPoint([1, 1, 0], 2)).toBeNull();
    expect(projectPoint([1, 1, -3], 2)).toBeNull();
  });
  it('a point exactly at the eye is null for every eye: its depth is computed from P − O, not from a rounded [x y z 1] T', () => {
    const v = viewTransform([3, -2, 1.5], [0, 0, 0]); // [x y z 1] T leaves z_o = 4e-16 here
    if (!v.ok) throw new Error(v.error);
    const [atEye, gaze] = projectScenePoints(
      [
        [3, -2, 1.5],
        [0, 0, 0],
      ],
      v.T,
      v.H,
      [3, -2, 1.5],
    );
    expect(atEye).toBeNull();
    expectClose(gaze!, [0, 0]);
    const c = fc.double({ min: -1e6, max: 1e6, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, c, c, (ex, ey, ez, gx, gy, gz) => {
        const w = viewTransform([ex, ey, ez], [gx, gy, gz]);
        fc.pre(w.ok);
        if (!w.ok) return;
        expect(projectScenePoints([[ex, ey, ez]], w.T, w.H, [ex, ey, ez])).toEqual([null]);
        const e = [1, 1, 1];
        toEyeAt(e, w.T, [ex, ey, ez], ex, ey, ez);
        expect(e).toEqual([0, 0, 0]);
      }),
      { numRuns: 3000 },
    );
  });
  it('clipSegmentNear keeps the front part and cuts at z = near', () => {
    const out = new Float64Array(6);
    expect(clipSegmentNear(0, 0, -1, 2, 4, 3, 1, out)).toBe(true);
    expectClose(out, [1, 2, 1, 2, 4, 3]);
    expect(clipSegmentNear(0, 0, -1, 2, 4, 0.5, 1, out)).toBe(false);
    expect(clipSegmentNear(1, 1, 2, 2, 2, 3, 1, out)).toBe(true);
    expectClose(out, [1, 1, 2, 2, 2, 3]);
  });
  it('clipPolygonNear: a triangle half behind the eye becomes a quadrilateral in front of it', () => {
    const out = new Float64Array(12);
    const n = clipPolygonNear([0, 0, 2, 1, 0, -2, 0, 1, -2], 3, 1, out);
    expect(n).toBe(3); // one vertex in front: a smaller triangle
    expectClose(out.slice(0, 9), [0, 0, 2, 0.25, 0, 1, 0, 0.25, 1]);
    const m = clipPolygonNear([0, 0, -2, 1, 0, 2, 0, 1, 2], 3, 1, out);
    expect(m).toBe(4);
    for (let i = 0; i < m; i++) expect(out[i * 3 + 2]).toBeGreaterThanOrEqual(1);
    expect(clipPolygonNear([0, 0, -2, 1, 0, -2, 0, 1, 0.5], 3, 1, out)).toBe(0);
  });
  it('transformVertices applies [x y z 1] T', () => {
    const T = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1]);
    expectClose(transformVertices([1, 2, 3, 4, 5, 6], T), [11, 22, 33, 14, 25, 36]);
  });
});

describe('viewport', () => {
  it('the plane origin is the centre of the framebuffer, y up, square pixels', () => {
    const vp = makeViewport(640, 480, 2);
    expectClose(toPixel(vp, 0, 0), [319.5, 239.5]);
    expect(vp.scale).toBe(120); // 240 pixels for 2 units
    expectClose(toPixel(vp, 2, 2), [319.5 + 240, 239.5 + 240]);
    expectClose([pixelX(vp, -1), pixelY(vp, -1)], [199.5, 119.5]);
    expectClose(fromPixel(vp, ...(toPixel(vp, 0.3, -1.7) as [number, number])), [0.3, -1.7]);
    expectClose([vp.halfX, vp.halfY], [320 / 120, 2]);
  });
});

import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { drawWireframe } from '../../../src/view/wireframe.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { viewTransform } from '../../../src/view/transform.ts';

describe('drawWireframe', () => {
  it("draws the cube's 18 edges; faceVisible selects the edges of visible faces", async () => {
    const cube = await loadBundledBody('cube');
    const v = viewTransform([3, 2, 4], [0.5, 0.5, 0.5]);
    if (!v.ok) throw new Error(v.error);
    const vp = makeViewport(200, 200, 1);
    const all = new Framebuffer(200, 200),
      some = new Framebuffer(200, 200),
      none = new Framebuffer(200, 200);
    drawWireframe(all, cube, v.T, v.H, vp, 0xffffffff);
    drawWireframe(some, cube, v.T, v.H, vp, 0xffffffff, (f) => f < 2); // the two triangles of y = 0
    drawWireframe(none, cube, v.T, v.H, vp, 0xffffffff, () => false);
    expect(none.countNot(0)).toBe(0);
    expect(some.countNot(0)).toBeGreaterThan(0);
    expect(some.countNot(0)).toBeLessThan(all.countNot(0));
    for (const [x, y] of some.pixelsOf(0xffffffff)) expect(all.getPixel(x, y)).toBe(0xffffffff);
    // the gaze (the cube's centre) projects to the framebuffer's centre: the drawing surrounds it
    const px = all.pixelsOf(0xffffffff);
    expect(Math.min(...px.map((p) => p[0]))).toBeLessThan(99.5);
    expect(Math.max(...px.map((p) => p[0]))).toBeGreaterThan(99.5);
  });
  it('the eye inside the body: edges behind it are clipped, nothing hangs or turns NaN', async () => {
    const cube = await loadBundledBody('cube');
    const v = viewTransform([0.5, 0.5, 0.5], [0.5, 0.5, 2]);
    if (!v.ok) throw new Error(v.error);
    const fb = new Framebuffer(100, 100);
    drawWireframe(fb, cube, v.T, v.H, makeViewport(100, 100, 1), 0xffffffff);
    expect(fb.countNot(0)).toBeGreaterThan(0); // the far face's edges, seen from inside
  });
});

import { mat4, vec4 } from 'gl-matrix';
import { glFrustum, ndcX, ndcY } from '../../../src/view/viewport.ts';
import { nearPlane, toEye } from '../../../src/view/project.ts';

describe('the viewport matches gl-matrix perspective + the GL viewport transform', () => {
  it('formula 5.9 then toPixel = lookAt, perspective(glFrustum), NDC → window − 0.5', () => {
    const O = [2, -3, 1.5],
      G = [0.2, 0.1, -0.3];
    const v = viewTransform(O, G);
    if (!v.ok) throw new Error(v.error);
    for (const [w, hgt, half] of [
      [400, 340, 1.5],
      [640, 480, 0.7],
      [300, 500, 2],
    ]) {
      const vp = makeViewport(w, hgt, half);
      const { fovy, aspect } = glFrustum(vp, v.H);
      const view = mat4.lookAt(mat4.create(), O as [number, number, number], G as [number, number, number], [0, 0, 1]);
      const proj = mat4.perspective(mat4.create(), fovy, aspect, nearPlane(v.H), 100);
      for (const p of [
        [0, 0, 0],
        [1, 0.5, -0.2],
        [-0.7, 0.9, 0.4],
      ]) {
        const e = [0, 0, 0];
        toEye(e, v.T, p[0], p[1], p[2]);
        const pp = projectPoint(e, v.H)!;
        const ours = toPixel(vp, pp[0], pp[1]);
        const c = vec4.transformMat4(vec4.create(), vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], view), proj);
        const nx = c[0] / c[3],
          ny = c[1] / c[3];
        expectClose([ndcX(vp, pp[0]), ndcY(vp, pp[1])], [nx, ny], 1e-5);
        expectClose(Array.from(ours), [((nx + 1) / 2) * w - 0.5, ((ny + 1) / 2) * hgt - 0.5], 1e-4);
      }
    }
  });
});

import { orbitEye, MAX_ELEVATION } from '../../../src/view/orbit.ts';

describe('orbitEye', () => {
  it('turns about the gaze keeping the distance; the wheel scales it; elevation stops short of the pole', () => {
    const G = [0.5, -1, 2];
    const O = [3, 1, 4];
    const r = Math.hypot(O[0] - G[0], O[1] - G[1], O[2] - G[2]);
    const a = orbitEye(O, G, 0.7, -0.2);
    expect(Math.hypot(a[0] - G[0], a[1] - G[1], a[2] - G[2])).toBeCloseTo(r, 7);
    expect(a).not.toEqual(O);
    const back = orbitEye(a, G, -0.7, 0.2);
    expectClose(back, O, 1e-8);
    const far = orbitEye(O, G, 0, 0, 2);
    expect(Math.hypot(far[0] - G[0], far[1] - G[1], far[2] - G[2])).toBeCloseTo(2 * r, 7);
    const top = orbitEye(O, G, 0, 10);
    expect(Math.asin((top[2] - G[2]) / r)).toBeCloseTo(MAX_ELEVATION, 6);
    expect(viewTransform(top, G).ok).toBe(true);
  });
  it('the wheel never takes the eye beyond ±1e6 (what links and fields accept), however often it is turned', () => {
    for (const G of [
      [0, 0, 0],
      [9e5, -9e5, 0],
    ]) {
      let O = [G[0] + 1, G[1] + 1, G[2] + 3];
      for (let i = 0; i < 5000; i++) O = orbitEye(O, G, 0.01, 0, 1.2);
      for (const c of O) {
        expect(Number.isFinite(c)).toBe(true);
        expect(Math.abs(c)).toBeLessThanOrEqual(1e6);
      }
      expect(viewTransform(O, G).ok).toBe(true);
      const nearer = orbitEye(O, G, 0, 0, 0.5); // and it comes back
      expect(Math.hypot(nearer[0] - G[0], nearer[1] - G[1], nearer[2] - G[2])).toBeLessThan(
        Math.hypot(O[0] - G[0], O[1] - G[1], O[2] - G[2]),
      );
    }
  });
});
