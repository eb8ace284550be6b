// The body's facts beside the drawing: its counts in the status line, and a table of its box,
// closedness, winding (and what "orient faces consistently" turned), convexity and volume.
import type { Body } from '../../geometry/body.ts';
import type { Orientation } from '../../geometry/orient.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear } from '../../ui/dom.ts';

const v3 = (v: readonly number[]) => `(${v.map((x) => formatNumber(x, 5)).join(', ')})`;
const yes = (x: boolean) => (x ? 'yes' : 'no');

/** How the faces are wound, and what was done about it. */
function windingText(b: Body, o: Orientation | null): string {
  if (o)
    return `not consistently wound in the file; ${o.flipped} ${o.flipped === 1 ? 'face was' : 'faces were'} turned to agree with their neighbours${o.closedComponents ? ', outward by the sign of the volume' : ''}${b.consistent ? '' : ' (some edges still disagree: an edge of more than two faces, or a twist like a Möbius strip)'}; the planes below are of the turned faces`;
  if (!b.consistent)
    return 'the faces are not consistently wound, so the normals cannot be oriented (tick "orient faces consistently" to turn them)';
  if (b.flipped)
    return 'the faces were wound clockwise seen from outside (normals inward); they were reversed, so the normals now point outward';
  return 'counter-clockwise seen from outside: the normals point outward';
}

export function renderFacts(status: HTMLElement, facts: HTMLElement, b: Body, o: Orientation | null): void {
  status.textContent = `${b.name}: ${b.vertexCount} vertices, ${b.faceCount} faces (triangles), ${b.edges.length / 2} edges`;
  const rows: [string, string][] = [
    ['min', v3(b.min)],
    ['max', v3(b.max)],
    ['centre', v3(b.centre)],
    ['size', v3(b.size)],
    ['closed', yes(b.closed) + (b.closed ? '' : ' (some edges belong to one face only: the surface has holes)')],
    ['winding', windingText(b, o)],
    ['convex', yes(b.convex) + (b.convex ? ': the test 4.12/4.13 applies' : ': points are tested by ray casting (section 4.8)')],
    ['signed volume', formatNumber(b.volume, 6)],
  ];
  clear(facts);
  facts.append(
    h(
      'table',
      { class: 'facts' },
      ...rows.map(([k, v]) => h('tr', { 'data-key': k }, h('td', { class: 'muted', text: k }), h('td', { text: v }))),
    ),
  );
}
