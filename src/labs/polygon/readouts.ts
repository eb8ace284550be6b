// The readouts beside the canvas: orientation (3.2), shape, the point test (3.3), WebGL's
// differing pixels, the edge table, and the walk's line under the step buttons.
import { testPoint, pointMessage, orientationMessage } from '../../raster/polygon.ts';
import { h, clear } from '../../ui/dom.ts';
import type { Params } from './params.ts';
import { analysis, stepText } from './model.ts';
import type { Comparison } from './picture.ts';
import { edgeTable } from './table.ts';

export interface Readouts {
  el: HTMLElement[];
  /** The walk's line, shown in the controls. */
  step: HTMLElement;
  show(p: Params, cmp: Comparison): void;
}

const repeats = (n: number) => (n ? `${n} repeated vertex${n > 1 ? 'es were' : ' was'} ignored.` : '');

export function readouts(): Readouts {
  const orientation = h('p', { id: 'poly-orientation' }),
    shape = h('p', { id: 'poly-shape' }),
    test = h('p', { id: 'poly-test', class: 'result' }),
    diff = h('div', { id: 'poly-diff' }),
    table = h('div', {}),
    step = h('span', { id: 'poly-step', class: 'mono', style: 'font-size:13px' });
  const say = (el: HTMLElement, text: string, cls?: string) => {
    el.textContent = text;
    if (cls !== undefined) el.className = cls;
  };
  const show = (p: Params, cmp: Comparison) => {
    const a = analysis(p);
    showDiff(diff, cmp);
    clear(table);
    shape.className = '';
    step.textContent = stepText(p);
    if (!a) {
      const n = p.pts.length;
      const open = p.closed ? '' : 'The polygon is open: it is filled once it is closed.';
      say(
        orientation,
        n === 0 ? 'No vertices yet: click in the canvas to add V0.' : `${n} ${n === 1 ? 'vertex' : 'vertices'} so far. ${open}`,
      );
      say(
        shape,
        n >= 3
          ? 'Close it by clicking V0, double-clicking, pressing Enter or the Close button.'
          : 'A polygon needs at least three vertices.',
      );
      say(test, 'The point test runs when the polygon is closed.');
      test.classList.add('bad');
      return;
    }
    if (a.shape === 'too-few' || a.shape === 'collinear') {
      say(orientation, repeats(a.dropped));
      say(shape, `Degenerate polygon: ${a.reason}. It is drawn in outline only, not filled or tested.`, 'disagree');
    } else {
      say(orientation, orientationMessage(a) + (a.dropped ? ` ${repeats(a.dropped)}` : ''));
      const why = `The polygon is ${a.reason}. It is drawn in outline only, not filled or tested as a convex polygon.`;
      say(shape, a.convex ? 'The polygon is convex.' : why, a.convex ? 'agree' : 'disagree');
    }
    // a region of its own in the Tab order: where the table is wider than the page, the keys scroll it
    table.append(
      h('div', { style: 'overflow-x:auto;max-width:100%', tabindex: 0, role: 'region', 'aria-label': 'the edge table' }, edgeTable(a)),
    );
    if (a.convex) {
      const r = testPoint(a.edges, p.tx, p.ty);
      say(test, `V = (${p.tx}, ${p.ty}): ${pointMessage(r)}`);
      test.classList.toggle('bad', r === 'outside');
    } else {
      say(test, 'No point test: the polygon is not convex.');
      test.classList.add('bad');
    }
  };
  return { el: [orientation, shape, test, diff, table], step, show };
}

function showDiff(out: HTMLElement, { count, pixels }: Comparison): void {
  clear(out);
  if (count === undefined) return;
  if (count === null) {
    out.append(h('p', { class: 'muted', text: 'WebGL2 is not available, so there is no comparison.' }));
    return;
  }
  if (count === 'waiting') {
    out.append(
      h('p', { class: 'muted', text: 'Pixels where WebGL’s triangle fan differs from our fill: counted when the pointer rests.' }),
    );
    return;
  }
  out.append(
    h('p', {}, 'Pixels where WebGL’s triangle fan differs from our fill: ', h('strong', { id: 'poly-diff-count', text: String(count) })),
  );
  if (count > 0) {
    const first = pixels.slice(0, 8).map(([x, y]) => `(${x},${y})`);
    out.append(h('p', { class: 'muted', style: 'font-size:13px', text: `first: ${first.join(' ')}` }));
  }
}
