// Lab 3's link parameters: the canvas size, the vertex list (the field's and the link's text), the
// test point, the click mode, the view, the scanline walk and the point test's walk.
import type { Point } from '../../raster/polygon.ts';
import { parseNumberList } from '../../formats/numlist.ts';
import type { Schema, Values } from '../../formats/params.ts';
import type { Kit } from '../../app/page-kit.ts';

export const WIDTH = 360,
  HEIGHT = 380;
/**
 * The most vertices the page takes (clicks, keys, the field, a link, a file). Set by what stays
 * readable (a table row per edge, every vertex in the link, ≤ 64 × 8 characters), far below what
 * would slow a redraw (bench/polygon-limits.bench.ts: 0.03 ms at 64, 32 ms at 2000 vertices).
 */
export const MAX_VERTICES = 64;
export const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];

/** "x,y x,y …" or a flat comma list; whole numbers inside the canvas; null when not that. */
export function parseVertexList(text: string): Point[] | null {
  const v = parseNumberList(text);
  if (!v || v.length % 2 || v.length / 2 > MAX_VERTICES) return null;
  const out: Point[] = [];
  for (let i = 0; i < v.length; i += 2) {
    const x = v[i],
      y = v[i + 1];
    if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= WIDTH || y >= HEIGHT) return null;
    out.push([x, y]);
  }
  return out;
}
export const formatVertices = (pts: readonly Point[], sep = ',') => pts.map(([x, y]) => `${x},${y}`).join(sep);
/** Where a vertex may be, for the field's and the link's messages. */
export const VERTEX_BOUNDS = `0 ≤ x < ${WIDTH}, 0 ≤ y < ${HEIGHT} (at most ${MAX_VERTICES})`;

export const schema = {
  pts: {
    type: 'custom',
    default: EXAMPLE.map((p) => [p[0], p[1]] as Point),
    parse: (t: string) => (t.trim() === '' ? [] : parseVertexList(t)),
    format: (v: Point[]) => formatVertices(v),
    explain: () => `cannot be read (a polygon in a link is whole-number vertices x,y with ${VERTEX_BOUNDS})`,
  },
  closed: { type: 'bool', default: true },
  tx: { type: 'number', default: 150, min: 0, max: WIDTH - 1, int: true },
  ty: { type: 'number', default: 200, min: 0, max: HEIGHT - 1, int: true },
  mode: { type: 'enum', default: 'vertex', options: ['vertex', 'test'] },
  fill: { type: 'bool', default: true },
  view: { type: 'enum', default: 'ours', options: ['ours', 'overlay'] },
  step: { type: 'number', default: -1, min: -1, max: HEIGHT - 1, int: true },
  /** The point test's walk (3.3): the edge b_i it stands on, -1 when not walking. */
  tstep: { type: 'number', default: -1, min: -1, max: MAX_VERTICES - 1, int: true },
  zoom: { type: 'number', default: 2, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
} satisfies Schema;
export type Params = Values<typeof schema>;
export type PolyKit = Kit<typeof schema>;
