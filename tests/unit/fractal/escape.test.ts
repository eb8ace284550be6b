import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { spawnSync } from 'node:child_process';
import {
  escapeCount,
  pixelCount,
  renderPlain,
  renderFast,
  renderTile,
  escapeThreshold,
  insideCardioidOrBulb,
  example,
  pixelU,
  pixelV,
  storageIndex,
  procedureIterations,
  type FractalView,
} from '../../../src/fractal/index.ts';

function differing(a: Uint32Array, b: Uint32Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) d++;
  return d;
}

describe('the procedure of 8.3', () => {
  it('counts by hand: c = 0 never escapes (k = m); c = 1 escapes with eps = 2', () => {
    // c = 1, z0 = 0: z1 = 1 (r = 1 < 2, k = 0), z2 = 2 (r = 2, not < 2, k = 1) -> k = 1
    expect(escapeCount(1, 0, 0, 0, 2, 16)).toBe(1);
    // c = 0: z stays 0, the loop stops when k reaches m
    expect(escapeCount(0, 0, 0, 0, 100, 16)).toBe(16);
    expect(escapeCount(0, 0, 0, 0, 100, 1)).toBe(1);
    // c = 3: z1 = 3 ≥ eps = 2 on the first pass -> k = 0
    expect(escapeCount(3, 0, 0, 0, 2, 16)).toBe(0);
    // c = 1, eps = 100: z = 1, 2, 5, 26, 677 -> r ≥ 100 at z5, k = 4
    expect(escapeCount(1, 0, 0, 0, 100, 16)).toBe(4);
    // ... and m caps it: with m = 3 the loop ends at k = 3 before z5 is reached
    expect(escapeCount(1, 0, 0, 0, 100, 3)).toBe(3);
  });

  it('Julia: z0 = u0 + i v0 with the entered c', () => {
    // c = 0, z0 = 2: z = 4, 16, 256 -> k = 2 with eps = 100
    expect(escapeCount(0, 0, 2, 0, 100, 16)).toBe(2);
    // z0 = i, c = 0: |z| stays 1
    expect(escapeCount(0, 0, 0, 1, 100, 16)).toBe(16);
  });

  it('formula (1) maps pixel (0, 0) to (u_min, v_min) and counts y0 from the bottom row', () => {
    const v: FractalView = { ...example('mandelbrot'), width: 4, height: 2 };
    expect(pixelU(v, 0)).toBe(-1.5);
    expect(pixelU(v, 2)).toBe(-0.5);
    expect(pixelV(v, 0)).toBe(-1);
    expect(pixelV(v, 1)).toBe(0);
    // the top row of the stored frame is y0 = y_max − 1 (nearest v_max)
    expect(storageIndex(v, 0, 1)).toBe(0);
    expect(storageIndex(v, 3, 0)).toBe(7);
  });

  it('a small view computed by hand: 2 × 2 pixels over u, v ∈ (−2, 2)', () => {
    // points: u0 ∈ {−2, 0}, v0 ∈ {−2, 0}; eps = 100, m = 16
    const v: FractalView = { ...example('mandelbrot'), uMin: -2, uMax: 2, vMin: -2, vMax: 2, width: 2, height: 2 };
    const k = renderPlain(v);
    // top row is v0 = 0: c = −2 stays (−2, 2, 2, …), c = 0 stays -> 16, 16
    // bottom row v0 = −2: c = −2−2i: z1 = c, z2 = (−2−2i)² + c = 8i − 2 − 2i = −2 + 6i, |z2| ≈ 6.3,
    //   z3 = (−2+6i)² + c = −32 − 24i − 2 − 2i = −34 − 26i, |z3| ≈ 42.8, z4 = (−34−26i)² + c = 480 + 1766i → k = 3
    // c = −2i: z1 = −2i, z2 = −4 − 2i, z3 = 12 + 14i, z4 = −52 + 334i (r ≈ 338) → k = 3
    expect(Array.from(k)).toEqual([16, 16, 3, 3]);
  });

  it('the top row of the stored frame is v_max (the imaginary axis points up)', () => {
    // a view where only the upper half has the set: v ∈ (0, 2) shows nothing escaping at once at the bottom
    const v: FractalView = { ...example('mandelbrot'), uMin: -0.5, uMax: 0.5, vMin: -3, vMax: 0.5, width: 3, height: 7, eps: 2, m: 8 };
    const k = renderPlain(v);
    // bottom stored row: v0 = −3 -> escapes at once (k = 0); top stored row: v0 = v_min + 6·0.5 = 0 -> c ∈ M
    expect(k[storageIndex(v, 1, 0)]).toBe(0);
    expect(k[0 * 3 + 1]).toBe(pixelCount(v, 1, 6));
    expect(k[0 * 3 + 1]).toBe(8);
  });
});

