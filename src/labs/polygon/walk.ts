// Lab 3's scanline walk on the kit's step-through control set: step i is the scanline y_min + i
// (the link's `step`); for the current scanline every edge's intersection x_i = (−b_i·y − c_i) / a_i
// with it and whether it counts for L (a left edge, step 13) or D (a right edge, step 14), or is
// skipped (horizontal, step 11), with the edge that gives L and the one that gives D marked.
import { scanlineRange } from '../../raster/polygon-fill.ts';
import { scanlineCrossings, type Crossing } from '../../raster/polygon-trace.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear } from '../../ui/dom.ts';
import { stepThrough, type StepThrough } from '../../app/step-through.ts';
import type { Params, PolyKit } from './params.ts';
import { analysis, stepText, type Edits } from './model.ts';

/** The walk's range [y0, y1] (inclusive), or null when there is nothing to walk (open or not convex). */
export function walkRange(p: Params): [number, number] | null {
  const a = analysis(p);
  if (!a?.convex) return null;
  const r = scanlineRange(a.vertices);
  return r[1] >= r[0] ? r : null;
}

/** Steps 11–14 of 3.4 on scanline y: each edge's intersection and its kind (none while the polygon is open or not convex). */
export function crossings(p: Params, y: number): Crossing[] {
  const a = analysis(p);
  return a?.convex ? scanlineCrossings(a.edges, y) : [];
}

export function crossingText(c: Crossing): string {
  if (c.x === null) return `b${c.edge}: horizontal, skipped (step 11)`;
  const role = c.kind === 'L' ? 'left edge → L (step 13)' : 'right edge → D (step 14)';
  return `b${c.edge}: x = ${formatNumber(c.x, 4)}, ${role}${c.wins ? (c.kind === 'L' ? ', the largest: L' : ', the smallest: D') : ''}`;
}

export interface Walk {
  st: StepThrough;
  /** The list of the current scanline's edge intersections (under the walk's line). */
  edges: HTMLElement;
  /** Shows the link's step in the controls and the list (after each drawing). */
  show(): void;
}

export function scanlineWalk(kit: PolyKit, edit: Edits, stepLine: HTMLElement, hint: HTMLElement): Walk {
  const p = kit.p;
  const edges = h('ul', { id: 'poly-step-edges', class: 'mono step-edges', style: 'font-size:12px;margin:4px 0;padding-left:18px' });
  const st = stepThrough(kit, {
    id: 'poly-step',
    label: 'scanlines',
    unit: 'scanline',
    titles: { prev: 'previous scanline', next: 'next scanline (starts at y_min)', all: 'fill every scanline' },
    idleText: '',
    count: () => {
      const r = walkRange(p);
      return r ? r[1] - r[0] + 1 : 0;
    },
    show: (i) => {
      const r = walkRange(p);
      if (i < 0 || !r) edit.allScanlines();
      else {
        p.step = r[0] + i;
        kit.changed({ live: st.playing }); // Play's steps are saved at the kit's live rate
      }
      return { sentence: sentence(p) };
    },
    extra: [stepLine, hint],
  });
  const show = () => {
    const r = walkRange(p);
    st.sync(r && p.step >= 0 ? p.step - r[0] : -1, () => sentence(p)); // a link's or the canvas keys' scanline is read too
    clear(edges);
    if (r && p.step >= 0)
      for (const c of crossings(p, p.step)) edges.append(h('li', { class: c.wins ? 'wins' : '', text: crossingText(c) }));
    edges.style.display = edges.childElementCount ? '' : 'none';
  };
  return { st, edges, show };
}

/** What the live region reads for the walk's scanline: the page's line and the edges that give L and D. */
function sentence(p: Params): string {
  const base = stepText(p);
  if (p.step < 0) return base;
  const win = crossings(p, p.step).filter((c) => c.wins);
  return win.length ? `${base}; ${win.map((c) => `${c.kind} from edge b${c.edge}`).join(', ')}` : base;
}
