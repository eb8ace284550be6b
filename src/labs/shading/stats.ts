// The numbers of lab 7 under the images: the body, the rear faces each test removes (7.1, 4.9,
// 7.3) and whether they agree, the minimax rectangle, the frame time and the WebGL difference.
import type { Body } from '../../geometry/body.ts';
import type { Orientation } from '../../geometry/orient.ts';
import type { DiffResult } from '../../raster/diff.ts';
import type { SceneStats } from '../../shading/render.ts';
import { h } from '../../ui/dom.ts';

export function statsPanel() {
  const cell = (id: string) => h('td', { id, text: '–' });
  const c = {
    body: cell('stat-body'),
    angle: cell('rear-angle'),
    plane: cell('rear-plane'),
    projection: cell('rear-projection'),
    agree: cell('rear-agree'),
    drawn: cell('stat-drawn'),
    pixels: cell('stat-pixels'),
    minimax: cell('stat-minimax'),
    ms: cell('stat-ms'),
    diff: cell('diff-share'),
  };
  const row = (label: string, td: HTMLTableCellElement) => h('tr', {}, h('td', { class: 'muted', text: label }), td);
  const element = h(
    'section',
    { class: 'panel', id: 'shading-stats' },
    h('h2', { text: 'What was drawn' }),
    h(
      'table',
      { class: 'stats' },
      row('body', c.body),
      row('rear faces by the angle of N and O − centre (7.1)', c.angle),
      row('rear faces by the side of the plane the eye is on (4.9)', c.plane),
      row('rear faces by the orientation of the projection (7.3)', c.projection),
      row('the three tests', c.agree),
      row('faces drawn', c.drawn),
      row('pixels painted (with overdraw)', c.pixels),
      row('minimax rectangle (7.1)', c.minimax),
      row('our frame time', c.ms),
      row('WebGL differs by more than 2/255 on', c.diff),
    ),
  );
  return {
    element,
    /** `o`: how the faces were oriented for display, when the file's were not consistently wound. */
    setBody(label: string, b: Body, o: Orientation | null = null, fileConsistent = b.consistent) {
      c.body.textContent = `${label}: ${b.vertexCount} vertices, ${b.faceCount} triangles${windingNote(b, o, fileConsistent)}`;
    },
    update(st: SceneStats, ms: number, diff: DiffResult | null, glError: string | null) {
      if (!st.ok) {
        for (const k of ['angle', 'plane', 'projection', 'agree', 'drawn', 'pixels', 'minimax', 'diff'] as const) c[k].textContent = '–';
        return;
      }
      const r = st.rear;
      const pct = (n: number) => `${((100 * n) / Math.max(1, r.faces)).toFixed(1)} %`;
      c.angle.textContent = `${r.angle} of ${r.faces} (${pct(r.angle)})`;
      c.plane.textContent = `${r.plane}`;
      c.projection.textContent = `${r.projection}`;
      c.agree.textContent = r.disagree === 0 ? 'agree on every face' : `differ on ${r.disagree} faces seen (almost) edge-on`;
      c.drawn.textContent = `${st.drawn}`;
      c.pixels.textContent = `${st.pixels}`;
      const m = st.minimax;
      c.minimax.textContent = !m
        ? 'outside the image: nothing drawn'
        : !st.bounded
          ? 'the whole image (a vertex is behind the near plane)'
          : `x ${m.x0}…${m.x1}, y ${m.y0}…${m.y1} (${(((m.x1 - m.x0 + 1) * (m.y1 - m.y0 + 1) * 100) / (st.viewport.width * st.viewport.height)).toFixed(0)} % of the image)`;
      c.ms.textContent = `${ms.toFixed(1)} ms`;
      if (glError) {
        c.diff.textContent = glError;
        c.diff.removeAttribute('data-share');
      } else if (diff) {
        c.diff.textContent = `${diff.count} pixels, ${(100 * diff.share).toFixed(3)} % of the image (largest difference ${diff.maxDelta}/255)`;
        c.diff.dataset.share = String(diff.share);
      } else {
        c.diff.textContent = 'comparison off';
        c.diff.removeAttribute('data-share');
      }
    },
  };
}

/** What the stats say about the winding: nothing for a consistent file, else what orienting did (or could not do). */
function windingNote(b: Body, o: Orientation | null, fileConsistent: boolean): string {
  if (fileConsistent) return '';
  if (!o)
    return ' (not consistently wound: back-face removal is unreliable, faces go missing; tick "orient faces" to turn them consistently for display)';
  const turned = `not consistently wound in the file: ${o.flipped} ${o.flipped === 1 ? 'face' : 'faces'} turned to agree with ${o.flipped === 1 ? 'its' : 'their'} neighbours${o.closedComponents > 0 ? ' and point outward' : ''}, for display; untick "orient faces" for the file's own winding`;
  if (b.consistent) return ` (${turned})`;
  const why = [
    o.nonManifoldEdges ? `${o.nonManifoldEdges} ${o.nonManifoldEdges === 1 ? 'edge belongs' : 'edges belong'} to more than two faces` : '',
    o.nonOrientable ? 'part of the surface has a twist (like a Möbius strip) that no winding fits' : '',
  ]
    .filter(Boolean)
    .join(' and ');
  return ` (${turned}; still not consistent everywhere: ${why || 'some faces could not be matched'}, so back-face removal stays unreliable there)`;
}
