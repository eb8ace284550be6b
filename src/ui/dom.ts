// Tiny DOM helpers. Text always goes in through textContent: no innerHTML with user text.
import { formatLimit, parseNumber } from '../formats/number.ts';
type Attrs = Record<string, string | number | boolean | undefined | null | EventListener>;
type Child = Node | string | number | null | undefined | false;

export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v as EventListener);
    else if (k === 'class') el.className = String(v);
    else if (k === 'text') el.textContent = String(v);
    else if (k in el && typeof v !== 'string') (el as unknown as Record<string, unknown>)[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(typeof c === 'number' ? String(c) : c);
  return el;
}

export function clear(el: Element): void {
  while (el.firstChild) el.removeChild(el.firstChild);
}

export interface NumberFieldOptions {
  step?: number;
  min?: number;
  max?: number;
  int?: boolean;
  id?: string;
  width?: string;
  /** Told why the text is refused (a sentence), or null once it is a valid number again. */
  onInvalid?: (why: string | null) => void;
}

/**
 * The check behind numberField, without the DOM: the whole text must be a finite number (plain
 * decimal or exponent notation), whole when `int`, inside [min, max]. Otherwise why it is not.
 * A field holds one number, so a single comma with no dot is a decimal comma: "3,5" is 3.5.
 */
export function parseFieldValue(
  text: string,
  opts: Pick<NumberFieldOptions, 'min' | 'max' | 'int'> = {},
): { ok: true; value: number } | { ok: false; why: string } {
  const v = parseNumber(text, { decimalComma: true });
  if (v === null) return { ok: false, why: text.trim() === '' ? 'empty' : 'not a number' };
  if (opts.int && !Number.isInteger(v)) return { ok: false, why: 'not a whole number' };
  if ((opts.min !== undefined && v < opts.min) || (opts.max !== undefined && v > opts.max))
    return {
      ok: false,
      why: `must be in [${opts.min !== undefined ? formatLimit(opts.min) : '−∞'}, ${opts.max !== undefined ? formatLimit(opts.max) : '∞'}]`,
    };
  return { ok: true, value: v };
}

/** A labelled number field. `onValue` gets only valid numbers; invalid text is marked, not lost. */
export function numberField(
  label: string,
  value: number,
  onValue: (v: number) => void,
  opts: NumberFieldOptions = {},
): { el: HTMLLabelElement; input: HTMLInputElement; set(v: number): void } {
  const input = h('input', {
    type: 'text',
    inputmode: 'decimal',
    value: String(value),
    id: opts.id,
    'aria-label': label,
    spellcheck: 'false',
    style: opts.width ? `width:${opts.width}` : undefined,
  });
  const el = h('label', { class: 'field' }, h('span', { text: label }), input);
  input.addEventListener('input', () => {
    const r = parseFieldValue(input.value, opts);
    input.classList.toggle('invalid', !r.ok);
    input.title = r.ok ? '' : r.why;
    input.setAttribute('aria-invalid', r.ok ? 'false' : 'true');
    opts.onInvalid?.(r.ok ? null : r.why);
    if (r.ok) onValue(r.value);
  });
  return {
    el,
    input,
    set(v: number) {
      if (document.activeElement !== input) {
        input.value = String(v);
        input.classList.remove('invalid');
      }
    },
  };
}

export function button(text: string, onClick: () => void, attrs: Attrs = {}): HTMLButtonElement {
  return h('button', { type: 'button', ...attrs, onclick: () => onClick() }, text);
}

/** A select for a choice that is not a page parameter; the same { el, input, set } shape as every widget. */
export function select(
  label: string,
  options: readonly (string | [string, string])[],
  value: string,
  onChange: (v: string) => void,
): { el: HTMLLabelElement; input: HTMLSelectElement; set(v: string): void } {
  const input = h('select', { 'aria-label': label });
  for (const o of options) {
    const [v, t] = Array.isArray(o) ? o : [o, o];
    input.append(h('option', { value: v, text: t }));
  }
  input.value = value;
  input.addEventListener('change', () => onChange(input.value));
  return { el: h('label', { class: 'field' }, h('span', { text: label }), input), input, set: (v) => (input.value = v) };
}
