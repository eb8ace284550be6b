// The edge table of lab 3: coefficients a, b, c of every edge (3.1, step 5 of 3.6), its kind for the
// fill (left / right / horizontal, steps 11–14) and the value of criterion 3.2.
import { formatNumber } from '../../math/common.ts';
import { h } from '../../ui/dom.ts';
import type { PolygonAnalysis } from '../../raster/polygon.ts';

const PAD = 'padding:2px 5px';

export function edgeTable(a: PolygonAnalysis): HTMLTableElement {
  const t = h(
    'table',
    { class: 'data', id: 'poly-edges', style: 'font-size:13px;white-space:nowrap' },
    h('tr', {}, ...['i', 'V_i', 'V_i+1', 'a', 'b', 'c', 'edge', 'V_i+2·b_i'].map((s) => h('th', { text: s, style: PAD }))),
  );
  const n = a.vertices.length;
  a.edges.forEach((e, i) => {
    const p = a.vertices[i],
      q = a.vertices[(i + 1) % n];
    const kind = e[0] < 0 ? 'left' : e[0] > 0 ? 'right' : e[1] < 0 ? 'bottom' : 'top';
    const k = a.criterion[i];
    t.append(
      h(
        'tr',
        { 'data-edge': i },
        h('td', { class: 'label', text: `b${i}`, style: PAD }),
        h('td', { text: `(${formatNumber(p[0])}, ${formatNumber(p[1])})`, style: PAD }),
        h('td', { text: `(${formatNumber(q[0])}, ${formatNumber(q[1])})`, style: PAD }),
        ...e.map((v) => h('td', { class: 'coef', text: formatNumber(v), style: PAD })),
        h('td', { text: kind, style: PAD }),
        h('td', {
          class: k === undefined ? '' : k < 0 ? 'agree' : k > 0 ? 'disagree' : '',
          text: k === undefined ? '' : formatNumber(k),
          style: PAD,
        }),
      ),
    );
  });
  return t;
}
