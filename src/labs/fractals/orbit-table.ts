// The table of lab 8's orbit step-through (orbit.ts): i, z_i (re, im), |z_i| and whether |z_i| ≥ eps,
// up to the current step. Orbits run to m = 1e6 points, so the table keeps a window of the last
// TABLE_ROWS rows (rebuilt per step, never the whole orbit) and says which rows it shows.
import { h, clear } from '../../ui/dom.ts';
import { modulus, outside, type OrbitTrace } from '../../fractal/orbit-trace.ts';
import { numText } from './orbit-text.ts';

const TABLE_ROWS = 100;

/** The window of table rows to show for step `upto` (all of them up to `most`; else the last `most` ending there). */
export function rowWindow(n: number, upto: number, most: number): [number, number] {
  const end = Math.max(0, Math.min(n - 1, upto));
  return [Math.max(0, end - most + 1), end];
}

export interface OrbitTable {
  readonly el: HTMLElement;
  /** Rows up to `upto` (the window ending there); `current` marks that row. */
  show(t: OrbitTrace, upto: number, current: boolean): void;
  clear(): void;
}

export function orbitTable(): OrbitTable {
  const body = h('tbody');
  const table = h(
    'table',
    { id: 'orbit-table', class: 'orbit-table mono' },
    h('thead', {}, h('tr', {}, ...['i', 'Re z_i', 'Im z_i', '|z_i|', '|z_i| ≥ eps'].map((t) => h('th', { scope: 'col', text: t })))),
    body,
  );
  const rows = h('p', { id: 'orbit-rows', class: 'orbit-rows muted' });
  const wrap = h('div', { class: 'orbit-table-wrap', tabindex: 0, role: 'region', 'aria-label': 'the orbit’s table' }, table);
  const el = h('div', { class: 'orbit-table-box', hidden: true }, wrap, rows);
  const fmt = (n: number) => n.toLocaleString('en-US');

  return {
    el,
    show(t, upto, current) {
      el.hidden = false;
      const [a, b] = rowWindow(t.n, upto, TABLE_ROWS);
      clear(body);
      let mark: HTMLElement | null = null;
      for (let i = a; i <= b; i++) {
        const out = outside(t, i);
        const tr = h(
          'tr',
          { class: out && i > 0 ? 'outside' : '' },
          h('td', { text: i }),
          h('td', { text: numText(t.re[i]) }),
          h('td', { text: numText(t.im[i]) }),
          h('td', { text: numText(modulus(t, i)) }),
          h('td', { text: i === 0 ? '(not tested)' : out ? 'yes' : 'no' }),
        );
        if (current && i === upto) {
          tr.classList.add('current');
          tr.setAttribute('aria-current', 'step');
          mark = tr;
        }
        body.append(tr);
      }
      rows.textContent =
        (a > 0
          ? `Rows ${fmt(a)}–${fmt(b)} of z_0 … z_${fmt(t.n - 1)} (${fmt(t.n)} points): the table keeps the last ${TABLE_ROWS} rows up to the current one.`
          : b < t.n - 1
            ? `z_0 … z_${fmt(b)} so far, of ${fmt(t.n)} points.`
            : `All ${fmt(t.n)} points z_0 … z_${fmt(t.n - 1)}.`) + ` k = ${fmt(t.k)}.`;
      // the current row in view inside the table's own scroll box, not the page's
      if (mark) wrap.scrollTop = Math.max(0, mark.offsetTop - wrap.clientHeight / 2);
      else wrap.scrollTop = wrap.scrollHeight;
    },
    clear() {
      el.hidden = true;
      clear(body);
      rows.textContent = '';
    },
  };
}