describe('escapeThreshold', () => {
  it('sqrt(s) < eps exactly when s < threshold, also next to the boundary', () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-3, max: 1e6, noNaN: true }), fc.integer({ min: -4, max: 4 }), (eps, d) => {
        const t = escapeThreshold(eps);
        const f = new Float64Array([t]);
        const u = new BigInt64Array(f.buffer);
        u[0] += BigInt(d);
        const s = f[0];
        return Math.sqrt(s) < eps === s < t;
      }),
    );
  });
});

describe('the fast kernel returns the same k as the procedure', () => {
  it('on the assignment’s two examples (600 × 600)', () => {
    for (const kind of ['mandelbrot', 'julia'] as const) {
      const v = example(kind);
      expect(differing(renderPlain(v), renderFast(v)), kind).toBe(0);
    }
  });

  it('on random views, Mandelbrot and Julia, any eps and m', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('mandelbrot', 'julia'),
        fc.double({ min: -2.2, max: 1, noNaN: true }),
        fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        fc.double({ min: 1e-6, max: 3, noNaN: true }),
        fc.double({ min: 0.05, max: 1e4, noNaN: true }),
        fc.integer({ min: 1, max: 300 }),
        fc.double({ min: -1, max: 0.5, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (kind, u, w, span, eps, m, cRe, cIm) => {
          const v: FractalView = { kind, eps, m, uMin: u, uMax: u + span, vMin: w, vMax: w + span * 0.8, width: 37, height: 23, cRe, cIm };
          return differing(renderPlain(v), renderFast(v)) === 0;
        },
      ),
      { numRuns: 150 },
    );
  });

  it('near the edges of the main cardioid and the period-2 bulb, where the shortcut is tempting', () => {
    // thin strips across the boundary, high m, where slow convergence meets the skip margin
    const strips: [number, number, number, number][] = [
      [0.24, 0.26, -0.02, 0.02], // the cusp c = 1/4
      [-0.76, -0.74, -0.02, 0.02], // cardioid meets the bulb
      [-1.26, -1.24, -0.02, 0.02], // left end of the bulb
      [-0.2, 0.0, 0.6, 0.7], // top of the cardioid
      [0.3, 0.4, 0.3, 0.6],
    ];
    for (const [u0, u1, v0, v1] of strips) {
      const v: FractalView = {
        kind: 'mandelbrot',
        eps: 100,
        m: 2000,
        uMin: u0,
        uMax: u1,
        vMin: v0,
        vMax: v1,
        width: 80,
        height: 60,
        cRe: 0,
        cIm: 0,
      };
      expect(differing(renderPlain(v), renderFast(v)), `${u0}..${u1}`).toBe(0);
    }
  });

  it('with eps just above the shortcut’s bound (2.1 … 3) and long orbits, on the whole set', () => {
    fc.assert(
      fc.property(fc.double({ min: 2.11, max: 3, noNaN: true }), fc.integer({ min: 200, max: 1500 }), (eps, m) => {
        const v: FractalView = {
          kind: 'mandelbrot',
          eps,
          m,
          uMin: -2.1,
          uMax: 0.6,
          vMin: -1.2,
          vMax: 1.2,
          width: 61,
          height: 53,
          cRe: 0,
          cIm: 0,
        };
        return differing(renderPlain(v), renderFast(v)) === 0;
      }),
      { numRuns: 12 },
    );
  });

  it('with small m a point deep in the cardioid still gets k = m, and eps < 2 disables the shortcut', () => {
    expect(insideCardioidOrBulb(0, 0)).toBe(true);
    expect(insideCardioidOrBulb(-1, 0)).toBe(true);
    expect(insideCardioidOrBulb(0.5, 0)).toBe(false);
    // c = −0.7 is in the cardioid, but with eps = 0.5 |z1| = 0.7 ≥ eps: k = 0 by the procedure
    const v: FractalView = {
      kind: 'mandelbrot',
      eps: 0.5,
      m: 5,
      uMin: -0.7,
      uMax: -0.6,
      vMin: 0,
      vMax: 0.1,
      width: 1,
      height: 1,
      cRe: 0,
      cIm: 0,
    };
    expect(renderFast(v)[0]).toBe(0);
    expect(renderPlain(v)[0]).toBe(0);
    expect(renderFast({ ...v, eps: 100, m: 1 })[0]).toBe(1);
  });

  it('rows mirrored about the real axis are copied, with the same k and the same iteration count', () => {
    for (const height of [480, 600, 1000, 77]) {
      const v: FractalView = {
        kind: 'mandelbrot',
        eps: 100,
        m: 64,
        uMin: -2.5,
        uMax: 1,
        vMin: -1,
        vMax: 1,
        width: 90,
        height,
        cRe: 0,
        cIm: 0,
      };
      const plain = renderPlain(v);
      const fast = new Uint32Array(plain.length);
      const iterations = renderTile(v, { x: 0, y: 0, w: v.width, h: v.height }, fast);
      expect(differing(plain, fast), `height ${height}`).toBe(0);
      expect(iterations).toBe(procedureIterations(plain));
    }
  });

  it('a tile is the same as that part of the whole frame; the coarse pass repeats the block’s corner', () => {
    const v = { ...example('julia'), width: 50, height: 40 };
    const full = renderPlain(v);
    const tile = { x: 10, y: 5, w: 17, h: 9 };
    const out = new Uint32Array(tile.w * tile.h);
    renderTile(v, tile, out);
    for (let j = 0; j < tile.h; j++)
      for (let i = 0; i < tile.w; i++) expect(out[(tile.h - 1 - j) * tile.w + i]).toBe(full[storageIndex(v, tile.x + i, tile.y + j)]);
    renderTile(v, tile, out, 4);
    expect(out[(tile.h - 1 - 2) * tile.w + 3]).toBe(full[storageIndex(v, tile.x, tile.y)]);
    expect(out[(tile.h - 1 - 5) * tile.w + 6]).toBe(full[storageIndex(v, tile.x + 4, tile.y + 4)]);
  });

  it('smooth mode leaves k unchanged and gives ν within [k, k + 1] for escaping points', () => {
    const v = { ...example('mandelbrot'), width: 60, height: 60, m: 64 };
    const k = new Uint32Array(3600),
      nu = new Float32Array(3600);
    renderTile(v, { x: 0, y: 0, w: 60, h: 60 }, k, 1, nu);
    expect(differing(k, renderPlain(v))).toBe(0);
    let escaping = 0;
    for (let i = 0; i < k.length; i++) {
      if (k[i] === v.m) expect(nu[i]).toBe(v.m);
      else {
        escaping++;
        expect(nu[i]).toBeGreaterThanOrEqual(k[i] - 1e-6);
        expect(nu[i]).toBeLessThanOrEqual(k[i] + 1 + 1e-6);
      }
    }
    expect(escaping).toBeGreaterThan(100);
  });
});

