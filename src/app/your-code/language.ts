// The Your code panel's Language control: JavaScript runs as it always did; Python runs with
// Pyodide in the same sandbox (python-bundle.ts). Each language keeps its own code per function
// (Python's under "NAME.py", beside the JavaScript's "NAME"), and the page remembers the choice.
import type { CheckSpec, FunctionName } from '../../check/types.ts';
import { PROTOCOL } from '../../check/harness/protocol.ts';
import { BEGINS, ENDS } from '../../check/harness/common.ts';
import { python } from '../../check/harness/python.ts';
import { readStorage, writeStorage } from './store.ts';
import { h } from '../../ui/dom.ts';

export type Language = 'js' | 'python';
const LANGUAGE_NAMES: Record<Language, string> = { js: 'JavaScript', python: 'Python' };

/** The name a function's code is kept under in this language. */
export const keptName = (name: string, lang: Language): string => (lang === 'python' ? `${name}.py` : name);

/** The starter in this language: Python's is the part of the Python harness between its markers. */
export function starterOf(spec: CheckSpec, lang: Language): string {
  if (lang === 'js') return spec.starter;
  const proto = PROTOCOL[spec.name as FunctionName];
  if (!proto) return spec.starter;
  const lines = python.generate(spec, proto).split('\n');
  const from = lines.findIndex((l) => l.includes(BEGINS));
  const to = lines.findIndex((l) => l.includes(ENDS));
  return from >= 0 && to > from
    ? lines
        .slice(from + 1, to)
        .join('\n')
        .trim() + '\n'
    : spec.starter;
}

const key = (route: string) => `icg:code-lang:${route}`;
export const loadLanguage = (route: string): Language => (readStorage(key(route)) === 'python' ? 'python' : 'js');
export const saveLanguage = (route: string, lang: Language): void => void writeStorage(key(route), lang === 'js' ? null : lang);

/** The Language control's select. */
export function languageSelect(lang: Language, onChange: (l: Language) => void): HTMLSelectElement {
  const select = h(
    'select',
    { 'data-action': 'yc-language', onchange: (e: Event) => onChange((e.target as HTMLSelectElement).value as Language) },
    ...(['js', 'python'] as const).map((l) => h('option', { value: l, text: LANGUAGE_NAMES[l], selected: l === lang })),
  );
  return select as HTMLSelectElement;
}
