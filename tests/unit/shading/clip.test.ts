import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { fullState, type FragmentProgram } from '../../../src/raster/triangle.ts';
import { drawEyeTriangle, type EyeToWindow } from '../../../src/shading/clip.ts';

describe('near-plane clipping of triangles (before the division)', () => {
  const W = 100;
  const p: EyeToWindow = { width: W, height: W, cx: W / 2, cy: W / 2, k: 60, near: 0.1 };

  it('a triangle partly behind the eye is clipped, not wrapped around', () => {
    const fb = new Framebuffer(W, W);
    const seen: number[][] = [];
    const program: FragmentProgram = { varyings: 1, fragment: (v, _f, x, y) => (seen.push([x, y, v[0]]), 1) };
    // two vertices in front below the eye's axis, one far behind the eye: divided without
    // clipping, the one behind would land above the centre (y/z with z < 0 flips the sign)
    const tri = Float64Array.from([-1, -0.5, 2, /*v*/ 2, 1, -0.5, 2, /*v*/ 2, 0, -0.5, -4, /*v*/ -4]);
    const n = drawEyeTriangle(fb, tri, p, program, 0, fullState(fb, true, false));
    expect(n).toBeGreaterThan(100);
    expect(n).toBe(seen.length);
    // the part in front of the eye (z ≥ near) has y_o = −0.5 < 0: every pixel lies below the centre
    for (const [, y] of seen) expect(y + 0.5).toBeLessThan(W / 2);
    // the varying (here: z itself) is cut with it: never below the near plane, never above 2
    for (const [, , z] of seen) {
      expect(z).toBeGreaterThanOrEqual(0.1 - 1e-9);
      expect(z).toBeLessThanOrEqual(2 + 1e-9);
    }
    // and the bottom of the image is reached (the clipped part comes close to the eye)
    expect(Math.min(...seen.map((s) => s[1]))).toBe(0);
  });

  it('a triangle wholly behind the eye paints nothing; a huge one in front is cut to the guard band and fills the image', () => {
    const program: FragmentProgram = { varyings: 0, fragment: () => 1 };
    const fb = new Framebuffer(W, W);
    expect(drawEyeTriangle(fb, Float64Array.from([-1, -1, -1, 1, -1, -2, 0, 1, -0.5]), p, program, 0, fullState(fb, true, false))).toBe(0);
    const n = drawEyeTriangle(fb, Float64Array.from([-1e6, -1e6, 1, 1e6, -1e6, 1, 0, 1e6, 1]), p, program, 0, fullState(fb, true, false));
    expect(n).toBe(W * W);
  });
});
