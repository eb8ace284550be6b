// "Your code": the panel every lab page opens with one call, yourCode(kit, hooks). The student
// writes the lab's function in an editor (starting from the spec's starter), Runs it on the page's
// current input (their answer drawn beside ours), or Checks it on a few hundred cases (in a Web
// Worker, with a Stop button); a failing case, shrunk, can be put on the page. The code is kept per
// lab and function in localStorage (sync.ts), never in the link, and never runs before Run or Check.
// The editor and the runner are loaded when the panel is first opened (lazy.ts).
import { h, clear, button } from '../../ui/dom.ts';
import type { Json } from '../../check/types.ts';
import type { CodeHooks, PanelKit } from './types.ts';
import { loadPython } from './python-bundle.ts';
import { languageSelect, saveLanguage, starterOf, type Language } from './language.ts';
import { panelToggle } from './toggle.ts';
import { editorSync, type EditorSync } from './sync.ts';
import { pastePart } from './paste.ts';
import { loadEditor, loadRunner, loadFailure } from './lazy.ts';
import { runOnModEnter } from './keys.ts';
import { panelState, say, type PanelState } from './panel-state.ts';
import { CHECK_CASES, checkCases, comparePasted, runOnce } from './run.ts';
import './panel.css';

export type { PanelKit };

export function yourCode(kit: PanelKit, hooks: CodeHooks[]): HTMLElement | null {
  if (!hooks.length) return null;
  const p = panelState(kit, hooks);
  const signature = h('p', { class: 'yc-signature muted' });
  const slot = h('div', { class: 'yc-editor-slot' });
  const paste = h('div', { class: 'yc-paste-slot' });
  const sync = editorSync(kit, p.route, {
    hook: () => p.hook,
    editor: () => p.editor,
    choose,
    say: (t) => say(p, t),
    lang: () => p.lang,
    language: chooseLanguage,
  });
  const buttons = runButtons(p, sync);
  const chooserSelect = functionChooser(p, choose);
  const langSelect = languageSelect(p.lang, (l) => chooseLanguage(l));
  p.busy = (on) => {
    buttons.run.disabled = buttons.check.disabled = buttons.reset.disabled = on || !p.editor || !p.runner;
    buttons.stop.disabled = !on;
    if (chooserSelect) chooserSelect.disabled = on; // the function stays the one being checked
    langSelect.disabled = on;
  };
  kit.signal.addEventListener('abort', () => p.running?.abort(), { once: true });

  function choose(name: string) {
    p.hook = hooks.find((hk) => hk.spec.name === name) ?? p.hook;
    if (chooserSelect) chooserSelect.value = p.hook.spec.name;
    sync.chose(p.hook);
    p.editor?.setValue(sync.code());
    clear(p.out);
    describe(p, signature, paste);
  }
  function chooseLanguage(l: Language) {
    p.lang = langSelect.value = l;
    saveLanguage(p.route, l);
    choose(p.hook.spec.name);
    if (l === 'python')
      void loadPython((f) => (p.progress.textContent = f < 1 ? `Loading Python… ${Math.round(f * 100)} %` : '')).catch(() => {});
  }
  describe(p, signature, paste);
  const openEditor = editorOpener(p, sync, slot, () => !body.hidden);
  p.busy(false);

  const chooser = chooserSelect ? h('label', { class: 'yc-chooser' }, 'function ', chooserSelect) : null;
  const bar = h('div', { class: 'yc-bar' }, chooser ?? '', h('label', { class: 'yc-chooser' }, 'Language ', langSelect));
  const body = panelBody(p, [bar, signature], slot, buttons, paste);
  runOnModEnter(body, () => void (buttons.run.disabled || runOnce(p)));
  const { toggle, hint } = panelToggle(
    body,
    hooks.length > 1
      ? `Write your own ${hooks.map((hk) => hk.spec.name).join(', ')} and check them against ours.`
      : `Write your own ${p.hook.spec.signature} and check it against ours.`,
    () => (p.editor && p.runner ? p.editor.focus() : void openEditor()),
  );
  const section = h('section', { class: 'panel your-code', 'aria-label': 'your code panel' }, toggle, hint, body);
  kit.slot('code').append(section);
  return section;
}

interface RunButtons {
  run: HTMLButtonElement;
  check: HTMLButtonElement;
  stop: HTMLButtonElement;
  reset: HTMLButtonElement;
}

