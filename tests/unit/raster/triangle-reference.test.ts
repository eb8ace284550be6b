// The fast triangle rasterizer (src/raster/triangle.ts: spans, incremental edge values, one loop
// for meshes) against the textbook one beside it (triangle-reference.ts): on generated triangles,
// many with corners on pixel centres and edges through them (where the fill rule decides), both
// paint the same pixels with the same depth, and the same values up to the rounding of a different
// order of operations; through the page's shading programs, the same colours within one unit.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import {
  rasterizeTriangle,
  createTriangleRasterizer,
  fullState,
  type FragmentProgram,
  type RasterState,
} from '../../../src/raster/triangle.ts';
import { rasterizeTriangleReference } from '../../../src/raster/triangle-reference.ts';

const W = 24,
  H = 20;

/** A coordinate: anywhere, on a pixel centre, on a pixel corner, or on a centre's quarter (ties of the fill rule). */
const coord = (max: number) =>
  fc.oneof(
    fc.double({ min: -3, max: max + 3, noNaN: true }),
    fc.integer({ min: -2, max: max + 2 }).map((i) => i + 0.5),
    fc.integer({ min: -2, max: max + 2 }),
    fc.integer({ min: -8, max: 4 * max + 8 }).map((i) => i / 4),
  );

interface Case {
  varyings: number;
  triangles: number[][];
  state: RasterState;
}

const caseArb: fc.Arbitrary<Case> = fc
  .record({
    varyings: fc.constantFrom(0, 1, 3, 6),
    count: fc.integer({ min: 1, max: 4 }),
    /** Draw the first triangle once more (the same depths, up to the z-buffer's float32 rounding). */
    again: fc.boolean(),
    perspective: fc.boolean(),
    depthTest: fc.boolean(),
    scissor: fc.option(
      fc.tuple(
        fc.integer({ min: 0, max: W - 1 }),
        fc.integer({ min: 0, max: W - 1 }),
        fc.integer({ min: 0, max: H - 1 }),
        fc.integer({ min: 0, max: H - 1 }),
      ),
    ),
  })
  .chain(({ varyings, count, again, perspective, depthTest, scissor }) => {
    const vertex = fc.tuple(
      coord(W),
      coord(H),
      fc.double({ min: 0.5, max: 50, noNaN: true }),
      fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: varyings, maxLength: varyings }),
    );
    const triangle = fc.tuple(vertex, vertex, vertex).map((vs) => vs.flatMap(([x, y, z, values]) => [x, y, z, ...values]));
    const [xa, xb, ya, yb] = scissor ?? [0, W - 1, 0, H - 1];
    const state: RasterState = {
      perspective,
      depthTest,
      x0: Math.min(xa, xb),
      x1: Math.max(xa, xb),
      y0: Math.min(ya, yb),
      y1: Math.max(ya, yb),
    };
    return fc.record({
      varyings: fc.constant(varyings),
      triangles: fc.array(triangle, { minLength: count, maxLength: count }).map((ts) => (again ? [...ts, ts[0]] : ts)),
      state: fc.constant(state),
    });
  });

/** Draws the case with one rasterizer; per pixel: which face painted it last, and the values it got. */
function draw(c: Case, rasterize: typeof rasterizeTriangle) {
  const fb = new Framebuffer(W, H, { depth: true });
  const values = new Float64Array(W * H * c.varyings);
  const program: FragmentProgram = {
    varyings: c.varyings,
    fragment(v, face, x, y) {
      values.set(v.subarray(0, c.varyings), fb.index(x, y) * c.varyings);
      return face + 1;
    },
  };
  const painted = c.triangles.map((t, f) => rasterize(fb, t, program, f, c.state));
  return { color: Array.from(fb.color), depth: Array.from(fb.depth!), values, painted };
}

describe('the fast triangle rasterizer against the reference', () => {
  it('property: the same pixels (faces in order), the same depth, the same values within 1e-9', () => {
    fc.assert(
      fc.property(caseArb, (c) => {
        const fast = draw(c, rasterizeTriangle),
          ref = draw(c, rasterizeTriangleReference);
        expect(fast.painted).toEqual(ref.painted);
        expect(fast.color).toEqual(ref.color);
        expect(fast.depth).toEqual(ref.depth);
        let worst = 0;
        for (let i = 0; i < fast.values.length; i++) worst = Math.max(worst, Math.abs(fast.values[i] - ref.values[i]));
        expect(worst).toBeLessThanOrEqual(1e-9);
      }),
      { numRuns: 400 },
    );
  });

  it('property: through a colour program (round(255·v)), every channel within one unit', () => {
    const rgb: FragmentProgram = {
      varyings: 3,
      fragment: (v) => rgba(...([0, 1, 2].map((j) => Math.max(0, Math.min(255, Math.round(255 * v[j])))) as [number, number, number])),
    };
    fc.assert(
      fc.property(
        caseArb.filter((c) => c.varyings === 3),
        (c) => {
          const fast = new Framebuffer(W, H, { depth: true }),
            ref = new Framebuffer(W, H, { depth: true });
          const raster = createTriangleRasterizer();
          for (const [f, t] of c.triangles.entries()) {
            raster(fast, t, rgb, f, c.state);
            rasterizeTriangleReference(ref, t, rgb, f, c.state);
          }
          let worst = 0;
          for (let i = 0; i < W * H; i++)
            for (const shift of [0, 8, 16, 24])
              worst = Math.max(worst, Math.abs(((fast.color[i] >>> shift) & 255) - ((ref.color[i] >>> shift) & 255)));
          expect(worst).toBeLessThanOrEqual(1);
        },
      ),
      { numRuns: 150 },
    );
  });

  it('the square with corners at the centres of (10,10) and (20,20) fills x, y = 10..19 in both (WebGL’s left-bottom rule)', () => {
    for (const rasterize of [rasterizeTriangle, rasterizeTriangleReference]) {
      const fb = new Framebuffer(32, 32);
      const one: FragmentProgram = { varyings: 0, fragment: () => 1 };
      const st = fullState(fb, true, false);
      const c = (x: number, y: number) => [x + 0.5, y + 0.5, 1];
      rasterize(fb, [...c(10, 10), ...c(20, 10), ...c(20, 20)], one, 0, st);
      rasterize(fb, [...c(10, 10), ...c(20, 20), ...c(10, 20)], one, 1, st);
      const filled: number[] = [];
      for (let y = 0; y < 32; y++) for (let x = 0; x < 32; x++) if (fb.color[fb.index(x, y)]) filled.push(x, y);
      expect(filled.length / 2).toBe(100);
      expect(Math.min(...filled)).toBe(10);
      expect(Math.max(...filled)).toBe(19);
    }
  });

  it('a triangle drawn twice at the same depth keeps the first face in both (the z-buffer keeps the nearer, not the later)', () => {
    for (const rasterize of [rasterizeTriangle, rasterizeTriangleReference]) {
      const fb = new Framebuffer(16, 16, { depth: true });
      const face: FragmentProgram = { varyings: 0, fragment: (_v, f) => f + 1 };
      const t = [1, 1, 2, 14, 3, 2, 7, 15, 2];
      const first = rasterize(fb, t, face, 0, fullState(fb));
      expect(first).toBeGreaterThan(50);
      expect(rasterize(fb, t, face, 1, fullState(fb))).toBe(0);
      expect(Array.from(fb.color).filter((c) => c === 1).length).toBe(first);
    }
  });
});
