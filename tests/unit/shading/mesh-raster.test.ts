// The mesh rasterizer (src/raster/triangle.ts) draws a run of a mesh's faces in one
// call: each face exactly as the triangle rasterizer draws it alone, faces not marked visible or
// wholly outside one clip plane passed over, the first face across a clip plane handed back to
// the caller, and the program's face step called once, before the face's first fragment, only
// for faces that paint a pixel.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import {
  createMeshRasterizer,
  createTriangleRasterizer,
  fullState,
  SUBPIXEL,
  type FragmentProgram,
  type MeshFaces,
  type WindowVertices,
} from '../../../src/raster/triangle.ts';
import { OUT_OF_RANGE } from '../../../src/shading/clip.ts';

/** A program that paints face f in colour f + 1 and records the order of its calls. */
function recorder(): FragmentProgram & { log: string[] } {
  const log: string[] = [];
  return {
    varyings: 0,
    log,
    face(f: number) {
      log.push(`face ${f}`);
    },
    fragment(_v: Float64Array, f: number) {
      if (log[log.length - 1] !== `pixel ${f}`) log.push(`pixel ${f}`);
      return f + 1;
    },
  };
}

/** n window vertices (in pixels) snapped as the mesh rasterizer wants them, depth 1 + i / n. */
function windowVertices(xy: number[]): WindowVertices {
  const n = xy.length / 2;
  const w: WindowVertices = { X: new Float64Array(n), Y: new Float64Array(n), iz: new Float64Array(n) };
  for (let i = 0; i < n; i++) {
    w.X[i] = Math.round(xy[2 * i] * SUBPIXEL);
    w.Y[i] = Math.round(xy[2 * i + 1] * SUBPIXEL);
    w.iz[i] = 1 / (1 + i / n);
  }
  return w;
}

describe('the mesh rasterizer', () => {
  it('paints each face as the triangle rasterizer does, and calls the face step once, before its first pixel, only for faces that paint', () => {
    let runsThatPaint = 0;
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -200, max: 2600 }), { minLength: 24, maxLength: 24 }), (hundredths) => {
        const xy = hundredths.map((h) => h / 100);
        const w = windowVertices(xy);
        const faces = Uint32Array.of(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 4, 8, 1, 6, 11);
        const m: MeshFaces = { faces, visible: Uint8Array.of(1, 1, 0, 1, 1, 1), codes: new Uint8Array(12), stop: -1 };
        const a = new Framebuffer(24, 24, { depth: true }).clearDepth(),
          b = new Framebuffer(24, 24, { depth: true }).clearDepth();
        const p = recorder();
        const painted = createMeshRasterizer()(a, w, m, 0, 6, new Float64Array(0), p, fullState(a), true, 0);
        expect(m.stop).toBe(6);
        const one = createTriangleRasterizer(),
          q = recorder();
        let alone = 0;
        for (let f = 0; f < 6; f++) {
          if (!m.visible[f]) continue;
          const tri: number[] = [];
          for (let k = 0; k < 3; k++) {
            const v = faces[3 * f + k];
            tri.push(w.X[v] / SUBPIXEL, w.Y[v] / SUBPIXEL, 1 / w.iz[v]);
          }
          alone += one(b, tri, q, f, fullState(b));
        }
        expect(painted).toBe(alone);
        expect(Array.from(a.color)).toEqual(Array.from(b.color));
        expect(Array.from(a.depth!)).toEqual(Array.from(b.depth!));
        // "face f" exactly once, right before the first "pixel f", and never for a face with no pixel
        expect(p.log).toEqual(q.log.flatMap((s) => [s.replace('pixel', 'face'), s]));
        if (painted > 0) runsThatPaint++;
        expect(p.log).not.toContain('face 2'); // not visible
      }),
      { numRuns: 60 },
    );
    expect(runsThatPaint).toBeGreaterThan(30);
  });

  it('passes over a face wholly outside one clip plane and stops at one across a plane, for the caller to clip', () => {
    const w = windowVertices([2, 2, 10, 2, 2, 10, 12, 12, 20, 12, 12, 20, 3, 3, 9, 3, 3, 9]);
    const codes = new Uint8Array(9);
    codes[3] = codes[4] = codes[5] = 1; // face 1: all three outside plane 0
    codes[7] = OUT_OF_RANGE; // face 2: one vertex beyond the guard band
    const m: MeshFaces = { faces: Uint32Array.of(0, 1, 2, 3, 4, 5, 6, 7, 8), visible: Uint8Array.of(1, 1, 1), codes, stop: -1 };
    const fb = new Framebuffer(24, 24, { depth: true }).clearDepth();
    const p = recorder();
    const raster = createMeshRasterizer();
    const painted = raster(fb, w, m, 0, 3, new Float64Array(0), p, fullState(fb), true, 0);
    expect(m.stop).toBe(2);
    expect(painted).toBeGreaterThan(0);
    expect(p.log).toEqual(['face 0', 'pixel 0']);
    // on from the face after it: nothing left
    expect(raster(fb, w, m, 3, 3, new Float64Array(0), p, fullState(fb), true, 0)).toBe(0);
    expect(m.stop).toBe(3);
    // two vertices outside different planes: not wholly outside one, so it is handed back
    codes[7] = 0;
    codes[6] = 2;
    codes[8] = 4;
    raster(fb, w, m, 2, 3, new Float64Array(0), p, fullState(fb), true, 0);
    expect(m.stop).toBe(2);
  });
});
