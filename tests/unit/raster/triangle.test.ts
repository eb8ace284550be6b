import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rasterizeTriangle, fullState, type FragmentProgram } from '../../../src/raster/triangle.ts';

/** A program that counts how often each pixel is painted and remembers the face. */
function counter(fb: Framebuffer) {
  const count = new Uint32Array(fb.width * fb.height);
  const program: FragmentProgram = {
    varyings: 0,
    fragment(_v, face, x, y) {
      count[fb.index(x, y)]++;
      return face + 1;
    },
  };
  return { count, program };
}

const tri = (...xyz: number[]) => Float64Array.from(xyz);

describe('rasterizeTriangle', () => {
  it('a mesh of many small triangles tiling a square paints every pixel of the square exactly once', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 1 << 30 }), fc.boolean(), (seed, onCentres) => {
        let s = seed;
        const rnd = () => (s = (s * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff;
        const fb = new Framebuffer(64, 64);
        const { count, program } = counter(fb);
        // grid of (N+1)² points over [x0, x1]², inner points jittered (or snapped to pixel centres,
        // which puts many pixel centres exactly on shared edges and vertices)
        const N = 12,
          x0 = 3.3,
          x1 = 60.7;
        const P: number[][] = [];
        for (let j = 0; j <= N; j++)
          for (let i = 0; i <= N; i++) {
            let x = x0 + ((x1 - x0) * i) / N,
              y = x0 + ((x1 - x0) * j) / N;
            if (i > 0 && i < N && j > 0 && j < N) {
              x += (rnd() - 0.5) * 2;
              y += (rnd() - 0.5) * 2;
              if (onCentres) {
                x = Math.floor(x) + 0.5;
                y = Math.floor(y) + 0.5;
              }
            }
            P.push([x, y]);
          }
        const st = fullState(fb, true, false);
        let f = 0;
        for (let j = 0; j < N; j++)
          for (let i = 0; i < N; i++) {
            const a = P[j * (N + 1) + i],
              b = P[j * (N + 1) + i + 1],
              c = P[(j + 1) * (N + 1) + i + 1],
              d = P[(j + 1) * (N + 1) + i];
            // alternate diagonals and orientations
            const [t1, t2] =
              (i + j) % 2
                ? [
                    [a, b, c],
                    [a, c, d],
                  ]
                : [
                    [a, b, d],
                    [b, c, d],
                  ];
            const t2r = f % 3 === 0 ? [t2[0], t2[2], t2[1]] : t2;
            for (const t of [t1, t2r])
              rasterizeTriangle(fb, tri(t[0][0], t[0][1], 1, t[1][0], t[1][1], 1, t[2][0], t[2][1], 1), program, f++, st);
          }
        for (let y = 0; y < 64; y++)
          for (let x = 0; x < 64; x++) {
            const inside = x + 0.5 > x0 && x + 0.5 < x1 && y + 0.5 > x0 && y + 0.5 < x1;
            expect(count[fb.index(x, y)], `pixel ${x},${y}`).toBe(inside ? 1 : 0);
          }
      }),
      { numRuns: 25 },
    );
  });

  it("WebGL's rule: centres on a left or bottom edge (y up) are in, on a right or top edge out", () => {
    const fb = new Framebuffer(8, 8);
    const { count, program } = counter(fb);
    // the square with corners at the centres of pixels (1,1) and (5,5), as two triangles
    const st = fullState(fb, true, false);
    rasterizeTriangle(fb, tri(1.5, 1.5, 1, 5.5, 1.5, 1, 5.5, 5.5, 1), program, 0, st);
    rasterizeTriangle(fb, tri(1.5, 1.5, 1, 5.5, 5.5, 1, 1.5, 5.5, 1), program, 1, st);
    for (let y = 0; y < 8; y++)
      for (let x = 0; x < 8; x++) {
        // left column x = 1 and bottom row y = 1 are in; right column x = 5 and top row y = 5 are out
        // (tests/e2e/fill-rule.spec.ts shows WebGL doing this)
        const want = x >= 1 && x <= 4 && y >= 1 && y <= 4 ? 1 : 0;
        expect(count[fb.index(x, y)], `${x},${y}`).toBe(want);
      }
  });

  it('depth order of two intersecting triangles is right per pixel', () => {
    const W = 80,
      fb = new Framebuffer(W, W, { depth: true });
    const f = 60,
      c = W / 2;
    // two triangles in the eye system that cross each other (a plane z = 3 + x/2 and one z = 3 − x/2)
    const A = [
      [-1.5, -1.2, 3 - 0.75],
      [1.5, -1.2, 3 + 0.75],
      [0, 1.4, 3],
    ];
    const B = [
      [-1.5, 1.2, 3 + 0.75],
      [1.5, 1.2, 3 - 0.75],
      [0, -1.4, 3],
    ];
    const proj = (t: number[][]) => tri(...t.flatMap(([x, y, z]) => [c + (f * x) / z, c + (f * y) / z, z]));
    const program: FragmentProgram = { varyings: 0, fragment: (_v, face) => face + 1 };
    const st = fullState(fb, true, true);
    fb.clearDepth();
    rasterizeTriangle(fb, proj(A), program, 0, st);
    rasterizeTriangle(fb, proj(B), program, 1, st);
    // per pixel, the ray through its centre meets the plane z = 3 + s·x/2 at z = 3 / (1 − s·u/2), u = (px − c)/f
    let checked = 0;
    for (let y = 0; y < W; y++)
      for (let x = 0; x < W; x++) {
        const got = fb.getPixel(x, y);
        if (got === 0) continue;
        const u = (x + 0.5 - c) / f;
        const zA = 3 / (1 - u / 2),
          zB = 3 / (1 + u / 2);
        if (Math.abs(zA - zB) < 1e-6) continue;
        // a pixel painted by both: the nearer wins; by one only: that one
        const inA = covered(proj(A), x + 0.5, y + 0.5),
          inB = covered(proj(B), x + 0.5, y + 0.5);
        if (inA && inB) {
          expect(got, `${x},${y}`).toBe(zA < zB ? 1 : 2);
          checked++;
        }
        const d = fb.depth![fb.index(x, y)];
        expect(Math.abs(d - (got === 1 ? zA : zB))).toBeLessThan(1e-5 * d);
      }
    expect(checked).toBeGreaterThan(100);
  });

  it('interpolates perspective-correct (and linearly in the window with the option off)', () => {
    const W = 64,
      fb = new Framebuffer(W, W, { depth: true });
    const f = 40,
      c = W / 2;
    const E = [
      [-1, -1, 2],
      [1, -1, 6],
      [0, 1.5, 3],
    ];
    const t = tri(...E.flatMap(([x, y, z]) => [c + (f * x) / z, c + (f * y) / z, z, x, z]));
    for (const persp of [true, false]) {
      const got: [number, number, number, number][] = [];
      const program: FragmentProgram = { varyings: 2, fragment: (v, _f, x, y) => (got.push([x, y, v[0], v[1]]), 1) };
      fb.clearDepth();
      rasterizeTriangle(fb, t, program, 0, fullState(fb, persp, true));
      expect(got.length).toBeGreaterThan(200);
      let worstOther = 0;
      // (vertices are snapped to 1/256 pixel, so "exact" is up to that: about 1e-3 eye units here)
      for (const [x, y, ex, ez] of got) {
        const u = (x + 0.5 - c) / f;
        const p = [0, 1, 2].map((k) => [t[k * 5], t[k * 5 + 1]]);
        const l = bary(p, x + 0.5, y + 0.5);
        const linear = l[0] * E[0][0] + l[1] * E[1][0] + l[2] * E[2][0];
        // perspective-correct: the point of the triangle's plane on the ray through the pixel
        // centre, x_o = u·z_o; linear: the window's barycentric weights
        const correct = u * ez;
        expect(Math.abs(ex - (persp ? correct : linear))).toBeLessThan(1e-3);
        worstOther = Math.max(worstOther, Math.abs(ex - (persp ? linear : correct)));
      }
      expect(worstOther, 'the two ways differ on this triangle').toBeGreaterThan(0.05);
    }
  });

  it('the scissor rectangle bounds the pixels', () => {
    const fb = new Framebuffer(32, 32);
    const { count, program } = counter(fb);
    const st = { ...fullState(fb, true, false), x0: 5, y0: 6, x1: 10, y1: 20 };
    rasterizeTriangle(fb, tri(-5, -5, 1, 40, -5, 1, 10, 40, 1), program, 0, st);
    for (let y = 0; y < 32; y++)
      for (let x = 0; x < 32; x++) expect(count[fb.index(x, y)]).toBe(x >= 5 && x <= 10 && y >= 6 && y <= 20 ? 1 : 0);
  });

  it('a degenerate triangle paints nothing', () => {
    const fb = new Framebuffer(16, 16);
    const { count, program } = counter(fb);
    expect(rasterizeTriangle(fb, tri(1, 1, 1, 8, 8, 1, 15, 15, 1), program, 0, fullState(fb, true, false))).toBe(0);
    expect(count.reduce((a, b) => a + b, 0)).toBe(0);
  });
});

function bary(p: number[][], x: number, y: number): number[] {
  const d = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
  const l1 = ((x - p[0][0]) * (p[2][1] - p[0][1]) - (y - p[0][1]) * (p[2][0] - p[0][0])) / d;
  const l2 = ((p[1][0] - p[0][0]) * (y - p[0][1]) - (p[1][1] - p[0][1]) * (x - p[0][0])) / d;
  return [1 - l1 - l2, l1, l2];
}
function covered(t: Float64Array, x: number, y: number): boolean {
  const p = [0, 1, 2].map((k) => [t[k * 3], t[k * 3 + 1]]);
  const l = bary(p, x, y);
  return l.every((v) => v > 1e-9);
}
