import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { runCli, runCliOk as ok, runCliJson as json, expectClose } from '../../test-utils.ts';
import { bezierPoint } from '../../../src/geometry/bezier.ts';
import { escapeCount } from '../../../src/fractal/escape.ts';

/** [x y z 1] M for a 4x4 given as rows. */
const times = (p: number[], M: number[][]) => [0, 1, 2].map((j) => p[0] * M[0][j] + p[1] * M[1][j] + p[2] * M[2][j] + M[3][j]);

describe('icg project --steps', () => {
  const args = ['project', '--eye', '3,4,1', '--gaze', '0,0,0.5', '--points', '1,0,0 0,1,0 2,2,2 3,4,1'];

  it('--json: T1 … T5 and P; each stage the previous times its matrix; the last is the points times T; P as the plain projection', async () => {
    const { stages } = await json([...args, '--steps', '--json']);
    expect(stages.map((s: { name: string }) => s.name)).toEqual(['T1', 'T2', 'T3', 'T4', 'T5', 'P']);
    const points = [
      [1, 0, 0],
      [0, 1, 0],
      [2, 2, 2],
      [3, 4, 1],
    ];
    for (let j = 0; j < 5; j++) {
      const before = j === 0 ? points : stages[j - 1].points;
      stages[j].points.forEach((q: number[], i: number) => expectClose(q, times(before[i], stages[j].matrix), 1e-12));
    }
    const plain = await json([...args, '--json']);
    stages[4].points.forEach((q: number[], i: number) => expectClose(q, times(points[i], plain.T), 1e-12));
    expect(stages[5].points).toEqual(plain.projected);
    expect(stages[5].matrix).toEqual(plain.P);
    expect(stages[5].points[3]).toBeNull(); // the eye itself
    expect(stages[0].matrix[3]).toEqual([-3, -4, -1, 1]);
  });

  it('plain: each matrix and the points after it, capped at 20 points a stage', async () => {
    const r = await ok([...args, '--steps']);
    for (const n of ['T1', 'T2', 'T3', 'T4', 'T5', 'P']) expect(r.out).toMatch(new RegExp(`^${n} =$`, 'm'));
    expect(r.out).toMatch(/after T1 … T5:/);
    expect(r.out).toMatch(/4: at the eye/); // point 4 is the eye itself
    const many = Array.from({ length: 30 }, (_, i) => `${i},1,0`).join(' ');
    const m = await ok(['project', '--eye', '3,4,1', '--gaze', '0,0,0', '--points', many, '--steps']);
    expect(m.out).toMatch(/30 points, the first 20 listed/);
    expect(m.out).not.toMatch(/^\s+21: /m);
  });
});

describe('icg bezier --casteljau-at', () => {
  it('--json: t and the levels, each (1 − t)·P_i + t·P_i+1 of the level before; the last is the curve at t', async () => {
    const pts = [
      [0, 0, 0],
      [1, 2, 0],
      [3, 2, 1],
      [4, 0, 0],
      [6, 1, 2],
    ];
    for (const t of [0, 0.25, 0.7, 1]) {
      const out = await json(['bezier', '--points', pts.map((p) => p.join(',')).join(' '), '--casteljau-at', String(t), '--json']);
      expect(out.t).toBe(t);
      expect(out.levels.map((l: unknown[]) => l.length)).toEqual([5, 4, 3, 2, 1]);
      expect(out.levels[0]).toEqual(pts);
      for (let j = 1; j < 5; j++)
        out.levels[j].forEach((p: number[], i: number) =>
          expectClose(
            p,
            [0, 1, 2].map((c) => (1 - t) * out.levels[j - 1][i][c] + t * out.levels[j - 1][i + 1][c]),
          ),
        );
      expectClose(out.levels[4][0], bezierPoint(pts, t), 1e-12);
    }
  });

  it('refuses t outside [0, 1] or not a number with a clear message; --step does not apply', async () => {
    for (const t of ['1.5', '-0.1', 'x']) {
      const r = await runCli(['bezier', '--points', '0,0 1,1', '--casteljau-at', t]);
      expect(r.code).toBe(1);
      expect(r.out).toBe('');
      expect(r.err).toMatch(/--casteljau-at/);
    }
    expect((await runCli(['bezier', '--points', '0,0 1,1', '--casteljau-at', '2'])).err).toMatch(/t must be in \[0, 1\], not 2/);
    expect((await runCli(['bezier', '--points', '0,0 1,1', '--casteljau-at', '0.5', '--step', '0.1'])).code).toBe(2);
  });

  it('plain: one line a level, long constructions capped with the last level kept', async () => {
    const r = await ok(['bezier', '--points', '0,0 1,2 3,2 4,0', '--casteljau-at', '0.5']);
    expect(r.out).toMatch(/^level 3: 2,1.5,0$/m);
    const many = Array.from({ length: 12 }, (_, i) => `${i},${i % 3}`).join(' ');
    const m = await ok(['bezier', '--points', many, '--casteljau-at', '0.3']);
    expect(m.out).toMatch(/… 3 more levels/);
    expect(m.out).toMatch(/^level 11: /m);
  });
});

