// Lab 7's controls, each bound to the page's parameters (they show them again after a link, a
// key or a drag): the mode, the rear-face test, the size, the switches, the eye, gaze and light,
// the colours and the illumination model's numbers.
import type { Kit } from '../../app/page-kit.ts';
import type { Widget } from '../../ui/widgets.ts';
import { h } from '../../ui/dom.ts';
import { schema } from './params.ts';
import { round3 } from './eye-note.ts';

type K = Kit<typeof schema>;
export const MODE_LABEL: Record<string, string> = { wire: 'wireframe', flat: 'constant', gouraud: 'Gouraud', phong: 'Phong' };

export interface ControlHooks {
  /** After the size changed (the framebuffers are rebuilt). */
  resize(): void;
  /** After "WebGL comparison" changed. */
  gl(): void;
  /** After "orient faces" changed. */
  orient(): void;
  /** A colour was picked while RGB was off: RGB is now on. */
  rgbOn(): void;
}

export function modeSelects(kit: K) {
  const mode = kit.select('mode', 'mode', Object.entries(MODE_LABEL), { id: 'shading-mode' });
  const backfaces = kit.select(
    'backfaces',
    'rear faces removed by',
    [
      ['angle', 'angle (7.1)'],
      ['plane', 'eye side of plane (4.9)'],
      ['projection', 'projected orientation (7.3)'],
      ['off', 'nothing (all drawn)'],
    ],
    { id: 'shading-backfaces' },
  );
  return [mode, backfaces];
}

/** The image size (a number parameter shown as a choice of sizes; a link's own size is added). */
export function sizeSelect(kit: K, onResize: () => void): Widget<HTMLSelectElement, number> {
  const p = kit.p;
  const sizes = [256, 400, 512, 768, 1024];
  if (!sizes.includes(p.size)) sizes.push(p.size);
  const input = h('select', { 'aria-label': 'size', id: 'shading-size' });
  for (const n of sizes.sort((a, b) => a - b)) input.append(h('option', { value: String(n), text: `${n}×${n}` }));
  input.value = String(p.size);
  input.addEventListener('change', () => {
    p.size = Number(input.value);
    onResize();
    kit.changed();
  });
  const w: Widget<HTMLSelectElement, number> = {
    el: h('label', { class: 'field' }, h('span', { text: 'size' }), input),
    input,
    set: (v) => (input.value = String(v)),
  };
  kit.onRefresh(() => w.set(p.size));
  return w;
}

export function toggles(kit: K, hooks: ControlHooks): HTMLElement[] {
  const check = (key: Parameters<K['check']>[0], label: string, title?: string) => {
    const w = kit.check(key, label, { id: `shading-${key}` });
    if (title) w.el.title = title;
    return w;
  };
  const gl = check('gl', 'WebGL comparison');
  gl.input.addEventListener('change', () => hooks.gl(), { signal: kit.signal });
  const orient = check(
    'orient',
    'orient faces',
    'a body whose faces are not consistently wound: turn faces to agree with their neighbours across shared edges, then outward (for display; untick for the file as it is)',
  );
  orient.input.addEventListener('change', () => hooks.orient(), { signal: kit.signal });
  return [
    check('zbuffer', 'z-buffer'),
    check('persp', 'perspective-correct'),
    check('minimax', 'minimax rectangle'),
    check('specular', 'specular (7.9)'),
    check('distance', 'distance (7.10)'),
    check(
      'rgb',
      'RGB',
      'the body and light colours scale k_a, k_d and I_i per channel; without RGB the one intensity of the assignment (I_r) is drawn grey',
    ),
    gl,
    orient,
  ].map((w) => w.el);
}

/** The three fields of the eye, the gaze or the light, ids shading-eye-x … */
export function vecFields(kit: K, key: 'eye' | 'gaze' | 'light'): HTMLElement[] {
  return kit.vector(key, { id: (a) => `shading-${key}-${a}`, label: (a) => `${key} ${a}`, width: '4.5em' }).fields.map((f) => f.el);
}

/** The illumination model's numbers and the viewport's extent (shown to 3 decimals: the wheel sets any). */
export function numberFields(kit: K): HTMLElement[] {
  const num = (key: 'Ia' | 'ka' | 'Ii' | 'kd' | 'ks' | 'n' | 'k' | 'extent', min: number, max: number) =>
    kit.number(key, key, { min, max, id: `shading-${key}`, width: '4em' });
  const extent = num('extent', 0.05, 50);
  kit.onRefresh((force) => extent.set(round3(kit.p.extent), force));
  return [
    num('Ia', 0, 255),
    num('ka', 0, 1),
    num('Ii', 0, 1000),
    num('kd', 0, 1),
    num('ks', 0, 1),
    num('n', 0.1, 1000),
    num('k', 0, 100),
    extent,
  ].map((w) => w.el);
}

/** A colour picker for the body or the light; the colours only act with RGB, so picking one turns it on. */
export function colourInput(kit: K, key: 'colour' | 'lightColour', label: string, onRgbOn: () => void): HTMLElement {
  const p = kit.p;
  const c = h('input', { type: 'color', value: p[key], id: `shading-${key}`, 'aria-label': label });
  c.addEventListener('input', () => {
    p[key] = c.value;
    if (!p.rgb) {
      p.rgb = true;
      kit.refresh();
      onRgbOn();
    }
    kit.changed();
  });
  kit.onRefresh(() => (c.value = p[key]));
  return h('label', { class: 'field' }, h('span', { text: label }), c);
}
