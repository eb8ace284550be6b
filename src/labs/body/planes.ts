// The plane equations of the faces (step 2 of 4.10), a page of PAGE_ROWS at a time, each with
// VR_i at the test point V: negative (green) below the plane, positive (red) above, zero in it.
import type { Body } from '../../geometry/body.ts';
import { planeSide } from '../../geometry/inside.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear, button } from '../../ui/dom.ts';

const PAGE_ROWS = 25;

const NOTE =
  'Indices as in the file (from 1); A B C D by step 2 of 4.10, normals outward. VR_i = A x + B y + C z + D at V: negative (green) below the plane, positive (red) above.';

/**
 * Fills `box` with page `page` of the table (clamped to the body's pages); `turn(±1)` asks for the next or previous page.
 * `current` ≥ 0: that face's row is highlighted (the step-through's plane) and the table shows its page.
 */
export function renderPlanes(
  box: HTMLElement,
  b: Body,
  v: readonly number[],
  page: number,
  turn: (by: number) => void,
  current = -1,
): number {
  const pages = Math.max(1, Math.ceil(b.faceCount / PAGE_ROWS));
  if (current >= 0 && current < b.faceCount) page = Math.floor(current / PAGE_ROWS);
  page = Math.min(page, pages - 1);
  const first = page * PAGE_ROWS;
  const last = Math.min(b.faceCount, first + PAGE_ROWS);
  const t = h(
    'table',
    { class: 'data planes' },
    h('tr', {}, ...['face', 'vertices', 'A', 'B', 'C', 'D', 'VR_i at V'].map((x) => h('th', { text: x }))),
  );
  for (let f = first; f < last; f++) {
    const row = planeRow(b, f, v);
    if (f === current) {
      row.classList.add('current');
      row.setAttribute('aria-current', 'step');
    }
    t.append(row);
  }
  const nav = h(
    'div',
    { class: 'row' },
    button('◀ previous', () => turn(-1), { disabled: page === 0, class: 'small', id: 'planes-prev' }),
    h('span', { class: 'muted', id: 'planes-page', text: `faces ${first + 1}–${last} of ${b.faceCount} (page ${page + 1} of ${pages})` }),
    button('next ▶', () => turn(1), { disabled: page >= pages - 1, class: 'small', id: 'planes-next' }),
  );
  clear(box);
  box.append(h('p', { class: 'muted', text: NOTE }), nav, t);
  return page;
}

function planeRow(b: Body, f: number, v: readonly number[]): HTMLElement {
  const [A, B, C, D] = b.planes.subarray(f * 4, f * 4 + 4);
  const { vr, sign } = planeSide(b, f, v); // the signs the point test decides by
  return h(
    'tr',
    {},
    h('td', { text: String(f + 1) }),
    h('td', { text: `${b.faces[f * 3] + 1} ${b.faces[f * 3 + 1] + 1} ${b.faces[f * 3 + 2] + 1}` }),
    ...[A, B, C, D].map((x) => h('td', { text: formatNumber(x, 6) })),
    h('td', { class: sign > 0 ? 'pos' : sign < 0 ? 'neg' : 'zero', text: formatNumber(vr, 6) }),
  );
}
