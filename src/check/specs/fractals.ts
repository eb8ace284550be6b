// Lab 8's check: escape, k of the procedure of 8.3 for one point (Mandelbrot: z0 = 0, c the point;
// Julia: c fixed, z0 the point). The expected k is src/fractal/escape.ts escapeCount, compared
// exactly. Near the set's boundary an orbit is chaotic, and the same formula written another way
// ((x + y)(x − y) for x² − y², |z|² < eps² for |z| < eps, Math.hypot) rounds differently and can
// end a few iterations apart: the k of those equivalent ways is accepted too, with a note.
import type { Arbitrary } from 'fast-check';
import type { CheckSpec } from '../types.ts';
import { escapeCount } from '../../fractal/escape.ts';
import { fail, number, pass, valueOf } from '../compare.ts';

type EscapeCase = [number, number, number, number, number, number];

/** The procedure of 8.3 written another way: `square` how z² is formed, `test` how |z| < eps is tested. */
function escapeOtherwise(c: EscapeCase, square: 'product' | 'sum', test: 'squared' | 'hypot'): number {
  const [cRe, cIm, z0Re, z0Im, eps, m] = c;
  let k = -1,
    x = z0Re,
    y = z0Im,
    inside: boolean;
  do {
    k = k + 1;
    const re = square === 'product' ? (x + y) * (x - y) : x * x - y * y;
    y = square === 'product' ? 2 * x * y + cIm : x * y * 2 + cIm;
    x = re + cRe;
    inside = test === 'squared' ? x * x + y * y < eps * eps : Math.hypot(x, y) < eps;
  } while (inside && k < m);
  return k;
}

/** The usual mistake of (2) written in place: x (or y) overwritten before the other part of z² + c uses it. */
function escapeInPlace(c: EscapeCase, first: 'real' | 'imaginary'): number {
  const [cRe, cIm, z0Re, z0Im, eps, m] = c;
  let k = -1,
    x = z0Re,
    y = z0Im;
  do {
    k = k + 1;
    if (first === 'real') {
      x = x * x - y * y + cRe;
      y = 2 * x * y + cIm;
    } else {
      y = 2 * x * y + cIm;
      x = x * x - y * y + cRe;
    }
  } while (Math.sqrt(x * x + y * y) < eps && k < m);
  return k;
}

/** Every k the equivalent ways give (ours first). */
function accepted(c: EscapeCase): Set<number> {
  const out = new Set([escapeCount(...c)]);
  for (const sq of ['product', 'sum'] as const) for (const t of ['squared', 'hypot'] as const) out.add(escapeOtherwise(c, sq, t));
  return out;
}

const coord = (fc: typeof import('fast-check'), r: number): Arbitrary<number> => fc.double({ min: -r, max: r, noNaN: true });

const escape: CheckSpec<EscapeCase> = {
  name: 'escape',
  lab: 8,
  route: 'fractals',
  signature: 'escape(cRe, cIm, z0Re, z0Im, eps, m)',
  starter: `// Lab 8: the convergence test of one point (8.2, 8.3).
// c = cRe + i cIm and z0 = z0Re + i z0Im are complex numbers (Mandelbrot: z0 = 0 and c the point;
// Julia: c fixed and z0 the point), eps > 0 the threshold, m >= 1 the most iterations.
// Return k of the procedure of 8.3:
//   k = -1; do { k = k + 1; z = z*z + c (2); r = |z| } while (r < eps and k < m)
function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  return 0;
}
`,
  style: 'value',
  arbitrary: (fc) =>
    fc.tuple(
      coord(fc, 2.5),
      coord(fc, 1.5),
      fc.oneof(fc.constant(0), coord(fc, 2)),
      fc.oneof(fc.constant(0), coord(fc, 2)),
      fc.oneof(fc.constantFrom(2, 4, 100), fc.double({ min: 0.5, max: 1000, noNaN: true })),
      fc.integer({ min: 1, max: 200 }),
    ),
  examples: [
    [-1.5, -1, 0, 0, 100, 16], // the assignment's example: eps = 100, m = 16, the corner (u_min, v_min)
    [-0.5, 0.5, 0, 0, 100, 16],
    [0, 0, 0, 0, 100, 16], // c = 0: z stays 0, k = m
    [-2, 0, 0, 0, 100, 16], // c = −2, the tip of the set: z = −2, 2, 2, … stays at |z| = 2, k = m
    [-2, 0, 0, 0, 2, 16], // the same with eps = 2: |z_1| = 2 is not < 2, k = 0
    [0.25, 0, 0, 0, 2, 50], // the cusp of the cardioid: z creeps up to 1/2, k = m
    [0, 1, 0, 0, 2, 30], // c = i, on the boundary: z = i, −1 + i, −i, −1 + i, … k = m
    [1, 0, 0, 0, 2, 10], // escapes: z = 1, 2; k = 1
    [1, 0, 0, 0, 100, 1], // m = 1: at most one iteration
    [3, 0, 0, 0, 2, 1], // m = 1 and |z_1| ≥ eps: k = 0
    [-0.8, 0.156, 0.3, 0.5, 2, 100], // Julia: z0 ≠ 0
    [-0.8, 0.156, 1.5, 1.5, 2, 100],
    [0.285, 0.01, -0.6, 0.2, 4, 200],
  ],
  expected: (c) => escapeCount(...c),
  judge(c, o) {
    const got = valueOf(o);
    const g = number(got);
    if (typeof g === 'string') return fail(g, got);
    if (!Number.isInteger(g)) return fail(`returned ${g}, expected a whole number of iterations`, got);
    const want = escapeCount(...c);
    if (g === want) return pass(got);
    if (accepted(c).has(g))
      return pass(
        got,
        'Near the boundary of the set the orbit is chaotic: your k differs from ours only as the same formula written another way rounds differently, and is accepted.',
      );
    const m = c[5];
    let why = `returned ${g}, expected ${want}`;
    const inPlace = (['real', 'imaginary'] as const).filter((part) => escapeInPlace(c, part) === g);
    const part = inPlace.length === 2 ? 'one part' : `the ${inPlace[0]} part`;
    const other = inPlace.length === 2 ? 'the other' : `the ${inPlace[0] === 'real' ? 'imaginary' : 'real'} part`;
    const overwritten = inPlace.length
      ? `${part} of z is overwritten before ${other} is computed (both parts of z² + c, formula (2), take the old z: t = x² − y² + cRe; y = 2xy + cIm; x = t)`
      : '';
    const fromOne = 'k starts at −1 and is the index of the first z_(k+1) with |z| ≥ eps (8.3)';
    if (g === want + 1 && want < m)
      why += overwritten ? `: one more than ours: either ${overwritten}, or ${fromOne}` : `: one more than ours; ${fromOne}`;
    else if (overwritten) why += `: ${overwritten}`;
    else if (g === want - 1) why += ': one less than ours; the loop runs while r < eps and k < m (8.3)';
    else if (g > m) why += `: k is at most m = ${m}`;
    return fail(why, got);
  },
};

export const specs: CheckSpec[] = [escape];
