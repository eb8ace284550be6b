// Lab 1, #/vectors: assignment 1.4.1 (vector and matrix results, ours beside gl-matrix),
// 1.4.2 (three linear equations) and 1.4.3 (barycentric coordinates).
import { vec3 as glv3, mat3 as glm3 } from 'gl-matrix';
import { assignment1, ASSIGNMENT1_DEFAULTS, type Assignment1Result } from '../../math/assignment1.ts';
import { solveThreeEquations } from '../../math/solve.ts';
import { barycentric } from '../../math/barycentric.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear, numberField } from '../../ui/dom.ts';
import { readParams, writeParams, type Schema, type Values } from '../../formats/params.ts';
import { numberListParam } from '../../formats/numlist.ts';
import type { PageContext } from '../types.ts';
import { drawTriangle } from './triangle-view.ts';

const D = ASSIGNMENT1_DEFAULTS;
/** Largest |entry| a field or a link may give (as the CLI's coordinates): products and sums of such stay far from overflow. */
export const MAX_ENTRY = 1e6;
const range = { min: -MAX_ENTRY, max: MAX_ENTRY } as const;
export const schema = {
  a: numberListParam(D.a, MAX_ENTRY),
  b: numberListParam(D.b, MAX_ENTRY),
  c: numberListParam(D.c, MAX_ENTRY),
  A: numberListParam(D.A.flat(), MAX_ENTRY),
  B: numberListParam(D.B.flat(), MAX_ENTRY),
  eq: numberListParam([1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13], MAX_ENTRY),
  tri: numberListParam([1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.3, 0.5], MAX_ENTRY),
} satisfies Schema;
type Params = Values<typeof schema>;

/** Tolerance for "ours agrees with gl-matrix": gl-matrix works in Float32. */
const AGREE_TOL = 1e-5;

const rows3 = (flat: number[]) => [flat.slice(0, 3), flat.slice(3, 6), flat.slice(6, 9)];

/** The same results computed with gl-matrix (column-major: load our rows through a transpose). */
export function glMatrixResults(p: { a: number[]; b: number[]; c: number[]; A: number[]; B: number[] }): Assignment1Result {
  const v1 = glv3.add(glv3.create(), p.a as unknown as glv3, p.b as unknown as glv3);
  const s = glv3.dot(v1, p.b as unknown as glv3);
  const v2 = glv3.cross(glv3.create(), v1, p.c as unknown as glv3);
  const v3 = glv3.normalize(glv3.create(), v2);
  const v4 = glv3.negate(glv3.create(), v2);
  const col = (rowMajor: number[]) => glm3.transpose(glm3.create(), rowMajor as unknown as glm3);
  const toRows = (m: glm3) => rows3(Array.from(glm3.transpose(glm3.create(), m)));
  const A = col(p.A),
    B = col(p.B);
  const M1 = glm3.add(glm3.create(), A, B);
  const M2 = glm3.multiply(glm3.create(), A, glm3.transpose(glm3.create(), B));
  const Binv = glm3.invert(glm3.create(), B);
  const M3 = Binv ? glm3.multiply(glm3.create(), A, Binv) : null;
  return { v1: [...v1], s, v2: [...v2], v3: [...v3], v4: [...v4], M1: toRows(M1), M2: toRows(M2), M3: M3 ? toRows(M3) : null };
}

function close(a: number[] | number[][] | number | null, b: number[] | number[][] | number | null): boolean {
  if (a === null || b === null) return a === b;
  const fa = ([a] as unknown[]).flat(2) as number[],
    fb = ([b] as unknown[]).flat(2) as number[];
  return fa.length === fb.length && fa.every((x, i) => Math.abs(x - fb[i]) <= AGREE_TOL * Math.max(1, Math.abs(x)));
}

/** A result for the screen: a value that overflowed float64 (an entry near ±1e6 divided by a tiny one) says so instead of "Infinity". */
export const TOO_LARGE = 'too large';
export function fmt(x: number, digits = 6): string {
  return Number.isFinite(x) ? formatNumber(x, digits) : TOO_LARGE;
}
const finiteAll = (v: unknown): boolean => (typeof v === 'number' ? Number.isFinite(v) : Array.isArray(v) ? v.every(finiteAll) : true);
function fmtVec(v: number[]): string {
  return `(${v.map((x) => fmt(x)).join('  ')})`;
}
function matTable(m: number[][] | null): HTMLElement {
  if (!m) return h('span', { class: 'disagree', text: 'B is singular: no inverse' });
  const t = h('table', { class: 'data matrix' });
  for (const r of m) t.append(h('tr', {}, ...r.map((x) => h('td', { text: fmt(x) }))));
  return t;
}