describe('icg fractal orbit', () => {
  it('--json: k as escapeCount and k + 2 points z_0 … z_k+1, for many points (Mandelbrot and Julia)', async () => {
    const c = fc.double({ min: -2, max: 1, noNaN: true, noDefaultInfinity: true });
    const pts = fc.sample(fc.tuple(c, c, c, c, fc.integer({ min: 1, max: 40 })), { numRuns: 25, seed: 15 });
    for (const [cr, ci, zr, zi, m] of pts) {
      const mand = await json(['fractal', 'orbit', '--c', `${cr},${ci}`, '--max', String(m), '--json']);
      expect(mand.k).toBe(escapeCount(cr, ci, 0, 0, 100, m));
      expect(mand.orbit).toHaveLength(mand.k + 2);
      expect(mand.orbit[0]).toEqual([0, 0]);
      expect(mand.orbit[1]).toEqual([cr, ci]);
      const jul = await json([
        'fractal',
        'orbit',
        '--julia',
        `${cr},${ci}`,
        '--z0',
        `${zr},${zi}`,
        '--eps',
        '4',
        '--max',
        String(m),
        '--json',
      ]);
      expect(jul.k).toBe(escapeCount(cr, ci, zr, zi, 4, m));
      expect(jul.orbit).toHaveLength(jul.k + 2);
      expect(jul.orbit[0]).toEqual([zr, zi]);
      const last = jul.orbit[jul.k + 1];
      if (jul.k < m) expect(Math.hypot(last[0], last[1])).toBeGreaterThanOrEqual(4);
    }
  });

  it('k equals the pixel’s k in icg fractal (a one-pixel view whose point is c)', async () => {
    // formula (1) with x_max = 1: the pixel's point is u_min, v_min
    const img = await json(['fractal', 'mandelbrot', '--u', '-0.75,0.25', '--v', '0.1,1.1', '--size', '1x1', '--max', '50', '--json']);
    const o = await json(['fractal', 'orbit', '--c', '-0.75,0.1', '--max', '50', '--json']);
    expect(o.k).toBe(img.counts[0]);
  });

  it('an orbit that overflows gives "Infinity"/"NaN" strings, not a refused JSON', async () => {
    const o = await json(['fractal', 'orbit', '--julia', '0,0', '--z0', '1e154,1e154', '--json']);
    expect(o).toEqual({
      k: 0,
      orbit: [
        [1e154, 1e154],
        [0, 'Infinity'],
      ],
    });
    // r = √(re² + im²) overflows before z does: c = 2 + 2i escapes eps = 1e308 at |z_10| ≈ 4e257
    const big = await json(['fractal', 'orbit', '--c', '2,2', '--eps', '1e308', '--json']);
    expect(big.k).toBe(escapeCount(2, 2, 0, 0, 1e308, 16));
    expect(big.k).toBe(9);
  });

  it('plain: a table j, re, im, |z|; refuses a bad combination with a usage error', async () => {
    const r = await ok(['fractal', 'orbit', '--c', '0.3,0.5']);
    expect(r.out).toMatch(/k = 16 \(= m: did not escape\); 18 points z_0 … z_17/);
    expect(r.out).toMatch(/^\s+1\s+0\.3\s+0\.5\s/m);
    const long = await ok(['fractal', 'orbit', '--c', '-0.1,0.1', '--max', '500']);
    expect(long.out).toMatch(/… 461 more \(--json lists them all\)/);
    expect(long.out).toMatch(/^\s+501\s/m);
    for (const argv of [
      ['fractal', 'orbit'],
      ['fractal', 'orbit', '--c', '0,0', '--julia', '0,0', '--z0', '0,0'],
      ['fractal', 'orbit', '--julia', '0,0'],
      ['fractal', 'orbit', '--c', '0,0', '--z0', '1,1'],
    ]) {
      const e = await runCli(argv);
      expect(e.code).toBe(2);
      expect(e.out).toBe('');
    }
    const bad = await runCli(['fractal', 'orbit', '--c', '0,0', '--max', '0']);
    expect(bad.code).toBe(1);
    expect(bad.err).toMatch(/--max/);
  });
});
