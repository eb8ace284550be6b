// The fields of one view (eps, m, resolution, area; Julia's c), bound to the page's parameters:
// they show the parameters again after a gesture, a link or Reset.
import type { FractalKind } from '../../fractal/index.ts';
import { h } from '../../ui/dom.ts';
import type { Kit } from '../../app/page-kit.ts';
import { bindNumberAt } from '../../ui/widgets.ts';
import { PAGE_MAX_SIDE, MAX_COORD, MAX_EPS, setDeep, type schema } from './params.ts';

const KEYS = {
  mandelbrot: { pre: 'm', eps: 'meps', m: 'mm', u: 'mu', v: 'mv', size: 'msize' },
  julia: { pre: 'j', eps: 'jeps', m: 'jm', u: 'ju', v: 'jv', size: 'jsize' },
} as const;

export function viewFields(kit: Kit<typeof schema>, kind: FractalKind): HTMLElement {
  const k = KEYS[kind];
  // an area (or c) typed in replaces the exact deep view (or the exact c) it was rounded from
  const typed = (clear: () => void) => ({
    p: kit.p,
    changed: () => (clear(), kit.changed()),
    onRefresh: (fn: (force: boolean) => void) => kit.onRefresh(fn),
  });
  const area = typed(() => setDeep(kit.p, kind, null));
  const exactC = typed(() => (kit.p.cre = kit.p.cim = ''));
  const coord = (id: string) => ({ id: `${k.pre}-${id}`, min: -MAX_COORD, max: MAX_COORD, width: '9em' });
  const side = (id: string) => ({ id: `${k.pre}-${id}`, min: 1, max: PAGE_MAX_SIDE, int: true, width: '4.5em' });
  const el = h(
    'div',
    { class: 'fractal-fields' },
    h(
      'div',
      {},
      kit.number(k.eps, 'eps', { id: `${k.pre}-eps`, min: 1e-300, max: MAX_EPS, width: '5em' }).el,
      kit.number(k.m, 'm', { id: `${k.pre}-m`, min: 1, max: 100000, int: true, width: '5em' }).el,
      kit.numberAt(k.size, 0, 'x_max', side('w')).el,
      kit.numberAt(k.size, 1, 'y_max', side('h')).el,
    ),
    h('div', {}, bindNumberAt(area, k.u, 0, 'u_min', coord('umin')).el, bindNumberAt(area, k.u, 1, 'u_max', coord('umax')).el),
    h('div', {}, bindNumberAt(area, k.v, 0, 'v_min', coord('vmin')).el, bindNumberAt(area, k.v, 1, 'v_max', coord('vmax')).el),
  );
  if (kind === 'julia') {
    const c = { min: -MAX_COORD, max: MAX_COORD, width: '9em' };
    el.append(
      h(
        'div',
        {},
        bindNumberAt(exactC, 'c', 0, 'c_real', { id: 'c-re', ...c }).el,
        bindNumberAt(exactC, 'c', 1, 'c_imag', { id: 'c-im', ...c }).el,
      ),
    );
  }
  return el;
}
