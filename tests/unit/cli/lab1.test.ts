import { describe, it, expect } from 'vitest';
import { execFileSync, spawnSync } from 'node:child_process';
import { runCli, expectClose } from '../../test-utils.ts';

describe('icg vectors', () => {
  it('--json prints the assignment 1.4.1 results with matrices as arrays of rows', async () => {
    const r = await runCli(['vectors', '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect(Object.keys(j)).toEqual(['v1', 's', 'v2', 'v3', 'v4', 'M1', 'M2', 'M3']);
    expect(j.v1).toEqual([1, 7, -5]);
    expect(j.s).toBe(32);
    expect(j.v2).toEqual([38, -14, -12]);
    expectClose(
      j.v3,
      [38, -14, -12].map((x) => x / Math.hypot(38, 14, 12)),
    );
    expect(j.M1).toEqual([
      [0, 4, 0],
      [7, -1, 10],
      [0, 4, 4],
    ]);
    expect(j.M2).toEqual([
      [-6, 22, 3],
      [-9, 29, 0],
      [3, 17, -18],
    ]);
    expectClose(j.M3, [
      [31 / 12, 5 / 4, 2 / 3],
      [5 / 3, 1, 1 / 3],
      [14 / 3, 2, 1 / 3],
    ]);
  });
  it('prints text without --json', async () => {
    const r = await runCli(['vectors']);
    expect(r.out).toMatch(/^v1 = \(1, 7, -5\)$/m);
    expect(r.out).toMatch(/^s {2}= 32$/m);
  });
  it('refuses arguments', async () => {
    const r = await runCli(['vectors', 'x']);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
  });
});

describe('icg solve', () => {
  it('prints [x y z] = [1 2 3] like the assignment', async () => {
    const r = await runCli(['solve', ...'1 1 1 6 -1 -2 1 -2 2 1 3 13'.split(' ')]);
    expect(r).toMatchObject({ code: 0, out: '[x y z] = [1 2 3]\n', err: '' });
  });
  it('--json gives the solution', async () => {
    const r = await runCli(['solve', '--json', ...'2 0 0 1 0 4 0 1 0 0 8 1'.split(' ')]);
    expect(JSON.parse(r.out)).toEqual({ solution: [0.5, 0.25, 0.125] });
  });
  for (const [why, args, msg] of [
    ['a singular system with no solution', '1 1 1 6 1 1 1 7 2 1 3 13', /no solution/],
    ['a singular system with infinitely many', '1 1 1 6 2 2 2 12 3 3 3 18', /infinitely many/],
    ['the wrong count', '1 2 3', /expected 12 numbers, got 3/],
    ['a non-number', '1 1 1 6 -1 -2 1 -2 2 1 3 x', /#12 must be a number, not "x"/],
  ] as const) {
    it(`${why}: exit 1, one line on stderr, nothing on stdout`, async () => {
      const r = await runCli(['solve', ...args.split(' ')]);
      expect(r.code).toBe(1);
      expect(r.out).toBe('');
      expect(r.err).toMatch(msg);
      expect(r.err.trim().split('\n')).toHaveLength(1);
      expect(r.err).toMatch(/^icg: /);
    });
  }
  it('a usage mistake exits 2 with the usage', async () => {
    const r = await runCli(['solve', '--frobnicate']);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/usage: icg solve/);
  });
});

describe('icg barycentric', () => {
  it('--json gives t', async () => {
    const r = await runCli(['barycentric', '--json', ...'1 0 0 0 1 0 0 0 1 0.2 0.3 0.5'.split(' ')]);
    expectClose(JSON.parse(r.out).t, [0.2, 0.3, 0.5]);
  });
  it('a vertex at the origin uses the row-replacement fallback', async () => {
    const r = await runCli(['barycentric', '--json', ...'0 0 0 4 0 0 0 4 0 1 1 0'.split(' ')]);
    expectClose(JSON.parse(r.out).t, [0.5, 0.25, 0.25]);
  });
  it('a degenerate triangle exits 1', async () => {
    const r = await runCli(['barycentric', ...'0 0 0 1 1 1 2 2 2 0 0 0'.split(' ')]);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/^icg: the triangle is degenerate/);
  });
});

describe('icg as a process (npx icg)', () => {
  it('runs through bin/icg.js with no build step', () => {
    const out = execFileSync('node', ['bin/icg.js', 'solve', ...'1 1 1 6 -1 -2 1 -2 2 1 3 13'.split(' ')], { encoding: 'utf8' });
    expect(out).toBe('[x y z] = [1 2 3]\n');
  });
  it('exit codes: 1 for bad input, 2 for an unknown command; no stack trace', () => {
    const bad = spawnSync('node', ['bin/icg.js', 'solve', '1'], { encoding: 'utf8' });
    expect(bad.status).toBe(1);
    expect(bad.stdout).toBe('');
    expect(bad.stderr).not.toMatch(/\bat .*\.ts:\d+/);
    const unknown = spawnSync('node', ['bin/icg.js', 'nope'], { encoding: 'utf8' });
    expect(unknown.status).toBe(2);
    expect(unknown.stderr).toMatch(/unknown command "nope"/);
  });
});
