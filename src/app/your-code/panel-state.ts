// What the parts of the "Your code" panel share: the function and language chosen, the editor and
// the runner once loaded, the Run or Check under way, and the elements that show their results.
import { h, clear } from '../../ui/dom.ts';
import type { CodeEditor } from '../../ui/code-editor.ts';
import type { CodeHooks, PanelKit } from './types.ts';
import { loadLanguage, type Language } from './language.ts';
import { loadChosen } from './store.ts';
import type { RunnerPart } from './lazy.ts';

export interface PanelState {
  readonly kit: PanelKit;
  readonly hooks: CodeHooks[];
  readonly route: string;
  hook: CodeHooks;
  lang: Language;
  editor: CodeEditor | null; // made when the panel is first opened
  runner: RunnerPart | null;
  running: AbortController | null;
  readonly live: HTMLElement;
  readonly progress: HTMLElement;
  readonly out: HTMLElement;
  /** Enables the buttons for a Run or Check under way (on) or for none; set once the controls exist. */
  busy(on: boolean): void;
}

/** A panel's state for the lab's hooks, starting from the function and language last chosen on its page. */
export function panelState(kit: PanelKit, hooks: CodeHooks[]): PanelState {
  const route = hooks[0].spec.route;
  const chosen = loadChosen(route);
  return {
    kit,
    hooks,
    route,
    hook: hooks.find((hk) => hk.spec.name === chosen) ?? hooks[0],
    lang: loadLanguage(route),
    editor: null,
    runner: null,
    running: null,
    live: h('p', { class: 'visually-hidden', role: 'status', 'aria-live': 'polite', 'data-testid': 'yc-live' }),
    progress: h('p', { class: 'yc-progress', 'data-testid': 'yc-progress' }),
    out: h('div', { class: 'yc-out', 'data-testid': 'yc-out' }),
    busy: () => {},
  };
}

/** Tells a screen reader the text (emptied first, so that the same text is read again). */
export function say(p: PanelState, text: string): void {
  p.live.textContent = '';
  requestAnimationFrame(() => (p.live.textContent = text));
}

/** Replaces what the result column shows. */
export function show(p: PanelState, ...nodes: (Node | string)[]): void {
  clear(p.out);
  p.out.append(...nodes);
}
