import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseObj, meshToObj, MAX_OBJ_BYTES } from '../../../src/formats/obj.ts';
import { CUBE_OBJ } from '../../../src/geometry/bodies.ts';

const ok = (text: string) => {
  const r = parseObj(text);
  if (!r.ok) throw new Error(`line ${r.line}: ${r.error}`);
  return r;
};
const err = (text: string) => {
  const r = parseObj(text);
  if (r.ok) throw new Error('expected an error');
  return r;
};
const tri = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';

describe('parseObj', () => {
  it("reads the assignment's cube: 8 vertices, 12 faces, zero-based indices", () => {
    const r = ok(CUBE_OBJ);
    expect(r.mesh.vertices.length / 3).toBe(8);
    expect(r.mesh.faces.length / 3).toBe(12);
    expect(Array.from(r.mesh.faces.slice(0, 3))).toEqual([0, 2, 1]); // f 1 3 2
    expect(Array.from(r.mesh.vertices.slice(9, 12))).toEqual([1, 0, 1]); // 4th v
    expect(r.warnings).toEqual([]);
  });
  it('accepts i, i/j, i/j/k, i//k and negative indices', () => {
    for (const f of ['f 1 2 3', 'f 1/1 2/2 3/3', 'f 1/1/1 2/2/2 3/3/3', 'f 1//1 2//2 3//3', 'f -3 -2 -1', 'f -3/1 2//5 3/1/1'])
      expect(Array.from(ok(tri + f).mesh.faces)).toEqual([0, 1, 2]);
  });
  it('negative indices count back from the vertices read so far', () => {
    const r = ok(tri + 'f -3 -2 -1\nv 1 1 0\nf -3 -1 -2');
    expect(Array.from(r.mesh.faces)).toEqual([0, 1, 2, 1, 2, 3].slice(0, 3).concat([1, 3, 2]));
  });
  it('triangulates a polygon as a fan from its first vertex', () => {
    const r = ok('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5');
    expect(Array.from(r.mesh.faces)).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4]);
  });
  it('accepts CRLF, comments, blanks, w and ignored statements', () => {
    const text =
      '# hi\r\n\r\nmtllib a.mtl\r\no thing\r\ng g1\r\ns off\r\nusemtl red\r\nv 0 0 0 1\r\nv 1 0 0   # trailing\r\nvt 0 0\r\nvn 0 0 1\r\nv 0 1 0\r\n  f 1 2 3\r\n';
    const r = ok(text);
    expect(Array.from(r.mesh.faces)).toEqual([0, 1, 2]);
    expect(r.mesh.vertices.length).toBe(9);
  });
  it('reads exponents, signs and leading dots exactly as Number does', () => {
    const r = ok('v 1e-3 -2.5E+2 .5\nv +3 -0.0 123456789.123456789\nv 1e300 4.9e-324 0.1\nf 1 2 3');
    // eslint-disable-next-line no-loss-of-precision -- the file's digits, as written, beyond a double's
    expect(Array.from(r.mesh.vertices)).toEqual([1e-3, -250, 0.5, 3, -0, 123456789.123456789, 1e300, 4.9e-324, 0.1]);
  });
  it('warns about unsupported statements instead of dropping them silently', () => {
    const r = ok(tri + 'l 1 2\nl 2 3\nf 1 2 3');
    expect(r.warnings.join()).toMatch(/2 "l" statements ignored \(first on line 4\)/);
  });
  const cases: [string, number, RegExp][] = [
    [tri + 'f 1 2 x', 4, /face vertex 3/],
    [tri + 'f 1 2 4', 4, /out of range/],
    [tri + 'f 0 1 2', 4, /index 0/],
    [tri + 'f -4 1 2', 4, /before the first vertex/],
    [tri + 'f 1 2', 4, /at least 3 vertices/],
    ['v 0 0 zz\n', 1, /not a finite number/],
    ['v 0 0\nf 1 1 1', 1, /needs x y z/],
    ['v 0 0 0x10\n', 1, /not a finite number/],
    ['v 0 0 Infinity\n', 1, /not a finite number/],
    [tri, 3, /no faces/],
    ['', 1, /no faces/],
    [tri + 'hello 1 2\n', 4, /unknown statement "hello"/],
    [tri + 'f 1/x 2 3', 4, /malformed texture or normal/],
  ];
  it.each(cases)('rejects %j at line %i', (text, line, re) => {
    const r = err(text);
    expect(r.line).toBe(line);
    expect(r.error).toMatch(re);
  });
  it('refuses a file over the size limit', () => {
    const text = tri + 'f 1 2 3\n';
    expect(parseObj(text, text.length).ok).toBe(true);
    const r = parseObj(text, text.length - 1);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/too large.*limit is \d+ bytes/);
    expect(MAX_OBJ_BYTES).toBeGreaterThan(50 * 1048576); // the benchmark's 50 MB file fits
  });
  it('property: random valid meshes round-trip through meshToObj', () => {
    const coord = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e12, max: 1e12 });
    fc.assert(
      fc.property(fc.array(fc.tuple(coord, coord, coord), { minLength: 3, maxLength: 30 }), fc.nat(), (verts, seed) => {
        const n = verts.length;
        const faces: number[] = [];
        for (let i = 0; i < 1 + (seed % 20); i++) faces.push((seed + i) % n, (seed * 7 + i * 3 + 1) % n, (seed * 13 + i * 5 + 2) % n);
        const mesh = { vertices: Float64Array.from(verts.flat()), faces: Uint32Array.from(faces) };
        const r = ok(meshToObj(mesh, 'round trip'));
        expect(Array.from(r.mesh.vertices)).toEqual(Array.from(mesh.vertices));
        expect(Array.from(r.mesh.faces)).toEqual(faces);
      }),
      { numRuns: 200 },
    );
  });
  it('property: random text never throws and never returns a partial mesh', () => {
    const piece = fc.constantFrom('v', 'f', 'vn', '#', ' ', '\n', '\r\n', '/', '//', '-', '1', '2', '3', '0', '.', 'e', '9', 'x', 'l', 'g');
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc.array(piece, { maxLength: 60 }).map((a) => a.join('')),
        ),
        (text) => {
          const r = parseObj(text);
          if (r.ok) {
            const V = r.mesh.vertices.length / 3;
            expect(r.mesh.faces.length).toBeGreaterThan(0);
            for (const i of r.mesh.faces) expect(i).toBeLessThan(V);
            for (const x of r.mesh.vertices) expect(Number.isFinite(x)).toBe(true);
          } else {
            expect(r.line).toBeGreaterThanOrEqual(0);
            expect(r.error.length).toBeGreaterThan(0);
          }
        },
      ),
      { numRuns: 1000 },
    );
  });
  it('property: every accepted face form, polygons, comments, CRLF and ignored lines give the same mesh', () => {
    const coord = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 });
    const face = (n: number) => fc.array(fc.nat({ max: n - 1 }), { minLength: 3, maxLength: 6 });
    const form = fc.constantFrom('i', 'i/j', 'i/j/k', 'i//k', '-i', '-i/j', '-i//k');
    fc.assert(
      fc.property(
        fc
          .array(fc.tuple(coord, coord, coord), { minLength: 3, maxLength: 12 })
          .chain((verts) =>
            fc.tuple(
              fc.constant(verts),
              fc.array(fc.tuple(face(verts.length), fc.array(form, { minLength: 6, maxLength: 6 })), { minLength: 1, maxLength: 8 }),
              fc.boolean(),
              fc.array(
                fc.constantFrom('# note', '', 'vn 0 0 1', 'vt 0.5 0.5', 'g part', 'o obj', 's 1', 'usemtl m', 'mtllib a.mtl', '   '),
                { maxLength: 6 },
              ),
            ),
          ),
        ([verts, faces, crlf, noise]) => {
          const V = verts.length;
          const num = (x: number) => (Object.is(x, -0) ? '-0' : String(x));
          const lines: string[] = [noise[0] ?? '# header'];
          verts.forEach((p, i) => {
            lines.push(`v ${p.map(num).join(i % 2 ? '  ' : ' ')}${i % 3 ? '' : ' # c'}`);
            if (noise[i % (noise.length || 1)]) lines.push(noise[i % noise.length]);
          });
          const expected: number[] = [];
          for (const [idx, forms] of faces) {
            const toks = idx.map((i, k) => {
              const f = forms[k % forms.length];
              const n = f.startsWith('-') ? String(i - V) : String(i + 1);
              return f.replace(/^-?i/, n).replace('j', '1').replace('k', '2');
            });
            lines.push(`f ${toks.join(' ')}`);
            for (let k = 1; k + 1 < idx.length; k++) expected.push(idx[0], idx[k], idx[k + 1]);
          }
          const r = ok(lines.join(crlf ? '\r\n' : '\n'));
          expect(Array.from(r.mesh.vertices)).toEqual(verts.flat());
          expect(Array.from(r.mesh.faces)).toEqual(expected);
        },
      ),
      { numRuns: 300 },
    );
  });
});
