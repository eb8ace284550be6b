// Lab 7's functions for the "Your code" panel, on the first face of the shown body (placed into
// [−1, 1], 7.2): backFacing (7.1) seen from the page's eye, and intensity (7.7) with its unit
// normal N, the unit vector L from its centre to the page's light and the page's I_a, k_a, I_i, k_d.
// "Show this case" writes the eye, or the constants and a light in the direction L.
import type { Json } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { withSpecs } from '../../app/your-code/hooks.ts';
import type { Kit } from '../../app/page-kit.ts';
import type { Body } from '../../geometry/body.ts';
import { MAX_SCENE_COORD, type schema } from './params.ts';

type V3 = [number, number, number];
const unit = (v: readonly number[]): V3 | null => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 0 && Number.isFinite(l) ? [v[0] / l, v[1] / l, v[2] / l] : null;
};
const vec3 = (v: Json): V3 | null =>
  Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x)) ? (v as V3) : null;
const clamp = (x: unknown, lo: number, hi: number, def: number) =>
  typeof x === 'number' && Number.isFinite(x) ? Math.min(hi, Math.max(lo, x)) : def;

/** k (0..1) in hundredths, without the float noise of k · 100 (0.2 · 100 = 20.000000000000004). */
const hundredths = (k: number) => Number((k * 100).toPrecision(12));

/** The first face of a body: its vertices, its centre and its unit normal (from the plane of 4.10), or null. */
function firstFace(b: Body | null): { abc: V3[]; centre: V3; N: V3 } | null {
  if (!b || b.faceCount < 1) return null;
  const abc = [0, 1, 2].map((k) => Array.from(b.vertices.subarray(3 * b.faces[k], 3 * b.faces[k] + 3)) as V3);
  const N = unit(Array.from(b.planes.subarray(0, 3)));
  if (!N) return null;
  const centre = [0, 1, 2].map((i) => (abc[0][i] + abc[1][i] + abc[2][i]) / 3) as V3;
  return { abc, centre, N };
}

/** `page.body()` is the body as shaded (placed into [−1, 1]), or null while it loads. */
export function shadingCode(kit: Kit<typeof schema>, page: { body(): Body | null }): CodeHooks[] {
  const body = () => page.body();
  const p = kit.p;
  const NO_FACE = 'The body is still loading (or its first face has no normal).';
  const put = () => (kit.refresh(true), kit.changed());
  return withSpecs([
    [
      'backFacing',
      {
        current: () => {
          const f = firstFace(body());
          return f ? [...f.abc, [...p.eye]] : NO_FACE;
        },
        show: ([a, b, c, eye]) => {
          const e = vec3(eye);
          const f = firstFace(body());
          const same = f && [a, b, c].every((v, k) => JSON.stringify(v) === JSON.stringify(f.abc[k]));
          const far = !e || e.some((x) => Math.abs(x) > MAX_SCENE_COORD);
          kit.notice(
            'code-case',
            far
              ? `The case's eye is beyond ±${MAX_SCENE_COORD}: the page cannot show it.`
              : same
                ? null
                : "The eye is put at the case's eye; the case's triangle is not a face of the body on the page, which stays.",
            'info',
          );
          if (e && !far) p.eye = [...e];
          put();
        },
      },
    ],
    [
      'intensity',
      {
        current: () => {
          const f = firstFace(body());
          const L = f && unit([0, 1, 2].map((i) => p.light[i] - f.centre[i]));
          if (!f || !L) return f ? 'The light is at the centre of the first face: L has no direction.' : NO_FACE;
          // the case holds k_a and k_d in hundredths (src/check/specs/shading.ts): its args() divides them by 100
          return [f.N, L, { Ia: p.Ia, ka: hundredths(p.ka), Ii: p.Ii, kd: hundredths(p.kd) }];
        },
        show: ([N, L, k]) => {
          const f = firstFace(body());
          const l = unit(vec3(L) ?? [0, 0, 0]);
          const c = k && typeof k === 'object' && !Array.isArray(k) ? k : {};
          p.Ia = clamp(c.Ia, 0, 255, p.Ia);
          const hundred = 100; // a case holds k_a and k_d in hundredths (src/check/specs/shading.ts)
          p.ka = clamp(typeof c.ka === 'number' ? c.ka / hundred : null, 0, 1, p.ka);
          p.Ii = clamp(c.Ii, 0, 1000, p.Ii);
          p.kd = clamp(typeof c.kd === 'number' ? c.kd / hundred : null, 0, 1, p.kd);
          // (7.7) alone, as intensity computes it: no highlight, no distance term, the grey of the assignment, constant shading
          p.specular = false;
          p.distance = false;
          p.rgb = false;
          p.mode = 'flat';
          if (f && l) {
            const r = Math.hypot(...[0, 1, 2].map((i) => p.light[i] - f.centre[i])) || 2;
            p.light = [0, 1, 2].map((i) => f.centre[i] + l[i] * r);
          }
          const n = unit(vec3(N) ?? [0, 0, 0]);
          const same = f && n && n.every((x, i) => Math.abs(x - f.N[i]) <= 1e-9);
          kit.notice(
            'code-case',
            same ? null : "The light and the constants are the case's; its N is not the normal of the first face on the page, which stays.",
            'info',
          );
          put();
        },
      },
    ],
  ]);
}
