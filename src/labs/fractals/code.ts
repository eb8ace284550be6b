// Lab 8's function for the "Your code" panel: escape, k of the procedure of 8.3. On the page it
// runs for the picked c (the marker on the Mandelbrot view, z0 = 0, that view's eps and m), or,
// after a Julia case was shown, for that c and z0 at the Julia view's centre. "Show this case"
// puts the case's point at the centre of its view, with its eps and m.
import { specByName } from '../../check/index.ts';
import type { Json } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import type { Kit } from '../../app/page-kit.ts';
import { MAX_COORD, MAX_EPS, type schema } from './params.ts';

type FractalsKit = Kit<typeof schema>;
const centre = (r: readonly number[]) => (r[0] + r[1]) / 2;

/** The range [lo, hi] of the same width moved so that its centre is x. */
const centredOn = (r: readonly number[], x: number): [number, number] => {
  const half = (r[1] - r[0]) / 2;
  return [x - half, x + half];
};

const num = (v: Json, lo: number, hi: number, int = false): number | null =>
  typeof v === 'number' && Number.isFinite(v) && v >= lo && v <= hi && (!int || Number.isInteger(v)) ? v : null;

export function fractalsCode(kit: FractalsKit): CodeHooks[] {
  const p = kit.p;
  const spec = specByName('escape');
  if (!spec) return [];
  /** Which set the last case shown belongs to: a Julia case (z0 ≠ 0) runs on the Julia view after it. */
  let julia = false;
  return [
    {
      spec,
      current: () => (julia ? [p.c[0], p.c[1], centre(p.ju), centre(p.jv), p.jeps, p.jm] : [p.c[0], p.c[1], 0, 0, p.meps, p.mm]),
      show: ([cRe, cIm, z0Re, z0Im, eps, m]) => {
        const c = [num(cRe, -MAX_COORD, MAX_COORD), num(cIm, -MAX_COORD, MAX_COORD)];
        const z = [num(z0Re, -MAX_COORD, MAX_COORD), num(z0Im, -MAX_COORD, MAX_COORD)];
        const e = num(eps, 1e-300, MAX_EPS),
          k = num(m, 1, 100000, true);
        const ok = c[0] !== null && c[1] !== null && z[0] !== null && z[1] !== null && e !== null && k !== null;
        kit.notice(
          'code-case',
          ok ? null : 'This case has a value the page does not take (|c|, |z0| ≤ 1e6, 1 ≤ m ≤ 100000, eps > 0): it cannot be shown.',
        );
        if (!ok) return;
        p.c = [c[0]!, c[1]!]; // the picked c: its marker on the Mandelbrot view, and Julia's c
        julia = z[0] !== 0 || z[1] !== 0;
        if (julia) {
          p.ju = centredOn(p.ju, z[0]!);
          p.jv = centredOn(p.jv, z[1]!);
          p.jeps = e!;
          p.jm = k!;
        } else {
          p.mu = centredOn(p.mu, c[0]!);
          p.mv = centredOn(p.mv, c[1]!);
          p.meps = e!;
          p.mm = k!;
        }
        kit.refresh(true);
        kit.changed({ push: true });
      },
    },
  ];
}
