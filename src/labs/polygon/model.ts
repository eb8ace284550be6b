// What the page knows beyond its parameters and what every input does to them: the analysis of
// the closed polygon (3.1, 3.2), the names of the vertices, the scanline walk (3.4) and the edits
// the mouse, the keys, the buttons and the files share. Each edit ends in one kit.changed().
import { analysePolygon, type Point, type PolygonAnalysis } from '../../raster/polygon.ts';
import { walkScanlines, scanlineRange } from '../../raster/polygon-fill.ts';
import { formatNumber } from '../../math/common.ts';
import { MAX_VERTICES, type Params, type PolyKit } from './params.ts';

export interface StepInfo {
  y: number;
  L: number;
  D: number;
  from: number;
  to: number;
}

let memo: { pts: Point[]; a: PolygonAnalysis | null } | null = null;
/** The closed polygon's analysis (null while it is open), computed once per vertex list. */
export function analysis(p: Params): PolygonAnalysis | null {
  if (!p.closed) return null;
  if (memo?.pts !== p.pts) memo = { pts: p.pts, a: analysePolygon(p.pts) };
  return memo.a;
}

/** The name of the i-th vertex of the list as typed or clicked: V_k of the edge table once the polygon is analysed (after a reversal V0 is the table's V0), the click order while it is open; '' for a dropped repeat. */
export function vertexName(p: Params, i: number): string {
  const a = analysis(p);
  if (!a || a.source.length === 0) return `V${i}`;
  const k = a.source.indexOf(i);
  return k < 0 ? '' : `V${k}`;
}

/** The scanline the walk stands on (null: every scanline filled). A step outside the polygon's rows is dropped. */
export function stepInfo(p: Params): StepInfo | null {
  const a = analysis(p);
  if (!a?.convex || p.step < 0) return null;
  const [y0, y1] = scanlineRange(a.vertices);
  if (p.step < y0 || p.step > y1) {
    p.step = -1;
    return null;
  }
  let s: StepInfo | null = null;
  walkScanlines(a.vertices, (y, from, to, L, D) => {
    if (y === p.step) s = { y, L, D, from, to };
  });
  return s;
}

export function stepText(p: Params): string {
  const a = analysis(p);
  if (!a) return '';
  const s = stepInfo(p);
  if (!a.convex) return 'the fill needs a convex polygon';
  if (!s) return 'all scanlines filled; ▶ walks them one by one from y_min';
  const px = s.from <= s.to ? `pixels x = ${s.from} … ${s.to}` : 'no pixel (L ≥ D)';
  return `y = ${s.y}: L = ${formatNumber(s.L, 4)}, D = ${formatNumber(s.D, 4)} → ${px}`;
}

export type Edits = ReturnType<typeof edits>;

/** The edits of the polygon, the test point and the walk; a vertex list edit leaves both walks. */
export function edits(kit: PolyKit) {
  const p = kit.p;
  const setPolygon = (pts: Point[], closed = p.closed) => {
    p.pts = pts;
    p.closed = closed;
    p.step = p.tstep = -1;
    kit.changed();
  };
  return {
    setPolygon,
    canClose: () => !p.closed && p.pts.length >= 3,
    close(): void {
      if (!p.closed && p.pts.length >= 3) setPolygon(p.pts, true);
    },
    clear: () => setPolygon([], false),
    /** Removes the last vertex and reopens the polygon. */
    undo: () => setPolygon(p.pts.slice(0, -1), false),
    /** Adds a vertex to the open polygon, or says why not. */
    add(x: number, y: number): string | null {
      if (p.closed) return 'closed';
      if (p.pts.length >= MAX_VERTICES) return `At most ${MAX_VERTICES} vertices.`;
      setPolygon([...p.pts, [x, y]]);
      return null;
    },
    /** Moves vertex i; `save` false while a drag is under way (a live change; its end saves). */
    move(i: number, x: number, y: number, save = true): void {
      if (p.pts[i][0] === x && p.pts[i][1] === y) return;
      p.pts = p.pts.map((pt, k) => (k === i ? [x, y] : pt));
      p.step = p.tstep = -1;
      kit.changed({ live: !save });
    },
    test(x: number, y: number): void {
      p.tx = x;
      p.ty = y;
      kit.changed();
    },
    /** One scanline up or down (the first step starts at y_min). */
    step(d: number): void {
      const a = analysis(p);
      if (!a?.convex) return;
      const [y0, y1] = scanlineRange(a.vertices);
      p.step = p.step < 0 ? y0 : Math.max(y0, Math.min(y1, p.step + d));
      p.tstep = -1; // one walk at a time
      kit.changed();
    },
    allScanlines(): void {
      p.step = -1;
      kit.changed();
    },
  };
}
