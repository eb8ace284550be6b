import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseScene, parsePointList, DEFAULT_SCENE } from '../../../src/formats/scene.ts';

describe('scene and point-list format', () => {
  it('reads the default scene of 5.3', () => {
    const s = parseScene(DEFAULT_SCENE);
    expect(s.ok && [s.eye, s.gaze, s.points.length]).toEqual([[1, 1, 3], [0, 0, 0], 4]);
  });
  it('v lines and bare x y z lines, commas, comments, CRLF; body NAME in scenes', () => {
    const r = parsePointList('# c\r\nv 1 2 3\r\n4,5,6 # trailing\r\n\r\n  -1e-1 .5 +2\r\n');
    expect(r.ok && r.points).toEqual([
      [1, 2, 3],
      [4, 5, 6],
      [-0.1, 0.5, 2],
    ]);
    const s = parseScene('eye 0 0 5\ngaze 0 0 0\nbody torus\n');
    expect(s.ok && s.body).toBe('torus');
  });
  it('errors name the line', () => {
    const cases: [string, number, RegExp][] = [
      ['v 1 2\n', 1, /needs 3 coordinates/],
      ['v 1 2 3\nv 1 x 3', 2, /"x" is not a number/],
      ['eye 1 1 1\neye 2 2 2', 2, /second "eye"/],
      ['v 1 2 3\nfoo 1', 2, /unknown statement "foo"/],
      ['v 1 2 3\nv 1 1e308 3', 2, /1e308 is beyond ±1e6/],
      ['v 1 2 3\nv 1 -1000000.5 3', 2, /beyond ±1e6/],
      ['body cube', 1, /unknown statement "body"/], // not in point lists
    ];
    for (const [t, line, re] of cases) {
      const r = parsePointList(t);
      expect(r.ok).toBe(false);
      if (!r.ok) expect([r.line, r.error]).toEqual([line, expect.stringMatching(re)]);
    }
    const noEye = parseScene('gaze 0 0 0\nv 0 0 0');
    expect(!noEye.ok && noEye.error).toMatch(/no "eye/);
    const far = parseScene('eye 1 1 1e308\ngaze 0 0 0\nv 0 0 0');
    expect(!far.ok && [far.line, far.error]).toEqual([1, 'eye: 1e308 is beyond ±1e6']);
    const farPlain = parseScene('1 1 3\n0 0 -2e6\n0 0 0');
    expect(!farPlain.ok && [farPlain.line, farPlain.error]).toEqual([2, 'the gaze: -2e6 is beyond ±1e6']);
    expect(parseScene('eye 1e6 -1e6 1e6\ngaze 0 0 0\nv 0 0 0').ok).toBe(true);
    const nothing = parseScene('eye 1 1 1\ngaze 0 0 0');
    expect(!nothing.ok && nothing.error).toMatch(/neither polygon vertices/);
  });
  it('property: random points round-trip; random text never throws', () => {
    const c = fc.double({ noNaN: true, min: -1e6, max: 1e6 }); // coordinates are kept within ±1e6
    fc.assert(
      fc.property(fc.array(fc.tuple(c, c, c), { maxLength: 20 }), (pts) => {
        const text = pts.map((p) => 'v ' + p.map((x) => (Object.is(x, -0) ? '-0' : String(x))).join(' ')).join('\n');
        const r = parsePointList(text);
        expect(r.ok && r.points).toEqual(pts);
      }),
    );
    for (const t of [',', ' , ,', '#,', 'v ,,,']) expect(typeof parseScene(t).ok).toBe('boolean');
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc
            .array(fc.constantFrom('eye', 'gaze', 'v', 'body', ',', ' ', '\n', '1', '-', '.', 'e', '#', 'x'), { maxLength: 30 })
            .map((a) => a.join('')),
        ),
        (t) => {
          const r = parseScene(t);
          expect(typeof r.ok).toBe('boolean');
        },
      ),
      { numRuns: 2000 },
    );
  });
  it("plain numbers as 5.3 reads them: the eye, the gaze, then the polygon's vertices, one x y z a line", () => {
    const s = parseScene('1 1 3\n0 0 0\n-0.5 -0.5 0\n0.5, -0.5, 0   # a comment\n\n0.5 0.5 0\r\n-0.5 0.5 0\n');
    expect(s.ok && [s.eye, s.gaze, s.points]).toEqual([
      [1, 1, 3],
      [0, 0, 0],
      [
        [-0.5, -0.5, 0],
        [0.5, -0.5, 0],
        [0.5, 0.5, 0],
        [-0.5, 0.5, 0],
      ],
    ]);
    // with the number of vertices on the first line, as many lab programs write it
    const c = parseScene('3\n2 -3 1\n0 0 0.5\n0 0 0\n1 0 0\n0 1 1\n');
    expect(c.ok && [c.eye, c.gaze, c.points.length]).toEqual([[2, -3, 1], [0, 0, 0.5], 3]);
  });
  it('plain numbers: errors name the line and say which formats are understood', () => {
    const cases: [string, number, RegExp][] = [
      ['1 1 3\n0 0 0\n', 2, /no polygon vertices/],
      ['1 1 3\n0 0\n1 0 0\n', 2, /the gaze needs 3 coordinates/],
      ['1 1 3\n0 0 0\n1 0 x\n', 3, /"x" is not a number/],
      ['4\n1 1 3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n', 6, /first line says 4 vertices, the file has 3/],
      ['1 1 3\n0 0 0\n1 0 0\n7\n', 4, /3 coordinates/],
    ];
    for (const [t, line, re] of cases) {
      const r = parseScene(t);
      expect(r.ok, t).toBe(false);
      if (!r.ok) expect([r.line, r.error], t).toEqual([line, expect.stringMatching(re)]);
    }
    for (const t of ['gaze 0 0 0\nv 0 0 0', 'v 0 0 0\nv 1 0 0\nv 0 1 0', '']) {
      const r = parseScene(t);
      expect(!r.ok && r.error, t).toMatch(/plain numbers/);
      expect(!r.ok && r.error, t).toMatch(/eye x y z/);
    }
  });
});
