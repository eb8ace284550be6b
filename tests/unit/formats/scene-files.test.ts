// The scene reader (#/projection) and the point-list reader (#/bezier) fed mutated valid files:
// never a throw; a result is either finite points or an error naming a line of the file. The
// files the pages save read back exactly (save → open is the identity).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseScene, parsePointList, formatScene, formatPointFile, pointsOf, DEFAULT_SCENE } from '../../../src/formats/scene.ts';

const POINTS_FILE = '# path\nv 3 0 1\nv 0 3 2\n-3, 0, 1   # a bare x y z line\n\nv 1e-3 -2.5 +4\n';
const SCENE_BODY = 'eye 3 -2 1.5\ngaze 0 0 0\nbody torus\n';

/** One edit of a text: delete, insert, replace or duplicate a slice, swap lines, or a nasty token. */
const nastyTok = fc.constantFrom(
  'NaN',
  'Infinity',
  '1e999',
  '-',
  '.',
  'e5',
  '#',
  '\r',
  '\n',
  '\u0000',
  ',',
  '  ',
  'v',
  'eye',
  'gaze',
  'body',
  'body cube',
  '١',
  '0x1',
  '1e',
  '--1',
  '\t',
);
type Edit = { at: number; len: number; kind: number; tok: string };
const edit = fc.record({
  at: fc.nat(),
  len: fc.nat({ max: 8 }),
  kind: fc.nat({ max: 4 }),
  tok: fc.oneof(nastyTok, fc.string({ maxLength: 6 })),
});
function mutate(text: string, edits: Edit[]): string {
  let s = text;
  for (const e of edits) {
    const at = s.length ? e.at % (s.length + 1) : 0;
    if (e.kind === 0) s = s.slice(0, at) + s.slice(at + e.len);
    else if (e.kind === 1) s = s.slice(0, at) + e.tok + s.slice(at);
    else if (e.kind === 2) s = s.slice(0, at) + e.tok + s.slice(at + e.len);
    else if (e.kind === 3) s = s.slice(0, at) + s.slice(at, at + e.len * 3) + s.slice(at);
    else {
      const l = s.split('\n');
      if (l.length > 1) {
        const i = e.at % (l.length - 1);
        [l[i], l[i + 1]] = [l[i + 1], l[i]];
      }
      s = l.join('\n');
    }
  }
  return s;
}
const lineCount = (t: string) => Math.max(1, t.split(/\r?\n|\r/).length);
const finite = (pts: number[][]) => pts.every((p) => p.length === 3 && p.every(Number.isFinite));

describe('parsePointList on mutated point-list files', () => {
  it('property: never throws; points are finite triples, or the error names a line of the file', () => {
    fc.assert(
      fc.property(fc.constantFrom(POINTS_FILE, DEFAULT_SCENE), fc.array(edit, { minLength: 1, maxLength: 6 }), (base, edits) => {
        const t = mutate(base, edits);
        const r = parsePointList(t);
        if (r.ok) expect(finite(r.points)).toBe(true);
        else {
          expect(r.line).toBeGreaterThanOrEqual(1);
          expect(r.line).toBeLessThanOrEqual(lineCount(t));
          expect(r.error.length).toBeGreaterThan(0);
          expect(r.error).not.toMatch(/\[object |: undefined/);
        }
      }),
      { numRuns: 2000 },
    );
  });
  it('property: the file #/bezier saves reads back to the same points, exactly', () => {
    const coord = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 });
    fc.assert(
      fc.property(fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 100 }), (pts) => {
        const r = parsePointList(formatPointFile(pts));
        expect(r.ok).toBe(true);
        if (r.ok) expect(r.points).toEqual(pts.map((p) => p.map((x) => x + 0)));
      }),
    );
  });
  it('a broken line is named', () => {
    expect(parsePointList('v 1 2 3\nv 1 2\n')).toMatchObject({ ok: false, line: 2 });
  });
});

describe('parseScene on mutated scene files', () => {
  it('property: never throws; a scene has finite eye, gaze and points, or the error names a line', () => {
    fc.assert(
      fc.property(fc.constantFrom(DEFAULT_SCENE, SCENE_BODY), fc.array(edit, { minLength: 1, maxLength: 6 }), (base, edits) => {
        const t = mutate(base, edits);
        const r = parseScene(t);
        if (r.ok) {
          expect(r.eye.every(Number.isFinite) && r.gaze.every(Number.isFinite)).toBe(true);
          expect(finite(r.points)).toBe(true);
          expect(r.points.length > 0 || r.body !== undefined).toBe(true);
        } else {
          expect(r.line).toBeGreaterThanOrEqual(1);
          expect(r.line).toBeLessThanOrEqual(lineCount(t));
          expect(r.error.length).toBeGreaterThan(0);
        }
      }),
      { numRuns: 2000 },
    );
  });
  it('property: the scene #/projection saves reads back exactly (polygon, or a bundled body)', () => {
    const coord = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 });
    const v3 = fc.tuple(coord, coord, coord);
    fc.assert(
      fc.property(
        v3,
        v3,
        fc.array(v3, { minLength: 3, maxLength: 50 }),
        fc.option(fc.constantFrom('cube', 'torus', 'bunny'), { nil: undefined }),
        fc.option(fc.string({ maxLength: 30 }), { nil: undefined }),
        (eye, gaze, pts, body, comment) => {
          const r = parseScene(formatScene(eye, gaze, pts, body, comment));
          expect(r.ok).toBe(true);
          if (!r.ok) return;
          const z = (v: number[]) => v.map((x) => x + 0);
          expect(r.eye).toEqual(z(eye));
          expect(r.gaze).toEqual(z(gaze));
          expect(r.points).toEqual(pts.map(z));
          expect(r.body).toBe(body);
        },
      ),
    );
  });
  it('pointsOf splits the flat polygon of the link', () => {
    expect(pointsOf([1, 2, 3, 4, 5, 6])).toEqual([
      [1, 2, 3],
      [4, 5, 6],
    ]);
  });
});
