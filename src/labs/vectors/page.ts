// Lab 1, #/vectors: assignment 1.4.1 (vector and matrix results, ours beside gl-matrix),
// 1.4.2 (three linear equations) and 1.4.3 (barycentric coordinates).
import { assignment1, type Assignment1Result } from '../../math/assignment1.ts';
import { solveThreeEquations } from '../../math/solve.ts';
import { barycentric } from '../../math/barycentric.ts';
import { h, clear } from '../../ui/dom.ts';
import { scrollRegion } from '../../ui/scroll-region.ts';
import { definePage, type Kit } from '../../app/page-kit.ts';
import { drawTriangle } from './triangle-view.ts';
import { glMatrixResults, rows3, fmt, cell, verdict } from './compare.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { vectorsCode } from './code.ts';
import { baryStepsPanel, solveStepsPanel } from './steps.ts';
import { schema, MAX_ENTRY } from './params.ts';
import { baryVerdict, solveText } from './steps-text.ts';

export { glMatrixResults, fmt, TOO_LARGE } from './compare.ts';

const range = { min: -MAX_ENTRY, max: MAX_ENTRY } as const;
type K = Kit<typeof schema>;

const RESULTS: (keyof Assignment1Result)[] = ['v1', 's', 'v2', 'v3', 'v4', 'M1', 'M2', 'M3'];

const page = definePage(schema, (kit) => {
  kit.root.append(part1(kit), part2(kit), part3(kit));
  yourCode(kit, vectorsCode(kit));
});
export const mount = page.mount;
export { schema }; // the router reads it: the page's defaults for Earlier work, its parameter names for tests

/** 1.4.1: the operands a, b, c, A, B and the results, ours beside gl-matrix. */
function part1(kit: K): HTMLElement {
  const vec = (key: 'a' | 'b' | 'c') =>
    kit.vector(key, { id: (_, i) => `${key}${i}`, caption: `${key} = `, class: 'vec-fields', width: '4.5em', ...range }).el;
  const mat = (key: 'A' | 'B') => {
    const t = h('table', { class: 'matrix-input' });
    for (let r = 0; r < 3; r++) {
      const cells = [0, 1, 2].map((c) =>
        kit.numberAt(key, r * 3 + c, `${key} row ${r + 1}, column ${c + 1}`, { id: `${key}${r}${c}`, width: '4em', ...range }),
      );
      t.append(h('tr', {}, ...cells.map((f) => h('td', {}, f.input))));
    }
    return h('div', { class: 'mat-fields' }, h('div', { class: 'muted', text: `${key} =` }), t);
  };
  const results = h('div', { class: 'results' });
  kit.draw(() => {
    const p = kit.p;
    const ours = assignment1({ a: p.a, b: p.b, c: p.c, A: rows3(p.A), B: rows3(p.B) });
    const theirs = glMatrixResults(p);
    const head = h(
      'tr',
      {},
      h('th', {}, h('span', { class: 'visually-hidden', text: 'result' })),
      ...['ours', 'gl-matrix', 'agree'].map((t) => h('th', { text: t })),
    );
    const t = h('table', { class: 'data results-table' }, head);
    for (const k of RESULTS)
      t.append(
        h(
          'tr',
          { 'data-key': k },
          h('td', { class: 'label', text: k }),
          h('td', { class: 'ours' }, cell(ours[k])),
          h('td', { class: 'glm' }, cell(theirs[k])),
          verdict(ours[k], theirs[k]),
        ),
      );
    clear(results);
    results.append(scrollRegion(t, 'the results table'));
  });
  return h(
    'section',
    { class: 'panel', id: 'part1' },
    h('h2', { text: '1.4.1 Vector and matrix operations' }),
    h('p', {
      class: 'muted',
      text: 'v1 = a + b,  s = v1 · b,  v2 = v1 × c,  v3 = v2 / |v2|,  v4 = −v2,  M1 = A + B,  M2 = A · Bᵀ,  M3 = A · B⁻¹',
    }),
    h('div', { class: 'row' }, h('div', {}, vec('a'), vec('b'), vec('c')), mat('A'), mat('B')),
    results,
  );
}

/** 1.4.2: three equations in x, y, z and their solution, or why there is none. */
function part2(kit: K): HTMLElement {
  const out = h('div', { class: 'result', id: 'solve-result' });
  const what = ['coefficient of x', 'coefficient of y', 'coefficient of z', 'right-hand side'];
  const rows = h('div', { class: 'equations' });
  for (let r = 0; r < 3; r++) {
    const line = h('div', { class: 'equation' });
    ['x +', 'y +', 'z =', ''].forEach((suffix, c) => {
      const f = kit.numberAt('eq', r * 4 + c, `equation ${r + 1}, ${what[c]}`, { id: `eq${r}${c}`, width: '4em', ...range });
      line.append(f.input, h('span', { class: 'mono', text: ` ${suffix} ` }));
    });
    rows.append(line);
  }
  kit.draw(() => {
    const r = solveThreeEquations(kit.p.eq);
    out.classList.toggle('bad', r.kind !== 'unique');
    out.textContent = solveText(r, fmt);
  });
  const steps = solveStepsPanel(kit); // the walk through the elimination (steps.ts)
  return h(
    'section',
    { class: 'panel', id: 'part2' },
    h('h2', { text: '1.4.2 Three linear equations in x, y, z' }),
    rows,
    h('p', {}, out),
    steps.el,
  );
}

/** 1.4.3: the barycentric coordinates of T in the triangle ABC, and a picture. */
function part3(kit: K): HTMLElement {
  const out = h('div', { id: 'bary-result' });
  const canvas = h('canvas', { class: 'triangle-view', width: 320, height: 240, 'aria-label': 'triangle ABC and point T', role: 'img' });
  const fields = h('div', {});
  ['A', 'B', 'C', 'T'].forEach((name, i) =>
    fields.append(
      kit.vector('tri', {
        offset: i * 3,
        id: (_, j) => `tri${name}${j}`,
        caption: h('span', { class: 'mono', text: `${name} = ` }),
        width: '4.5em',
        ...range,
      }).el,
    ),
  );
  const corners = () => [0, 1, 2, 3].map((i) => kit.p.tri.slice(i * 3, i * 3 + 3));
  const paint = () => {
    const P = corners();
    drawTriangle(canvas, P[0], P[1], P[2], P[3], steps.weights());
  };
  const steps = baryStepsPanel(kit, paint); // the walk through the computation; its kit.draw runs before this one's
  kit.draw(() => {
    const P = corners();
    const r = barycentric(P[0], P[1], P[2], P[3]);
    clear(out);
    if (!r.ok) out.append(h('p', { class: 'result bad', text: `Cannot compute: ${r.error}.` }));
    else
      out.append(
        h('p', { class: 'result', id: 'bary-t', text: `t1 = ${fmt(r.t[0])}, t2 = ${fmt(r.t[1])}, t3 = ${fmt(r.t[2])}` }),
        h('p', {
          class: 'muted',
          text:
            r.replacedRow === null
              ? 'The matrix [A B C] is invertible: t = [A B C]⁻¹ T.'
              : `The matrix [A B C] is singular, so its ${'xyz'[r.replacedRow]} row was replaced by t1 + t2 + t3 = 1 (section 1.3).`,
        }),
        h('p', { id: 'bary-verdict', text: baryVerdict(r) }),
      );
    paint();
  });
  return h(
    'section',
    { class: 'panel', id: 'part3' },
    h('h2', { text: '1.4.3 Barycentric coordinates' }),
    h('div', { class: 'row' }, h('div', {}, fields, out), canvas),
    steps.el,
  );
}
