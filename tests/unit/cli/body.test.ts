import { describe, it, expect } from 'vitest';
import { runCli, expectClose, tempFolder } from '../../test-utils.ts';
import { CUBE_OBJ } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { parseObj } from '../../../src/formats/obj.ts';
import { createBody } from '../../../src/geometry/body.ts';

const { file, path } = tempFolder('icg-body-', {
  'cube.obj': CUBE_OBJ,
  'inward.obj': CUBE_OBJ.replace(/^f (\d+) (\d+) (\d+)$/gm, 'f $1 $3 $2'),
  'bad.obj': 'v 0 0 0\nv 1 0 0\n# c\nv 0 1 0\nf 1 2 4\n',
});

describe('icg body', () => {
  it("the assignment's cube file: 8 vertices, 12 outward planes in face order, convex, centre inside", async () => {
    const r = await runCli(['body', path('cube.obj'), '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect([j.vertices, j.faces, j.convex, j.test]).toEqual([8, 12, true, 'inside']);
    expect(j.planes).toHaveLength(12);
    expectClose(j.planes[0], [0, -1, 0, 0]); // f 1 3 2 in y = 0
    expectClose(j.planes[2], [1, 0, 0, -1]); // f 3 5 4 in x = 1
  });
  it('the bundled name gives the same as the file', async () => {
    const a = JSON.parse((await runCli(['body', 'cube', '--json'])).out);
    const b = JSON.parse((await runCli(['body', path('cube.obj'), '--json'])).out);
    expect(a.planes).toEqual(b.planes);
  });
  it('an inward-wound file gives the same outward planes and says it was flipped', async () => {
    const j = JSON.parse((await runCli(['body', path('inward.obj'), '--json'])).out);
    expect(j.flipped).toBe(true);
    expectClose(j.planes[0], [0, -1, 0, 0]);
  });
  it('--test: outside, surface; the torus hole is outside by ray casting', async () => {
    expect(JSON.parse((await runCli(['body', 'cube', '--test', '2,0.5,0.5', '--json'])).out).test).toBe('outside');
    expect(JSON.parse((await runCli(['body', 'cube', '--test', '1,0.5,0.5', '--json'])).out).test).toBe('surface');
    const t = JSON.parse((await runCli(['body', 'torus', '--test', '0,0,0', '--json'])).out);
    expect([t.test, t.method, t.convex]).toEqual(['outside', 'ray-casting', false]);
  });
  it('a malformed file exits 1 with FILE:LINE: what is wrong', async () => {
    const f = path('bad.obj');
    const r = await runCli(['body', f]);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err).toBe(`icg: ${f}:5: vertex index 4 is out of range: the file has 3 vertices\n`);
  });
  it('a missing file and a bad --test exit 1; no argument is a usage error', async () => {
    const m = await runCli(['body', path('nope.obj')]);
    expect([m.code, m.err]).toEqual([1, expect.stringMatching(/^icg: .*nope\.obj: no such file \(and not a bundled body: cube/)]);
    expect((await runCli(['body', 'cube', '--test', '1,2'])).code).toBe(1);
    expect((await runCli(['body'])).code).toBe(2);
  });
  it('text output lists the planes and the verdict', async () => {
    const r = await runCli(['body', 'cube', '--test', '0.5,0.5,0.5']);
    expect(r.out).toMatch(/8 vertices, 12 faces/);
    expect(r.out).toMatch(/is inside the body \(test 4\.12\/4\.13\)/);
  });
});

describe('--json planes carry full precision', () => {
  // A small tetrahedron near (1, 1, 1): coefficients ~1e-12 (below tidy's 1e-9) and D within 1e-9 of an integer.
  const small = ['v 1 1 1', 'v 1.000001 1 1', 'v 1 1.000001 1', 'v 1 1 1.000001', 'f 1 3 2', 'f 1 2 4', 'f 1 4 3', 'f 2 3 4', ''].join(
    '\n',
  );
  const exact = (planes: Float64Array) => Array.from(planes, (x) => x + 0); // -0 is written as 0
  it('the planes parsed back from the JSON are the computed doubles, bit for bit', async () => {
    const f = file('small.obj', small);
    const j = JSON.parse((await runCli(['body', f, '--json'])).out);
    const r = parseObj(small);
    if (!r.ok) throw new Error(r.error);
    const b = createBody(r.mesh);
    expect(j.planes.flat()).toEqual(exact(b.planes));
    expect(Math.abs(j.planes[0][0])).toBeLessThan(1e-9); // would have been printed as 0
    expect(j.planes.flat().every((x: number) => x !== 0)).toBe(false); // (the face planes x = 1 etc. have zeros)
  });
  it('the bunny: every plane exact', async () => {
    const j = JSON.parse((await runCli(['body', 'bunny', '--json'])).out);
    expect(j.planes.flat()).toEqual(exact((await loadBundledBody('bunny')).planes));
  });
});
