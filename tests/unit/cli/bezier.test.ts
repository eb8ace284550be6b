import { describe, it, expect } from 'vitest';
import { runCli, expectClose, tempFolder } from '../../test-utils.ts';
import { bernstein } from '../../../src/geometry/bezier.ts';

const { file, path } = tempFolder('icg-bezier-');

const cubic = [
  [0, 0, 0],
  [1, 2, 0],
  [3, 3, 1],
  [4, 0, 0],
];
const arg = cubic.map((p) => p.join(',')).join(' ');

describe('icg bezier', () => {
  it('prints {"curve": [...]} for t = 0, 0.01, …, 1 by default: 101 points, the ends are the end control points', async () => {
    const r = await runCli(['bezier', '--points', arg, '--json']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const j = JSON.parse(r.out);
    expect(Object.keys(j)).toEqual(['curve']);
    expect(j.curve.length).toBe(101);
    expect(j.curve[0]).toEqual(cubic[0]);
    expect(j.curve[100]).toEqual(cubic[3]);
    // t = 0.37 by the cubic's weight functions of the assignment.
    const t = 0.37;
    const want = [0, 1, 2].map((c) => cubic.reduce((s, p, i) => s + p[c] * bernstein(i, 3, t), 0));
    expectClose(j.curve[37], want, 1e-12);
  });

  it('takes --step (t = 1 once, also when 1 is no multiple of it), 2D points with z = 0 and each --method', async () => {
    const outs = [];
    for (const m of ['bernstein', 'weights', 'casteljau']) {
      const r = await runCli(['bezier', '--points', '0,0 2,4 4,0', '--step', '0.3', '--method', m, '--json']);
      expect(r.code).toBe(0);
      outs.push(JSON.parse(r.out).curve);
    }
    expect(outs[0].length).toBe(5);
    expectClose(outs[0][1], [4 * 0.3, 2 * 0.3 * 0.7 * 4, 0], 1e-12); // x = 4t, y = 2t(1-t)·4
    expect(outs[0][4]).toEqual([4, 0, 0]);
    expectClose(outs[1], outs[0], 1e-12);
    expectClose(outs[2], outs[0], 1e-12);
  });

  it('prints a table of t x y z without --json', async () => {
    const r = await runCli(['bezier', '--points', '0,0,0 1,1,1', '--step', '0.5']);
    expect(r.code).toBe(0);
    expect(r.out.trim().split('\n').slice(1)).toEqual(['0 0 0 0', '0.5 0.5 0.5 0.5', '1 1 1 1']);
  });

  it.each([
    [['--points', '1,2,3'], /at least two control points/],
    [['--points', ''], /at least two control points/],
    [['--points', '1,2,3 4,5,6', '--step', '0'], /step/],
    [['--points', '1,2,3 4,5,6', '--step', '1.5'], /step/],
    [['--points', '1,2,3 4,5,6', '--step', 'abc'], /step/],
    [['--points', '1,2,3 4,5,6', '--step', '1e-320'], /step/],
    [['--points', '1,2,3 4,x,6'], /point 2/],
    [['--points', '1,2,3,4 4,5,6'], /point 1/],
    [['--points', '1,2 4,5', '--method', 'magic'], /method/],
  ])('bad input %j exits 1 with one line on stderr and nothing on stdout', async (args, msg) => {
    const r = await runCli(['bezier', ...args, '--json']);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err.trim().split('\n').length).toBe(1);
    expect(r.err).toMatch(/^icg: /);
    expect(r.err).toMatch(msg);
  });

  it('reads the control points from a point-list file (x y z or v x y z lines, # comments)', async () => {
    const f = file('cubic.txt', '# a cubic\nv 0 0 0\n1 2 0   # bare x y z\n\nv 3,3,1\r\nv 4 0 0\n');
    const a = await runCli(['bezier', '--file', f, '--json']);
    const b = await runCli(['bezier', '--points', arg, '--json']);
    expect(a.code).toBe(0);
    expect(a.out).toBe(b.out);
  });

  it('a malformed file line exits 1 naming the file and the line', async () => {
    const f = file('bad.txt', 'v 0 0 0\nv 1 1 1\nv 1 oops 2\n');
    const r = await runCli(['bezier', '--file', f]);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err.trim()).toMatch(new RegExp(`^icg: ${f.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}:3: `));
    const one = await runCli(['bezier', '--file', file('one.txt', 'v 1 2 3\n')]);
    expect(one.code).toBe(1);
    expect(one.err).toMatch(/at least two control points/);
    const missing = await runCli(['bezier', '--file', path('nope.txt')]);
    expect(missing.code).toBe(1);
  });

  it('without --points it is a usage mistake (exit 2)', async () => {
    const r = await runCli(['bezier']);
    expect(r.code).toBe(2);
    expect(r.out).toBe('');
  });
});
