// Lab 1's results computed a second time with gl-matrix, and how the page compares and prints them.
import { vec3 as glv3, mat3 as glm3 } from 'gl-matrix';
import type { Assignment1Result } from '../../math/assignment1.ts';
import { formatNumber } from '../../math/common.ts';
import { h } from '../../ui/dom.ts';

/** Tolerance for "ours agrees with gl-matrix": gl-matrix works in Float32. */
const AGREE_TOL = 1e-5;

export const rows3 = (flat: number[]) => [flat.slice(0, 3), flat.slice(3, 6), flat.slice(6, 9)];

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

type Value = number[] | number[][] | number | null;

function close(a: Value, b: Value): boolean {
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

function matTable(m: number[][] | null): HTMLElement {
  if (!m) return h('span', { class: 'disagree', text: 'B is singular: no inverse' });
  const t = h('table', { class: 'data matrix' });
  for (const r of m) t.append(h('tr', {}, ...r.map((x) => h('td', { text: fmt(x) }))));
  return t;
}

/** One result as the table shows it: a number, a vector or a matrix. */
export function cell(v: Value): HTMLElement {
  if (typeof v === 'number') return h('span', { text: fmt(v) });
  if (v === null || Array.isArray(v[0])) return matTable(v as number[][] | null);
  return h('span', { text: `(${(v as number[]).map((x) => fmt(x)).join('  ')})` });
}

/** The "agree" cell: ✓ / ✗, or – with the reason when a result overflowed and cannot be compared. */
export function verdict(a: Value, b: Value): HTMLElement {
  if (!finiteAll(a) || !finiteAll(b))
    return h('td', {
      class: 'disagree',
      text: '–',
      title: 'a result is too large for floating point (beyond about 1.8e308, or 3.4e38 in gl-matrix’s float32), so it cannot be compared',
    });
  const ok = close(a, b);
  return h('td', { class: ok ? 'agree' : 'disagree', text: ok ? '✓' : '✗' });
}