describe('the mirrored-row lookup terminates at any depth', () => {
  // v_min > 0 with a row step of one or two units in the last place: the row guess for the mirror
  // is about −2·v_min / dv, beyond 2^53, where g++ no longer changes g. A hang in synchronous code
  // cannot be stopped by vitest's timeout, so the views are rendered in a child process with a time limit.
  it("renderFast finishes on such views and gives the procedure's k", () => {
    const code = `
      import { renderFast, renderPlain, example } from './src/fractal/index.ts';
      const out = [];
      for (const [vMin, ulps] of [[0.75, 1], [0.75, 2], [0.3, 1], [1.5, 2], [3, 1]]) {
        const ulp = 2 ** (Math.floor(Math.log2(vMin)) - 52), height = 3;
        const v = { ...example('mandelbrot'), uMin: -0.5, uMax: 0.5, vMin, vMax: vMin + ulps * ulp * height, width: 4, height, m: 8 };
        const a = renderFast(v), b = renderPlain(v);
        out.push(a.every((k, i) => k === b[i]) && a.length === 12);
      }
      console.log(JSON.stringify(out));`;
    const r = spawnSync(process.execPath, ['--import', 'tsx', '--input-type=module', '-e', code], {
      cwd: process.cwd(),
      timeout: 30_000,
      encoding: 'utf8',
    });
    expect(r.signal, 'renderFast did not finish within 30 s').toBeNull();
    expect(r.stderr).toBe('');
    expect(JSON.parse(r.stdout)).toEqual([true, true, true, true, true]);
  }, 40_000);
});