export function mount(root: HTMLElement, ctx: PageContext): void {
  const { values, problems } = readParams(schema, ctx.query);
  const p = values as Params;
  for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  const save = () => ctx.setQuery(writeParams(schema, p));

  root.append(
    h('h1', { text: 'Lab 1: vectors, matrices, linear systems, barycentric coordinates' }),
    h('p', {
      class: 'lead',
      text: 'Each result is computed by our own math module (row vectors, row-major matrices) and, beside it, by gl-matrix. Edit any operand; the results follow.',
    }),
  );

  // 1.4.1 -------------------------------------------------------------------------------
  const results = h('div', { class: 'results' });
  const vecFields = (key: 'a' | 'b' | 'c', label: string) =>
    h(
      'div',
      { class: 'vec-fields' },
      h('span', { class: 'muted', text: label + ' ' }),
      ...[0, 1, 2].map(
        (i) =>
          numberField(
            ['x', 'y', 'z'][i],
            p[key][i],
            (v) => {
              p[key][i] = v;
              save();
              render141();
            },
            { id: `${key}${i}`, width: '4.5em', ...range },
          ).el,
      ),
    );
  const matFields = (key: 'A' | 'B', label: string) => {
    const t = h('table', { class: 'matrix-input' });
    for (let r = 0; r < 3; r++)
      t.append(
        h(
          'tr',
          {},
          ...[0, 1, 2].map((c) =>
            h(
              'td',
              {},
              numberField(
                `${key} row ${r + 1}, column ${c + 1}`,
                p[key][r * 3 + c],
                (v) => {
                  p[key][r * 3 + c] = v;
                  save();
                  render141();
                },
                { id: `${key}${r}${c}`, width: '4em', ...range },
              ).input,
            ),
          ),
        ),
      );
    return h('div', { class: 'mat-fields' }, h('div', { class: 'muted', text: label }), t);
  };
  root.append(
    h(
      'section',
      { class: 'panel', id: 'part1' },
      h('h2', { text: '1.4.1 Vector and matrix operations' }),
      h('p', {
        class: 'muted',
        text: 'v1 = a + b,  s = v1 · b,  v2 = v1 × c,  v3 = v2 / |v2|,  v4 = −v2,  M1 = A + B,  M2 = A · Bᵀ,  M3 = A · B⁻¹',
      }),
      h(
        'div',
        { class: 'row' },
        h('div', {}, vecFields('a', 'a ='), vecFields('b', 'b ='), vecFields('c', 'c =')),
        matFields('A', 'A ='),
        matFields('B', 'B ='),
      ),
      results,
    ),
  );
  function render141() {
    const ours = assignment1({ a: p.a, b: p.b, c: p.c, A: rows3(p.A), B: rows3(p.B) });
    const theirs = glMatrixResults(p);
    const t = h(
      'table',
      { class: 'data results-table' },
      h('tr', {}, h('th', { text: '' }), h('th', { text: 'ours' }), h('th', { text: 'gl-matrix' }), h('th', { text: 'agree' })),
    );
    const keys: (keyof Assignment1Result)[] = ['v1', 's', 'v2', 'v3', 'v4', 'M1', 'M2', 'M3'];
    for (const k of keys) {
      const a = ours[k],
        b = theirs[k];
      const cell = (v: typeof a) =>
        typeof v === 'number'
          ? h('span', { text: fmt(v) })
          : v === null || Array.isArray(v[0])
            ? matTable(v as number[][] | null)
            : h('span', { text: fmtVec(v as number[]) });
      const ok = close(a as never, b as never);
      const overflow = !finiteAll(a) || !finiteAll(b);
      const verdict = overflow
        ? h('td', {
            class: 'disagree',
            text: '–',
            title:
              'a result is too large for floating point (beyond about 1.8e308, or 3.4e38 in gl-matrix’s float32), so it cannot be compared',
          })
        : h('td', { class: ok ? 'agree' : 'disagree', text: ok ? '✓' : '✗' });
      t.append(
        h(
          'tr',
          { 'data-key': k },
          h('td', { class: 'label', text: k }),
          h('td', { class: 'ours' }, cell(a)),
          h('td', { class: 'glm' }, cell(b)),
          verdict,
        ),
      );
    }
    clear(results);
    results.append(t);
  }
  render141();

  // 1.4.2 -------------------------------------------------------------------------------
  const solveOut = h('div', { class: 'result', id: 'solve-result' });
  const eqRows = h('div', { class: 'equations' });
  for (let r = 0; r < 3; r++) {
    const line = h('div', { class: 'equation' });
    ['x +', 'y +', 'z =', ''].forEach((suffix, c) => {
      const f = numberField(
        '',
        p.eq[r * 4 + c],
        (v) => {
          p.eq[r * 4 + c] = v;
          save();
          renderSolve();
        },
        { id: `eq${r}${c}`, width: '4em', ...range },
      );
      f.input.setAttribute(
        'aria-label',
        `equation ${r + 1}, ${['coefficient of x', 'coefficient of y', 'coefficient of z', 'right-hand side'][c]}`,
      );
      line.append(f.input, h('span', { class: 'mono', text: ` ${suffix} ` }));
    });
    eqRows.append(line);
  }
  root.append(
    h(
      'section',
      { class: 'panel', id: 'part2' },
      h('h2', { text: '1.4.2 Three linear equations in x, y, z' }),
      eqRows,
      h('p', {}, solveOut),
    ),
  );
  function renderSolve() {
    const r = solveThreeEquations(p.eq);
    solveOut.classList.toggle('bad', r.kind !== 'unique');
    if (r.kind === 'unique') solveOut.textContent = `[x y z] = [${r.solution.map((x) => fmt(x)).join(' ')}]`;
    else if (r.kind === 'none') solveOut.textContent = 'The system is singular and inconsistent: it has no solution.';
    else solveOut.textContent = `The system is singular: it has infinitely many solutions (rank ${r.rank}).`;
  }
  renderSolve();

  // 1.4.3 -------------------------------------------------------------------------------
  const baryOut = h('div', { id: 'bary-result' });
  const triCanvas = h('canvas', { class: 'triangle-view', width: 320, height: 240, 'aria-label': 'triangle ABC and point T', role: 'img' });
  const triFields = h('div', {});
  ['A', 'B', 'C', 'T'].forEach((name, i) => {
    triFields.append(
      h(
        'div',
        {},
        h('span', { class: 'mono', text: `${name} = ` }),
        ...[0, 1, 2].map(
          (c) =>
            numberField(
              ['x', 'y', 'z'][c],
              p.tri[i * 3 + c],
              (v) => {
                p.tri[i * 3 + c] = v;
                save();
                renderBary();
              },
              { id: `tri${name}${c}`, width: '4.5em', ...range },
            ).el,
        ),
      ),
    );
  });
  root.append(
    h(
      'section',
      { class: 'panel', id: 'part3' },
      h('h2', { text: '1.4.3 Barycentric coordinates' }),
      h('div', { class: 'row' }, h('div', {}, triFields, baryOut), triCanvas),
    ),
  );
  function renderBary() {
    const P = [0, 1, 2, 3].map((i) => p.tri.slice(i * 3, i * 3 + 3));
    const r = barycentric(P[0], P[1], P[2], P[3]);
    clear(baryOut);
    if (!r.ok) {
      baryOut.append(h('p', { class: 'result bad', text: `Cannot compute: ${r.error}.` }));
    } else {
      baryOut.append(
        h('p', { class: 'result', id: 'bary-t', text: `t1 = ${fmt(r.t[0])}, t2 = ${fmt(r.t[1])}, t3 = ${fmt(r.t[2])}` }),
        h('p', {
          class: 'muted',
          text:
            r.replacedRow === null
              ? 'The matrix [A B C] is invertible: t = [A B C]⁻¹ T.'
              : `The matrix [A B C] is singular, so its ${'xyz'[r.replacedRow]} row was replaced by t1 + t2 + t3 = 1 (section 1.3).`,
        }),
        h('p', {
          id: 'bary-verdict',
          text: !r.inPlane
            ? 'T does not lie in the plane of the triangle.'
            : r.inside
              ? 'T lies in the plane of the triangle, inside the triangle.'
              : 'T lies in the plane of the triangle, outside the triangle.',
        }),
      );
    }
    drawTriangle(triCanvas, P[0], P[1], P[2], P[3]);
  }
  renderBary();
}
