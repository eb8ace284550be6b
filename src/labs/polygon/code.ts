// Lab 3's functions for the "Your code" panel: edges (3.1), insidePolygon (3.3) and fillPolygon
// (3.4), each on the page's polygon (and its test point V); "Show this case" puts a case's polygon
// and point on the page, and fillPolygon takes a pasted list of pixels "x y", one a line.
import type { Json } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { withSpecs } from '../../app/your-code/hooks.ts';
import type { Point } from '../../raster/polygon.ts';
import { parsePixels } from '../../check/printed.ts';
import { analysis } from './model.ts';
import { WIDTH, HEIGHT, type PolyKit } from './params.ts';

const inCanvas = (x: number, y: number) => Number.isInteger(x) && Number.isInteger(y) && x >= 0 && y >= 0 && x < WIDTH && y < HEIGHT;

export function polygonCode(kit: PolyKit): CodeHooks[] {
  const p = kit.p;
  const polygon = (): Point[] | string =>
    !p.closed || p.pts.length < 3 ? 'Close a polygon of at least 3 vertices on the page first.' : p.pts.map(([x, y]) => [x, y] as Point);
  /** A case's polygon (and V) on the page, as a link would put it; a point off the canvas is said in a notice. */
  const show = (pts: Json, x?: Json, y?: Json) => {
    const list = (Array.isArray(pts) ? pts : []).filter((q): q is [number, number] => Array.isArray(q) && q.length === 2);
    const off = list.some(([a, b]) => !inCanvas(a, b));
    kit.notice('code-case', null);
    kit.notice('code-case-v', null);
    p.pts = list.map(([a, b]) => [a, b] as Point);
    p.closed = p.pts.length >= 3;
    p.step = -1;
    p.fill = true;
    if (typeof x === 'number' && typeof y === 'number') {
      if (inCanvas(x, y)) [p.tx, p.ty] = [x, y];
      else kit.notice('code-case-v', `The case's point (${x}, ${y}) is off the canvas; V stays at (${p.tx}, ${p.ty}).`, 'warn');
    }
    if (off) kit.notice('code-case', 'A vertex of this case is off the canvas: the page shows it, but a link will not keep it.', 'warn');
    kit.refresh(true);
    kit.changed();
  };
  return withSpecs([
    [
      'edges',
      {
        current: () => {
          const pts = polygon();
          return typeof pts === 'string' ? pts : [pts.map((q) => [...q])];
        },
        show: (input) => show(input[0]),
      },
    ],
    [
      'insidePolygon',
      {
        current: () => {
          const pts = polygon();
          return typeof pts === 'string' ? pts : [pts.map((q) => [...q]), p.tx, p.ty];
        },
        show: (input) => show(input[0], input[1], input[2]),
      },
    ],
    [
      'fillPolygon',
      {
        current: () => {
          const pts = polygon();
          if (typeof pts === 'string') return pts;
          if (analysis(p)?.convex === false) return 'The polygon on the page is not convex: fillPolygon takes a convex polygon (3.4).';
          return [pts.map((q) => [...q])];
        },
        show: (input) => show(input[0]),
        paste: {
          hint: 'Paste the pixels your program filled for the polygon on the page, "x y" one a line.',
          parse: parsePixels, // as lab 2's
        },
      },
    ],
  ]);
}
