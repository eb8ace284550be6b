import { describe, it, expect } from 'vitest';
import { mat4 } from 'gl-matrix';
import { runCli, expectClose, tempFolder } from '../../test-utils.ts';

const { path } = tempFolder('icg-project-', {
  'scene.txt': '# a triangle\neye 1 1 3\ngaze 0 0 0\nv 0 0 0\nv 1 0 0\n0 0 1\n',
  'bad-scene.txt': 'eye 1 1 3\ngaze 0 0\nv 0 0 0\n',
});

describe('icg project', () => {
  it("the assignment's setting: T, P and H, projected points by 5.9", async () => {
    const r = await runCli(['project', '--eye', '1,1,3', '--gaze', '0,0,0', '--points', '0,0,0 1,0,0 0,0,1', '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect(j.H).toBeCloseTo(Math.sqrt(11), 12);
    const gl = Array.from(mat4.lookAt(mat4.create(), [1, 1, 3], [0, 0, 0], [0, 0, 1]));
    expectClose(
      j.T.flat().map((x: number, i: number) => (i % 4 === 2 ? -x : x)),
      gl,
      1e-6,
    );
    expectClose(j.P, [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 0, 1 / Math.sqrt(11)],
      [0, 0, 0, 0],
    ]);
    expectClose(j.projected, [
      [0, 0],
      [-11 / (10 * Math.SQRT2), -33 / (10 * Math.sqrt(22))],
      [0, Math.sqrt(22) / 8],
    ]);
  });
  it('points behind the eye are null', async () => {
    const j = JSON.parse((await runCli(['project', '--eye', '0,0,5', '--gaze', '0,0,0', '--points', '0,0,6 1,1,5 0,0,-1', '--json'])).out);
    expect(j.projected[0]).toBeNull();
    expect(j.projected[1]).toBeNull();
    expect(j.projected[2]).not.toBeNull();
  });
  it('a point exactly at the eye is null, whatever the rounding of T', async () => {
    for (const eye of ['3,-2,1.5', '0.698,-1.682,0.708', '-4.79,-1.354,3.048']) {
      const r = await runCli(['project', '--eye', eye, '--gaze', '0,0,0', '--points', `${eye} 0,0,0`, '--json']);
      expect(r.code, r.err).toBe(0);
      const [atEye, gaze] = JSON.parse(r.out).projected;
      expect(atEye).toBeNull();
      expectClose(gaze, [0, 0], 1e-15); // the gaze, with the rounding of T (the JSON is unrounded)
    }
  });
  it('a scene file gives the eye, the gaze and the points', async () => {
    const a = JSON.parse((await runCli(['project', path('scene.txt'), '--json'])).out);
    const b = JSON.parse((await runCli(['project', '--eye', '1,1,3', '--gaze', '0,0,0', '--points', '0,0,0 1,0,0 0,0,1', '--json'])).out);
    expect(a).toEqual(b);
  });
  it('a body by name: one projected point per vertex', async () => {
    const j = JSON.parse((await runCli(['project', 'cube', '--eye', '3,2,4', '--gaze', '0.5,0.5,0.5', '--json'])).out);
    expect(j.projected).toHaveLength(8);
  });
  it('errors: eye on the gaze, a malformed scene line, missing --eye', async () => {
    const same = await runCli(['project', '--eye', '1,1,1', '--gaze', '1,1,1', '--points', '0,0,0']);
    expect([same.code, same.out, same.err]).toEqual([1, '', expect.stringMatching(/^icg: the eye and the gaze are the same point/)]);
    const f = path('bad-scene.txt');
    const bad = await runCli(['project', f]);
    expect([bad.code, bad.err]).toEqual([1, `icg: ${f}:2: gaze needs 3 coordinates x y z, this one has 2\n`]);
    expect((await runCli(['project', '--points', '0,0,0'])).code).toBe(2);
  });
});
