// icg render … --frames N: the scene rendered N times, the median frame time in the
// JSON as frameMs; no PNG unless --out. The time itself is never asserted (only its shape).
import { describe, it, expect } from 'vitest';
import { runCli } from '../../test-utils.ts';

describe('icg render --frames', () => {
  it('--frames N --json: the usual fields plus frames and a positive finite frameMs; no PNG, no out field', async () => {
    const r = await runCli(['render', 'bunny', '--size', '64x64', '--frames', '3', '--json']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    expect(r.files.size).toBe(0);
    const j = JSON.parse(r.out);
    expect(j).toMatchObject({ width: 64, height: 64, shading: 'gouraud', faces: 3674, frames: 3 });
    expect(j).not.toHaveProperty('out');
    expect(typeof j.frameMs).toBe('number');
    expect(Number.isFinite(j.frameMs) && j.frameMs > 0).toBe(true);
    // the statistics are those of the same scene rendered once
    const once = JSON.parse((await runCli(['render', 'bunny', '--size', '64x64', '--out', 'b.png', '--json'])).out);
    for (const k of ['drawn', 'rear', 'pixels', 'minimax']) expect(j[k], k).toEqual(once[k]);
    expect(once).not.toHaveProperty('frameMs');
  });

  it('with --out the PNG is written as well, the same image as without --frames', async () => {
    const a = await runCli(['render', 'torus', '--size', '48x40', '--frames', '2', '--out', 't.png', '--json']);
    expect(a.code).toBe(0);
    expect(JSON.parse(a.out)).toMatchObject({ out: 't.png', frames: 2 });
    const b = await runCli(['render', 'torus', '--size', '48x40', '--out', 't.png']);
    expect(Buffer.from(a.files.get('t.png')!).equals(Buffer.from(b.files.get('t.png')!))).toBe(true);
  });

  it('without --json one line with the median; no PNG', async () => {
    const r = await runCli(['render', 'cube', '--size', '32x32', '--frames', '1']);
    expect(r.code).toBe(0);
    expect(r.files.size).toBe(0);
    expect(r.out.trim().split('\n')).toHaveLength(1);
    expect(r.out).toMatch(/^rendered \(32×32\): gouraud, .*; median frame \d+\.\d\d ms over 1 frames$/m);
  });

  it('N must be a whole number from 1 to 10000 (exit 1); neither --out nor --frames is a usage error (exit 2)', async () => {
    for (const n of ['0', '-1', '2.5', 'x', '1e3', '10001', ''])
      expect((await runCli(['render', 'cube', '--frames', n, '--json'])).code, `--frames ${n}`).toBe(1);
    const bad = await runCli(['render', 'cube', '--frames', '0']);
    expect(bad.err).toMatch(/^icg: --frames must be a whole number from 1 to 10000/);
    expect(bad.out).toBe('');
    expect((await runCli(['render', 'cube', '--frames', '10000', '--size', '4x4', '--json'])).code).toBe(0);
    expect((await runCli(['render', 'cube', '--json'])).code).toBe(2);
  });
});
