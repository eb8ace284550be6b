// icg project (and lab 1's --json) at the edges: what an 80-digit oracle found.
import { describe, it, expect } from 'vitest';
import { runCli, runCliJson, expectClose } from '../../test-utils.ts';
import { viewTransform, matrixRows } from '../../../src/view/transform.ts';

const project = (eye: string, gaze: string, points: string, ...more: string[]) =>
  runCliJson(['project', '--eye', eye, '--gaze', gaze, '--points', points, '--json', ...more]);

describe('icg project at the edges', () => {
  it('an eye 3e-12 and one 1e-11 off the vertical give the same picture (no turn between them)', async () => {
    const a = await project('3e-12,0,3', '0,0,0', '0,1,0 1,0,0');
    const b = await project('1e-11,0,3', '0,0,0', '0,1,0 1,0,0');
    expectClose(a.projected, b.projected, 1e-10);
  });
  it('eye and gaze 1e-12 apart, or at the 1e-100 scale, are two points, not "the same point"', async () => {
    const a = await project('0.500000000001,0.25,1', '0.5,0.25,1', '0.5,0.25,1 0.5,0.25,0');
    expect(a.H).toBe(0.500000000001 - 0.5);
    expect(a.projected[0]).toEqual([0, 0]);
    const b = await project('1e-100,2e-100,3e-100', '0,0,0', '0,0,0');
    expect(b.projected).toEqual([[0, 0]]);
    expect(b.H).toBeCloseTo(Math.sqrt(14) * 1e-100, 112);
    const same = await runCli(['project', '--eye', '1e-100,0,0', '--gaze', '1e-100,0,0', '--points', '0,0,0']);
    expect([same.code, same.err]).toEqual([1, expect.stringMatching(/^icg: the eye and the gaze are the same point/)]);
  });
  it('the plain output at the 1e-100 scale shows H and T as they are, not as 0', async () => {
    const r = await runCli(['project', '--eye', '1e-100,2e-100,3e-100', '--gaze', '0,0,0', '--points', '0,0,0 1e-100,0,0']);
    expect(r.out).toMatch(/^H = 3\.741657387e-100$/m);
    expect(r.out).toMatch(/\[ +0 +0 +3\.7416574e-100 +1 \]/); // T's translation row, (0 0 H)
    expect(r.out).toMatch(/1: 0 0\n +2: -9\.6322928e-101 -3\.8615078e-101/);
  });
  it("a point exactly in the eye's plane is null in the JSON and named in the plain output", async () => {
    const j = await project('-3,0,4', '-2,5,0', '20,-15,-9 -2,5,0');
    expect(j.projected[0]).toBeNull();
    expectClose(j.projected[1], [0, 0], 1e-15);
    const r = await runCli(['project', '--eye', '-3,0,4', '--gaze', '-2,5,0', '--points', '20,-15,-9 -4,0,4']);
    expect(r.out).toMatch(/1: in the eye's plane\n.*2: behind the eye/);
  });
  it('--json carries the doubles unrounded: T1 of --steps, T and P as viewTransform gives them', async () => {
    const eye = [0, -173383.00005585025, 1];
    const s = await runCliJson(['project', '--eye', eye.join(','), '--gaze', '0,0,0', '--points', '0,0,0', '--steps', '--json']);
    expect(s.stages[0].matrix[3]).toEqual([0, 173383.00005585025, -1, 1]);
    const v = viewTransform(eye, [0, 0, 0]);
    if (!v.ok) throw new Error(v.error);
    expect(s.stages[5].matrix[2][3]).toBe(1 / v.H);
    const j = await project(eye.join(','), '0,0,0', '0,0,0');
    expect(j.T).toEqual(matrixRows(v.T).map((r) => r.map((x) => x + 0)));
    expect(j.T[3][2]).not.toBe(Math.round(j.T[3][2]));
  });
});

describe("lab 1's --json carries the doubles unrounded", () => {
  it('solve: x = 1.0000000001 stays 1.0000000001', async () => {
    const j = await runCliJson(['solve', '1', '0', '0', '1.0000000001', '0', '1', '0', '2', '0', '0', '1', '3', '--json']);
    expect(j.solution).toEqual([1.0000000001, 2, 3]);
  });
  it('barycentric: a coordinate 1e-10 off a whole number keeps its digits', async () => {
    const j = await runCliJson(['barycentric', '0', '0', '0', '1', '0', '0', '0', '1', '0', '1e-10', '0', '0', '--json']);
    expect(j.t).toEqual([1 - 1e-10, 1e-10, 0]);
  });
});
