// numberField (src/ui/dom.ts): whatever is typed, onValue only ever gets a finite number that
// satisfies the field's int / min / max; refused text stays in the field, marked, with a reason.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import fc from 'fast-check';
import { numberField, parseFieldValue } from '../../../src/ui/dom.ts';

/** Just enough of the DOM for h() and numberField: elements, attributes, classes, input events. */
class FakeElement {
  className = '';
  textContent = '';
  value = '';
  title = '';
  children: unknown[] = [];
  attrs = new Map<string, string>();
  listeners = new Map<string, (() => void)[]>();
  classList = {
    toggle: (c: string, on: boolean) => {
      const s = new Set(this.className.split(' ').filter(Boolean));
      if (on) s.add(c);
      else s.delete(c);
      this.className = [...s].join(' ');
    },
    remove: (c: string) => this.classList.toggle(c, false),
    contains: (c: string) => this.className.split(' ').includes(c),
  };
  constructor(readonly tagName: string) {}
  setAttribute(k: string, v: string) {
    if (k === 'value') this.value = v;
    this.attrs.set(k, v);
  }
  getAttribute(k: string) {
    return this.attrs.get(k) ?? null;
  }
  addEventListener(t: string, fn: () => void) {
    this.listeners.set(t, [...(this.listeners.get(t) ?? []), fn]);
  }
  append(...c: unknown[]) {
    this.children.push(...c);
  }
  type(text: string) {
    this.value = text;
    for (const fn of this.listeners.get('input') ?? []) fn();
  }
}
const g = globalThis as unknown as { document?: unknown };
let saved: unknown;
beforeAll(() => {
  saved = g.document;
  g.document = { createElement: (t: string) => new FakeElement(t.toUpperCase()), activeElement: null };
});
afterAll(() => {
  g.document = saved;
});

const typed = fc.oneof(
  fc.string({ maxLength: 30 }),
  fc.double().map(String),
  fc.integer({ min: -1e6, max: 1e6 }).map(String),
  fc.constantFrom(
    'NaN',
    'Infinity',
    '-Infinity',
    '1e999',
    '0x1F',
    '1_000',
    '1,5',
    ' 7 ',
    '',
    '-',
    '.',
    '1e',
    '+.5e-3',
    '٣',
    '0b1',
    '5.',
    '-0',
  ),
);
const opts = fc.record({
  int: fc.boolean(),
  min: fc.option(fc.integer({ min: -1000, max: 0 }), { nil: undefined }),
  max: fc.option(fc.integer({ min: 0, max: 1000 }), { nil: undefined }),
});

describe('numberField', () => {
  it('property: only valid numbers reach onValue; the last valid value survives any garbage', () => {
    fc.assert(
      fc.property(opts, fc.array(typed, { minLength: 1, maxLength: 12 }), (o, inputs) => {
        const got: number[] = [];
        const f = numberField('x', 0, (v) => got.push(v), o);
        const input = f.input as unknown as FakeElement;
        for (const t of inputs) {
          const before = got.length;
          input.type(t);
          const ok = got.length > before;
          expect(input.classList.contains('invalid')).toBe(!ok);
          expect(input.getAttribute('aria-invalid')).toBe(ok ? 'false' : 'true');
          expect(input.value).toBe(t); // what was typed is never replaced
          if (!ok) expect(input.title.length).toBeGreaterThan(0);
        }
        for (const v of got) {
          expect(Number.isFinite(v)).toBe(true);
          if (o.int) expect(Number.isInteger(v)).toBe(true);
          if (o.min !== undefined) expect(v).toBeGreaterThanOrEqual(o.min);
          if (o.max !== undefined) expect(v).toBeLessThanOrEqual(o.max);
        }
      }),
      { numRuns: 400 },
    );
  });
  it('property: every in-range number typed in its usual spellings is taken as that number', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        for (const t of [String(x), x.toExponential(), ` ${x} `]) {
          const r = parseFieldValue(t, { min: -1e6, max: 1e6 });
          expect(r).toEqual({ ok: true, value: Number(t) });
        }
      }),
    );
  });
  it('onInvalid hears why, and null once the text is valid again', () => {
    const heard: (string | null)[] = [];
    const f = numberField('x1', 5, () => {}, { int: true, min: 0, max: 399, onInvalid: (w) => heard.push(w) });
    const input = f.input as unknown as FakeElement;
    for (const t of ['abc', '400', '2.5', '12']) input.type(t);
    expect(heard).toEqual(['not a number', 'must be in [0, 399]', 'not a whole number', null]);
  });
});

describe('decimal comma', () => {
  it('a field holding one number takes "3,5" as 3.5, in every spelling a dot would have', () => {
    expect(parseFieldValue('3,5')).toEqual({ ok: true, value: 3.5 });
    expect(parseFieldValue(' -0,25 ')).toEqual({ ok: true, value: -0.25 });
    expect(parseFieldValue(',5')).toEqual({ ok: true, value: 0.5 });
    expect(parseFieldValue('1,5e3')).toEqual({ ok: true, value: 1500 });
    expect(parseFieldValue('2,', { int: true })).toEqual({ ok: true, value: 2 });
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        if (!String(x).includes('.')) return;
        expect(parseFieldValue(String(x).replace('.', ','))).toEqual({ ok: true, value: x });
      }),
    );
  });
  it('two separators, a comma and a dot, or a comma alone are still refused, with a reason', () => {
    for (const t of ['1,2,3', '1.5,3', '1,5.3', ',', '-,', '1,,5', ',e5']) expect(parseFieldValue(t)).toMatchObject({ ok: false });
    expect(parseFieldValue('3,5', { int: true })).toEqual({ ok: false, why: 'not a whole number' });
  });
});
