// The test point V: three fields bound to p.test (empty: the body's centre, shown in the fields),
// and the verdict, inside / outside / on the surface, by 4.12/4.13 or by ray casting (4.8).
import type { Body } from '../../geometry/body.ts';
import { pointInBody, type Verdict } from '../../geometry/inside.ts';
import { formatNumber } from '../../math/common.ts';
import { numberField } from '../../ui/dom.ts';
import type { Binding, Widget } from '../../ui/widgets.ts';

/** The fields x, y, z of V (ids vx, vy, vz); `point()` is V as shown, or null while there is no body. */
export function testPointFields(b: Binding<{ test: number[] }>, point: () => number[] | null): Widget<HTMLInputElement, number>[] {
  const fields = [0, 1, 2].map((i): Widget<HTMLInputElement, number> => {
    const f = numberField(
      'xyz'[i],
      0,
      (v) => {
        const now = point();
        if (!now) return;
        b.p.test = [...now];
        b.p.test[i] = v;
        b.changed();
      },
      { id: `v${'xyz'[i]}`, width: '7.5em' },
    );
    const set = (v: number, force = false) => {
      if (!force && document.activeElement === f.input) return;
      f.input.value = String(Number(formatNumber(v, 8)));
      f.input.classList.remove('invalid');
    };
    return { el: f.el, input: f.input, set };
  });
  b.onRefresh((force) => {
    const v = point();
    if (v) fields.forEach((f, i) => f.set(v[i], force));
  });
  return fields;
}

/** Says where V is and shows it in `el` (data-verdict, red when outside); returns the text. */
export function showVerdict(el: HTMLElement, body: Body, v: readonly number[]): { text: string; verdict: Verdict } {
  const r = pointInBody(body, v);
  const how = r.method === 'convex' ? 'test 4.12/4.13 on the plane equations' : 'ray casting, parity of the crossings (4.8)';
  const where = r.verdict === 'surface' ? 'ON THE SURFACE of' : r.verdict.toUpperCase();
  el.textContent = `V = (${v.map((x) => formatNumber(x, 6)).join(', ')}) is ${where} the body — ${how}`;
  el.dataset.verdict = r.verdict;
  el.classList.toggle('bad', r.verdict === 'outside');
  return { text: el.textContent, verdict: r.verdict };
}
