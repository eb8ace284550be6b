import { describe, it, expect } from 'vitest';
import { decodePng, runCli } from '../../test-utils.ts';
import { edgeCoefficients, coversPixel, type Point } from '../../../src/raster/polygon.ts';

const EX = '50,200 150,350 300,150 100,50';

describe('icg polygon', () => {
  it('--json for the assignment example: clockwise, its edges, inside, spans by the fill rule', async () => {
    const r = await runCli(['polygon', '--points', EX, '--test', '150,200', '--json']);
    expect(r.code).toBe(0);
    const j = JSON.parse(r.out);
    expect(Object.keys(j)).toEqual(['clockwise', 'reversed', 'convex', 'edges', 'test', 'spans']);
    expect(j).toMatchObject({ clockwise: true, reversed: false, convex: true, test: 'inside' });
    const pts: Point[] = [
      [50, 200],
      [150, 350],
      [300, 150],
      [100, 50],
    ];
    expect(j.edges).toEqual(edgeCoefficients(pts));
    // every span is a maximal run of pixels the per-pixel rule covers, one per row
    const rows = new Set<number>();
    for (const [y, a, b] of j.spans) {
      expect(rows.has(y)).toBe(false);
      rows.add(y);
      for (let x = a; x <= b; x++) expect(coversPixel(j.edges, x, y)).toBe(true);
      expect(coversPixel(j.edges, a - 1, y)).toBe(false);
      expect(coversPixel(j.edges, b + 1, y)).toBe(false);
    }
    expect(coversPixel(j.edges, 150, 200)).toBe(true);
    expect(rows.has(200)).toBe(true);
  });

  it('reverses a counter-clockwise list and reports edges for the order used', async () => {
    const j = JSON.parse((await runCli(['polygon', '--points', '100,50 300,150 150,350 50,200', '--test', '10,10', '--json'])).out);
    expect(j).toMatchObject({ clockwise: false, reversed: true, convex: true, test: 'outside' });
    // the input reversed is the assignment's clockwise list, and the edges are its edges
    expect(j.edges).toEqual(
      edgeCoefficients([
        [50, 200],
        [150, 350],
        [300, 150],
        [100, 50],
      ]),
    );
    // edges of the reversed (clockwise) order: every other vertex lies on the inner side
    const verts = [
      [50, 200],
      [100, 50],
      [300, 150],
      [150, 350],
    ];
    for (const e of j.edges) for (const [x, y] of verts) expect(e[0] * x + e[1] * y + e[2]).toBeLessThanOrEqual(0);
  });

  it('says "edge" for a point on a side', async () => {
    const j = JSON.parse((await runCli(['polygon', '--points', EX, '--test', '100,275', '--json'])).out);
    expect(j.test).toBe('edge');
    const t = await runCli(['polygon', '--points', EX, '--test', '150,200']);
    expect(t.out).toMatch(/POINT V IS INSIDE OF POLYGON !/);
  });

  it('degenerate and non-convex input: convex false, no spans, exit 0', async () => {
    for (const pts of ['0,0 5,5', '0,0 1,1 2,2 3,3', '0,0 10,10 20,0 10,4', '']) {
      const r = await runCli(['polygon', '--points', pts, '--test', '1,1', '--json']);
      expect(r.code, pts).toBe(0);
      const j = JSON.parse(r.out);
      expect(j.convex).toBe(false);
      expect(j.spans).toEqual([]);
      expect(j.test).toBeNull();
    }
  });

  it('--out draws the filled polygon in a PNG just large enough', async () => {
    const r = await runCli(['polygon', '--points', '2,2 2,20 30,20 30,2', '--out', 'p.png']);
    expect(r.code).toBe(0);
    const img = decodePng(r.files.get('p.png')!);
    expect([img.width, img.height]).toEqual([31, 21]);
    const at = (x: number, y: number) =>
      Array.from(img.rgba.subarray(((img.height - 1 - y) * img.width + x) * 4, ((img.height - 1 - y) * img.width + x) * 4 + 3));
    expect(at(10, 10)).not.toEqual([255, 255, 255]); // filled
    expect(at(0, 0)).toEqual([255, 255, 255]);
  });

  it('refuses unparseable input with exit 1 and one line', async () => {
    for (const argv of [
      ['polygon', '--points', '1,2 3'],
      ['polygon', '--points', '1,2 a,b'],
      ['polygon', '--points', EX, '--test', '1'],
    ]) {
      const r = await runCli(argv);
      expect(r.code).toBe(1);
      expect(r.out).toBe('');
      expect(r.err).toMatch(/^icg: [^\n]+\n$/);
    }
    expect((await runCli(['polygon'])).code).toBe(2);
  });
});