/** Run, Check, Stop and Reset to starter. */
function runButtons(p: PanelState, sync: EditorSync): RunButtons {
  return {
    run: button('Run', () => void runOnce(p), { 'data-action': 'yc-run', title: 'run your function on the page’s current input' }),
    check: button('Check', () => void checkCases(p), { 'data-action': 'yc-check', title: `check your function on ${CHECK_CASES} cases` }),
    stop: button('Stop', () => p.running?.abort(), { 'data-action': 'yc-stop', disabled: true }),
    reset: button(
      'Reset to starter',
      () => {
        if (!p.editor || !sync.reset(p.editor.getValue())) return;
        p.editor.setValue(starterOf(p.hook.spec, p.lang));
        say(p, 'Your code is the starter again; the code it replaced is in Earlier work.');
      },
      { class: 'small', 'data-action': 'yc-reset' },
    ),
  };
}

/** The function chooser, when the lab has several (null when it has one). */
function functionChooser(p: PanelState, choose: (name: string) => void): HTMLSelectElement | null {
  if (p.hooks.length < 2) return null;
  return h(
    'select',
    {
      'data-action': 'yc-function',
      onchange: (e: Event) => choose((e.target as HTMLSelectElement).value),
    },
    ...p.hooks.map((hk) => h('option', { value: hk.spec.name, text: hk.spec.signature, selected: hk === p.hook })),
  );
}

/** The signature line and the paste part for the chosen function and language. */
function describe(p: PanelState, signature: HTMLElement, paste: HTMLElement): void {
  const { hook, lang } = p;
  signature.textContent = `Write ${lang === 'python' ? `def ${hook.spec.name}(…) in Python 3` : `${hook.spec.signature} in plain JavaScript (export is optional)`}. Run tries it on the page’s input; Check tries ${CHECK_CASES} cases.`;
  clear(paste);
  const unread = () => clear(p.out); // an unreadable paste: the last verdict no longer stands
  if (hook.paste) paste.append(pastePart(hook.paste, (o) => void comparePasted(p, o), unread));
}

/** Loads the editor and the runner (once): "Loading the editor…" until then, a clear message if it fails. */
function editorOpener(p: PanelState, sync: EditorSync, slot: HTMLElement, shown: () => boolean): () => Promise<void> {
  let loading = false;
  async function openEditor() {
    if ((p.editor && p.runner) || loading) return;
    loading = true;
    clear(slot);
    slot.append(h('p', { class: 'yc-editor-state muted', role: 'status', 'data-testid': 'yc-loading', text: 'Loading the editor…' }));
    p.busy(false);
    try {
      const [ed, rn] = await Promise.all([loadEditor(), loadRunner()]);
      if (p.kit.signal.aborted) return;
      p.runner = rn;
      if (!p.editor) {
        const made = (p.editor = ed.codeEditor(sync.code(), { label: 'your code', describedBy: 'yc-keys' }));
        made.onChange((text) => sync.keep(text));
        p.kit.signal.addEventListener('abort', () => made.destroy(), { once: true });
      }
      clear(slot);
      slot.append(p.editor.el);
      p.busy(false);
      if (shown()) p.editor.focus();
    } catch (e) {
      if (p.kit.signal.aborted) return;
      const text = loadFailure('editor', e);
      clear(slot);
      slot.append(
        h(
          'div',
          { class: 'yc-editor-state yc-problem', role: 'alert', 'data-testid': 'yc-load-failed' },
          h('p', { text }),
          button('Try again', () => void openEditor(), { class: 'small', 'data-action': 'yc-load-again' }),
        ),
      );
      say(p, text);
    } finally {
      loading = false;
    }
  }
  return openEditor;
}

/** The panel's body (hidden until opened): the bars, the editor with its buttons, the results, the paste part. */
function panelBody(p: PanelState, top: HTMLElement[], slot: HTMLElement, b: RunButtons, paste: HTMLElement): HTMLElement {
  return h(
    'div',
    { class: 'yc-body', id: `yc-body-${p.route}`, hidden: true },
    ...top,
    h(
      'div',
      { class: 'yc-cols' },
      h(
        'div',
        { class: 'yc-editor-col' },
        slot,
        // after the editor, so that Tab reaches them once the code is written
        h('div', { class: 'yc-bar' }, b.run, b.check, b.stop, b.reset),
        h('p', { class: 'yc-keys muted', id: 'yc-keys', text: 'Tab indents; Escape, then Tab, leaves the editor. Ctrl+Enter runs.' }),
      ),
      h('div', { class: 'yc-result-col' }, p.progress, p.out),
    ),
    paste,
    p.live,
  );
}

export type { Json };
