// The fields of one view (eps, m, resolution, area; Julia's c), bound to the page's parameters:
// they show the parameters again after a gesture, a link or Reset.
import type { FractalKind } from '../../fractal/index.ts';
import { h } from '../../ui/dom.ts';
import type { Kit } from '../../app/page-kit.ts';
import { PAGE_MAX_SIDE, MAX_COORD, MAX_EPS, type schema } from './params.ts';

const KEYS = {
  mandelbrot: { pre: 'm', eps: 'meps', m: 'mm', u: 'mu', v: 'mv', size: 'msize' },
  julia: { pre: 'j', eps: 'jeps', m: 'jm', u: 'ju', v: 'jv', size: 'jsize' },
} as const;

export function viewFields(kit: Kit<typeof schema>, kind: FractalKind): HTMLElement {
  const k = KEYS[kind];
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
    h('div', {}, kit.numberAt(k.u, 0, 'u_min', coord('umin')).el, kit.numberAt(k.u, 1, 'u_max', coord('umax')).el),
    h('div', {}, kit.numberAt(k.v, 0, 'v_min', coord('vmin')).el, kit.numberAt(k.v, 1, 'v_max', coord('vmax')).el),
  );
  if (kind === 'julia') {
    const c = { min: -MAX_COORD, max: MAX_COORD, width: '9em' };
    el.append(
      h('div', {}, kit.numberAt('c', 0, 'c_real', { id: 'c-re', ...c }).el, kit.numberAt('c', 1, 'c_imag', { id: 'c-im', ...c }).el),
    );
  }
  return el;
}
