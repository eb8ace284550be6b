// Widgets bound to one key of a page's parameter object. Every factory returns the same shape,
// { el, input, set }, and registers a refresh so that the control shows the parameter again after
// it changed from outside (a link, Back, a key), as lil-gui's updateDisplay does, also when the
// control has focus. Pages never reach into a widget with querySelector.
import { h, numberField, type NumberFieldOptions } from './dom.ts';

export interface Widget<E extends HTMLElement = HTMLElement, V = unknown> {
  /** The labelled element to put on the page. */
  el: HTMLElement;
  /** The control itself (for ids, focus, tests). */
  input: E;
  /** Shows a value; `force` also replaces what is typed in a focused control. */
  set(value: V, force?: boolean): void;
}

/** A parameter object and the refresh list of the controls bound to it. */
export interface Binding<P extends object> {
  readonly p: P;
  /** Called by a control after it wrote a new value into p. */
  changed(): void;
  /** Registers how a control shows p again. */
  onRefresh(fn: (force: boolean) => void): void;
}

type KeysOf<P, T> = { [K in keyof P]: P[K] extends T ? K : never }[keyof P] & string;

export function bindNumber<P extends object>(
  b: Binding<P>,
  key: KeysOf<P, number>,
  label: string,
  opts: NumberFieldOptions = {},
): Widget<HTMLInputElement, number> {
  const p = b.p as Record<string, number>;
  const f = numberField(label, p[key], (v) => ((p[key] = v), b.changed()), opts);
  const w: Widget<HTMLInputElement, number> = {
    el: f.el,
    input: f.input,
    set: (v, force = false) => showNumber(f.input, v, force, opts),
  };
  b.onRefresh((force) => w.set(p[key], force));
  return w;
}

export function bindSelect<P extends object>(
  b: Binding<P>,
  key: KeysOf<P, string>,
  label: string,
  options: readonly (string | readonly [string, string])[],
  attrs: { id?: string } = {},
): Widget<HTMLSelectElement, string> {
  const input = h('select', { 'aria-label': label, id: attrs.id });
  for (const o of options) {
    const [v, t] = typeof o === 'string' ? [o, o] : o;
    input.append(h('option', { value: v, text: t }));
  }
  return bound(b, key, input, 'value', h('label', { class: 'field' }, h('span', { text: label }), input));
}

export function bindCheck<P extends object>(
  b: Binding<P>,
  key: KeysOf<P, boolean>,
  label: string,
  attrs: { id?: string } = {},
): Widget<HTMLInputElement, boolean> {
  const input = h('input', { type: 'checkbox', id: attrs.id });
  return bound(b, key, input, 'checked', h('label', { class: 'check' }, input, h('span', { text: label })));
}

/** A select or checkbox bound to p[key] through one property of the control (value or checked). */
function bound<P extends object, E extends HTMLSelectElement | HTMLInputElement, K extends 'value' | 'checked'>(
  b: Binding<P>,
  key: string,
  input: E,
  prop: K,
  el: HTMLElement,
): Widget<E, E[K & keyof E]> {
  const p = b.p as Record<string, unknown>;
  const show = (v: unknown) => ((input as unknown as Record<string, unknown>)[prop] = v);
  show(p[key]);
  input.addEventListener('change', () => ((p[key] = (input as unknown as Record<string, unknown>)[prop]), b.changed()));
  b.onRefresh(() => show(p[key]));
  return { el, input, set: show };
}

/** A number field bound to one entry of a list parameter (a vector's coordinate, a matrix cell). */
export function bindNumberAt<P extends object>(
  b: Binding<P>,
  key: KeysOf<P, number[]>,
  index: number,
  label: string,
  opts: NumberFieldOptions = {},
): Widget<HTMLInputElement, number> {
  const list = () => (b.p as Record<string, number[]>)[key];
  const f = numberField(label, list()[index], (v) => ((list()[index] = v), b.changed()), opts);
  const w: Widget<HTMLInputElement, number> = { el: f.el, input: f.input, set: (v, force = false) => showNumber(f.input, v, force, opts) };
  b.onRefresh((force) => w.set(list()[index], force));
  return w;
}

function showNumber(input: HTMLInputElement, v: number, force: boolean, opts: NumberFieldOptions): void {
  if (!force && document.activeElement === input) return;
  input.value = String(v);
  input.classList.remove('invalid');
  input.setAttribute('aria-invalid', 'false');
  input.title = '';
  opts.onInvalid?.(null);
}

export interface VectorFieldOptions extends Omit<NumberFieldOptions, 'id'> {
  /** Each field's id, from its axis ('x', 'y', 'z') and index (0, 1, 2). */
  id(axis: string, index: number): string;
  /** Each field's label (default: its axis). */
  label?(axis: string): string;
  /** Shown before the three fields: a text ("a = ", muted) or an element. */
  caption?: string | HTMLElement;
  /** The class of the element around them. */
  class?: string;
  /** Where x is in the list (a triangle's second vertex: 3). */
  offset?: number;
}

export interface VectorField {
  el: HTMLElement;
  fields: Widget<HTMLInputElement, number>[];
}

/** Three number fields x, y, z bound to entries offset … offset + 2 of a list parameter (an eye, a gaze, a light, a vertex). */
export function bindVector<P extends object>(b: Binding<P>, key: KeysOf<P, number[]>, opts: VectorFieldOptions): VectorField {
  const { id, label = (a: string) => a, caption, offset = 0, class: cls, ...field } = opts;
  const fields = [...'xyz'].map((a, i) => bindNumberAt(b, key, offset + i, label(a), { ...field, id: id(a, i) }));
  const before = caption === undefined ? [] : [typeof caption === 'string' ? h('span', { class: 'muted', text: caption }) : caption];
  return { el: h('div', { class: cls }, ...before, ...fields.map((f) => f.el)), fields };
}
