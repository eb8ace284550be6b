import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { parseVertexFile, formatVertexFile, MAX_LINE_LENGTH } from '../../../src/formats/vertex-file.ts';
import { WIDTH, HEIGHT, MAX_VERTICES, EXAMPLE } from '../../../src/labs/polygon/page.ts';

const LIM = { width: WIDTH, height: HEIGHT, maxVertices: MAX_VERTICES };
const point = fc.tuple(fc.integer({ min: 0, max: WIDTH - 1 }), fc.integer({ min: 0, max: HEIGHT - 1 }));

describe('polygon vertex file', () => {
  it('reads the assignment example with comments, commas, CRLF, a BOM and a test point', () => {
    const text = '\uFEFF# lab 3\r\n50 200\r\n150,350   # V1\r\n\r\n  300\t150\r\n100 50\r\nT 150 200\r\n';
    const r = parseVertexFile(text, LIM);
    expect(r).toEqual({ ok: true, pts: EXAMPLE, closed: true, test: [150, 200] });
  });
  it('"open" keeps the polygon open; fewer than three vertices are never closed', () => {
    expect(parseVertexFile('1 1\n2 2\n3 1\nopen\n', LIM)).toMatchObject({ ok: true, closed: false });
    expect(parseVertexFile('1 1\n2 2\n', LIM)).toMatchObject({
      ok: true,
      closed: false,
      pts: [
        [1, 1],
        [2, 2],
      ],
    });
  });
  it('names the first bad line and what is wrong with it', () => {
    const cases: [string, number, RegExp][] = [
      ['50 200\n150 abc\n', 2, /y = "abc" is not a number/],
      ['50 200\n\n# c\n1 2 3\n', 4, /expected two numbers/],
      ['10 10\n12.5 3\n', 2, /x = 12.5 is not a whole number/],
      [`10 10\n${WIDTH} 3\n`, 2, /outside the canvas \(0 … 359\)/],
      ['10 10\n3 -1\n', 2, /y = -1 is outside/],
      ['T 1 1\nT 2 2\n', 2, /second test point/],
      ['T\n', 1, /needs the test point/],
      ['1 1\nopen now\n', 2, /stands alone/],
      ['1 1\n1e999 2\n', 2, /too large/],
      ['# nothing\n\n', 3, /no vertices/],
      [`1 1\n${'7'.repeat(MAX_LINE_LENGTH + 1)}\n`, 2, /longer than/],
      [Array.from({ length: MAX_VERTICES + 1 }, (_, i) => `${i} 0`).join('\n'), MAX_VERTICES + 1, /more than 64 vertices/],
    ];
    for (const [text, line, msg] of cases) {
      const r = parseVertexFile(text, LIM);
      expect(r.ok, text).toBe(false);
      if (!r.ok) {
        expect(r.line, text).toBe(line);
        expect(r.message, text).toMatch(msg);
      }
    }
  });
  // The layout the assignment's programs read (3.6, steps 1, 2 and 6).
  it('reads the assignment layout: the vertex count n on the first line, n lines "x y", then V', () => {
    expect(parseVertexFile('4\n50 200\n150 350\n300 150\n100 50\n150 200\n', LIM)).toEqual({
      ok: true,
      pts: EXAMPLE,
      closed: true,
      test: [150, 200],
    });
    expect(parseVertexFile('4\r\n50 200\r\n150 350\r\n300 150\r\n100 50\r\n', LIM)).toEqual({
      ok: true,
      pts: EXAMPLE,
      closed: true,
      test: null,
    });
    expect(parseVertexFile('# lab 3\n  3  # n\n1 1\n2 5\n6,1\nT 2 2\nopen\n', LIM)).toEqual({
      ok: true,
      pts: [
        [1, 1],
        [2, 5],
        [6, 1],
      ],
      closed: false,
      test: [2, 2],
    });
  });
  it('in the assignment layout, names a count that does not match the vertices that follow', () => {
    const cases: [string, number, RegExp][] = [
      ['5\n50 200\n150 350\n300 150\n100 50\n', 6, /the vertex count on line 1 is 5, but only 4 vertices follow/],
      [
        '3\n1 1\n2 2\n3 1\n4 4\n5 5\n',
        6,
        /line 1 counts 3 vertices; after them one "x y" is the test point V \(line 5\), so this line is one too many/,
      ],
      ['3\n1 1\n2 2\n3 1\n4 4\nT 5 5\n', 6, /second test point/],
      ['0\n1 1\n', 1, /the vertex count 0 is not 1 … 64/],
      ['65\n1 1\n', 1, /the vertex count 65 is not 1 … 64/],
      ['2.5\n1 1\n2 2\n', 1, /the vertex count 2\.5 is not a whole number/],
      ['3\n1 1\n7\n2 2\n', 3, /expected two numbers "x y", found 1 item .*a vertex count is read only on the first line/],
    ];
    for (const [text, line, msg] of cases) {
      const r = parseVertexFile(text, LIM);
      expect(r.ok, text).toBe(false);
      if (!r.ok) {
        expect(r.line, text).toBe(line);
        expect(r.message, text).toMatch(msg);
      }
    }
  });
  it('a line in neither layout says which layouts are understood', () => {
    for (const text of ['1 2 3\n', '50 200\n150\n', 'polygon\n']) {
      const r = parseVertexFile(text, LIM);
      expect(r.ok, text).toBe(false);
      if (!r.ok)
        expect(r.message, text).toMatch(
          /understood: one vertex "x y" per line .*or the assignment's: the vertex count n on the first line, then n lines "x y"/,
        );
    }
  });
  it('property: format → parse gives the same polygon and test point back', () => {
    fc.assert(
      fc.property(fc.array(point, { maxLength: MAX_VERTICES }), fc.boolean(), fc.option(point, { nil: null }), (pts, closedWish, test) => {
        const closed = closedWish && pts.length >= 3;
        if (pts.length === 0 && !test) return;
        const r = parseVertexFile(formatVertexFile({ pts, closed, test }), LIM);
        expect(r).toEqual({ ok: true, pts, closed, test });
      }),
    );
  });
  it('property: any text gives a result or a line-numbered message, never a throw, NaN or a point off the canvas', () => {
    const junk = fc.oneof(
      fc.string({ maxLength: 300 }),
      fc
        .array(
          fc.oneof(
            fc.constantFrom(
              '1 2',
              '#x',
              'T 3 4',
              'open',
              '',
              '-0 0',
              '1e2 1',
              '0x10 1',
              'NaN 1',
              'Infinity 2',
              '3,4,',
              ' 5 ; 6 ',
              '\r',
              '1.0 2',
            ),
            fc.string({ maxLength: 8 }),
          ),
          { maxLength: 80 },
        )
        .map((a) => a.join('\n')),
    );
    fc.assert(
      fc.property(junk, (text) => {
        const r = parseVertexFile(text, LIM);
        const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/).length;
        if (!r.ok) {
          expect(Number.isInteger(r.line) && r.line >= 1 && r.line <= lines).toBe(true);
          expect(r.message.length).toBeGreaterThan(0);
          return;
        }
        expect(r.pts.length).toBeLessThanOrEqual(MAX_VERTICES);
        for (const [x, y] of [...r.pts, ...(r.test ? [r.test] : [])]) {
          expect(Number.isInteger(x) && Number.isInteger(y)).toBe(true);
          expect(x >= 0 && x < WIDTH && y >= 0 && y < HEIGHT).toBe(true);
        }
        expect(r.closed).toBe(r.closed && r.pts.length >= 3);
      }),
      { numRuns: 2000 },
    );
  });
  it('property: corrupting one vertex line of a good file is reported at exactly that line', () => {
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 1, maxLength: 20 }),
        fc.nat(),
        fc.constantFrom('x', '1.5', '-3', '99999', '1 2 3', ''),
        (pts, k, bad) => {
          const lines = formatVertexFile({ pts, closed: false, test: null }).split('\n');
          const first = lines.findIndex((l) => /^\d/.test(l));
          const i = first + (k % pts.length);
          lines[i] = bad === '' ? `${bad}` : `${pts[k % pts.length][0]} ${bad}`;
          const r = parseVertexFile(lines.join('\n'), LIM);
          if (bad === '') {
            expect(r.ok || (!r.ok && /no vertices/.test(r.message))).toBe(true);
            return;
          }
          expect(r.ok).toBe(false);
          if (!r.ok) expect(r.line).toBe(i + 1);
        },
      ),
    );
  });
});
