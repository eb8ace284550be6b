// Lab 1's functions for the "Your code" panel: solve (1.4.2, the page's three equations) and
// barycentric (1.4.3, the page's A, B, C and T). "Show this case" writes a case into the fields;
// paste mode reads the numbers of the assignment's console output ("[x y z] = [1 2 3]", the
// three barycentric coordinates).
import type { Json } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { withSpecs } from '../../app/your-code/hooks.ts';
import { lastNumbers, PRECISION_HINT, printedNumbers } from '../../check/printed.ts';

/** The system has no single solution: words a program prints for it (English or Croatian). */
const NO_SOLUTION = /\b(no (single |unique )?solution|singular|infinit|inconsistent|none|null|nema|beskona)/i;

const rows = (flat: readonly number[], n: number) => [0, 1, 2].map((r) => flat.slice(r * n, r * n + n));
const nums = (v: Json): number[] => (Array.isArray(v) ? v.map((x) => (typeof x === 'number' ? x : NaN)) : []);

/** What the hooks need of the page kit (page.ts's schema has eq and tri; not imported, page.ts imports this file). */
interface VectorsKit {
  readonly p: { eq: number[]; tri: number[] };
  refresh(force?: boolean): void;
  changed(): void;
}

export function vectorsCode(kit: VectorsKit): CodeHooks[] {
  const p = kit.p;
  const put = () => (kit.refresh(true), kit.changed());
  return withSpecs([
    [
      'solve',
      {
        // 1.4.2: equation r is A[r] · [x y z] = b[r]; the page keeps them as rows of four
        current: () => [rows(p.eq, 4).map((r) => r.slice(0, 3)), rows(p.eq, 4).map((r) => r[3])],
        show: ([A, b]) => {
          const a = Array.isArray(A) ? A.map(nums) : [];
          const rhs = nums(b);
          const eq = [0, 1, 2].flatMap((r) => [...(a[r] ?? [0, 0, 0]).slice(0, 3), rhs[r] ?? 0]);
          if (eq.length === 12 && eq.every(Number.isFinite)) p.eq = eq;
          put();
        },
        paste: {
          hint: `Paste what your program printed for the equations on the page: the solution "[x y z] = [1 2 3]", or its words for no single solution. ${PRECISION_HINT}`,
          parse: (text) => {
            const r = lastNumbers(text, 3, 'the solution x, y, z');
            if (NO_SOLUTION.test(text) && ('error' in r || printedNumbers(text).length !== 3)) return { kind: 'value', value: null };
            return r;
          },
        },
      },
    ],
    [
      'barycentric',
      {
        current: () => [0, 1, 2, 3].map((i) => p.tri.slice(i * 3, i * 3 + 3)),
        show: (input) => {
          const tri = input.flatMap((q) => nums(q).slice(0, 3));
          if (tri.length === 12 && tri.every(Number.isFinite)) p.tri = tri;
          put();
        },
        paste: {
          hint: `Paste what your program printed for A, B, C and T on the page: its last three numbers are taken as t1, t2, t3. ${PRECISION_HINT}`,
          parse: (text) => lastNumbers(text, 3, 'the coordinates t1, t2, t3'),
        },
      },
    ],
  ]);
}
