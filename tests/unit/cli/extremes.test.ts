// Extreme numbers are refused with a message that names the real problem
// (never NaN or Infinity in the plain output), and models are judged relative to their own size.
import { describe, it, expect, beforeAll } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { CUBE_OBJ } from '../../../src/geometry/bodies.ts';

/** The assignment's cube (coordinates 0 and 1) with every coordinate c mapped by f. */
const cubeMap = (f: (c: number) => number) =>
  CUBE_OBJ.replace(
    /^v (\S+) (\S+) (\S+)$/gm,
    (_l, ...c: string[]) =>
      `v ${c
        .slice(0, 3)
        .map((x) => f(Number(x)))
        .join(' ')}`,
  );
const cube = (scale: number) => cubeMap((c) => c * scale);
const tmp = tempFolder('icg-extremes-');
const file = tmp.path;
beforeAll(() => {
  tmp.file(
    'huge.obj',
    cubeMap((c) => (c ? 1e308 : -1e308)),
  ); // ±1e308: the size overflows
  tmp.file('h200.obj', cube(1e200)); // finite size, planes overflow
  tmp.file('tiny.obj', cube(1e-200)); // the planes underflow to 0
  tmp.file('sub.obj', cube(1e-310)); // subnormal coordinates
  tmp.file('small.obj', cube(1e-12)); // small but computable
});
const noNaN = (s: string) => expect(s).not.toMatch(/NaN|Infinity/);

describe('body and project refuse what overflows, in the plain output too', () => {
  it('body of ±1e308 coordinates: exit 1 naming the size, not "size Infinity" and NaN planes', async () => {
    for (const json of [[], ['--json']]) {
      const r = await runCli(['body', file('huge.obj'), ...json]);
      expect([r.code, r.out]).toEqual([1, '']);
      expect(r.err).toMatch(/^icg: .*huge\.obj: the coordinates are too large/);
      noNaN(r.err);
    }
  });
  it('body of a 1e200 cube (planes overflow) is refused too', async () => {
    const r = await runCli(['body', file('h200.obj')]);
    expect([r.code, r.out]).toEqual([1, '']);
    expect(r.err).toMatch(/too large/);
  });
  it('project with the eye and gaze at ±1e308: exit 1, no all-NaN T', async () => {
    for (const json of [[], ['--json']]) {
      const r = await runCli(['project', '--eye', '1e308,1e308,1e308', '--gaze', '-1e308,-1e308,-1e308', '--points', '0,0,0', ...json]);
      expect([r.code, r.out]).toEqual([1, '']);
      expect(r.err).toMatch(/^icg: .*too large/);
      noNaN(r.err);
    }
  });
  it('project of points whose projection overflows: exit 1', async () => {
    const r = await runCli(['project', '--eye', '1,1,3', '--gaze', '0,0,0', '--points', '-1.7e308,1.7e308,-1.7e308']);
    expect([r.code, r.out]).toEqual([1, '']);
    noNaN(r.err);
  });
});

describe('models judged relative to their size', () => {
  it('body of a 1e-200 cube: exit 1 "too small", not planes 0 0 0 0 and "convex"', async () => {
    const r = await runCli(['body', file('tiny.obj')]);
    expect([r.code, r.out]).toEqual([1, '']);
    expect(r.err).toMatch(/^icg: .*tiny\.obj: the coordinates are too small/);
  });
  it('body of a 1e-12 cube: the text shows its planes and box, not zeros', async () => {
    const r = await runCli(['body', file('small.obj')]);
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/size \(1e-12, 1e-12, 1e-12\)/);
    expect(r.out).toMatch(/1: +0 +-1e-24 +0 +0\n/);
  });
  it.each(['huge.obj', 'sub.obj', 'tiny.obj'])('render of %s: the normalised cube, drawn like the cube itself', async (n) => {
    const ref = JSON.parse((await runCli(['render', 'cube', '--size', '16x16', '--out', 'x.png', '--json'])).out);
    const r = await runCli(['render', file(n), '--size', '16x16', '--out', 'x.png', '--json']);
    expect(r.err).toBe('');
    const j = JSON.parse(r.out);
    expect([j.faces, j.drawn, j.pixels]).toEqual([ref.faces, ref.drawn, ref.pixels]);
  });
  it('render --eye 1e6,1e6,1e6 (allowed) is not blamed on --light, which was not given', async () => {
    const r = await runCli(['render', 'cube', '--eye', '1e6,1e6,1e6', '--size', '8x8', '--out', 'x.png']);
    expect(r.err).not.toMatch(/--light/);
    expect(r.code).toBe(0);
    const l = await runCli(['render', 'cube', '--light', '2e6,0,0', '--size', '8x8', '--out', 'x.png']);
    expect([l.code, l.err]).toEqual([1, 'icg: --light: coordinates must be within ±1e6\n']);
  });
  it('barycentric: overflow and underflow are not "on one line"', async () => {
    const big = await runCli(['barycentric', ...'1e308 0 0 0 1e308 0 0 0 1e308 0 0 0'.split(' ')]);
    expect([big.code, big.err]).toEqual([1, expect.stringMatching(/^icg: the coordinates are too large to compute/)]);
    const tiny = await runCli(['barycentric', ...'1e-300 0 0 0 1e-300 0 0 0 1e-300 0 0 0'.split(' ')]);
    expect([tiny.code, tiny.err]).toEqual([1, expect.stringMatching(/^icg: the coordinates are too small to compute/)]);
    const line = await runCli(['barycentric', ...'0 0 0 1 1 1 2 2 2 0 0 0'.split(' ')]);
    expect(line.err).toMatch(/on one line/);
  });
});
