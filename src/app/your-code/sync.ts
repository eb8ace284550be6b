// The panel's editor and the code kept in the browser, in step: every edit is kept (or the notice
// says why not), another tab's newer code is shown when this editor has nothing unsaved (else it
// goes into Earlier work before this tab's next write), Reset to starter and a restore from
// Earlier work keep what they replace. The chosen function is kept per page.
import type { CodeEditor } from '../../ui/code-editor.ts';
import type { CodeHooks, PanelKit } from './types.ts';
import { codeKey, saveChosen } from './store.ts';
import { codeKeeper, onCodeRestored, type CodeKeeper } from './keep.ts';
import { keptName, starterOf, type Language } from './language.ts';

export interface EditorSync {
  /** What the editor shows for the current function: the kept code, or the starter. */
  code(): string;
  /** The editor's text changed (typed): keep it. */
  keep(text: string): void;
  /** Reset to starter: the replaced code goes into Earlier work first; false when it could not. */
  reset(text: string): boolean;
  /** The chooser picked another function. */
  chose(hook: CodeHooks): void;
}

export function editorSync(
  kit: PanelKit,
  route: string,
  o: {
    hook(): CodeHooks;
    editor(): CodeEditor | null;
    choose(name: string): void;
    say(text: string): void;
    lang?(): Language;
    language?(l: Language): void;
  },
): EditorSync {
  const lang = () => o.lang?.() ?? 'js';
  const starter = () => starterOf(o.hook().spec, lang());
  const keeperOf = (hk: CodeHooks) => codeKeeper(route, keptName(hk.spec.name, lang()), starterOf(hk.spec, lang()));
  let keeper: CodeKeeper = keeperOf(o.hook());
  const shown = () => keeper.kept ?? starter();

  const keep = (text: string) => {
    const refused = keeper.save(text);
    const long = !!refused && refused.includes('characters long');
    kit.notice(
      'your-code',
      refused
        ? `Your code is not kept in this browser: ${refused}. The last kept version stays; ${
            long ? 'shorten the code to keep it' : 'copy this text somewhere safe before you leave the page'
          }.`
        : null,
      'warn',
    );
  };

  // another tab wrote this function's code
  const heard = (e: StorageEvent) => {
    const hook = o.hook();
    const ed = o.editor();
    if (e.key !== codeKey(route, keptName(hook.spec.name, lang())) || !ed || e.newValue === keeper.kept) return;
    const name = hook.spec.name;
    if (ed.getValue() === shown()) {
      ed.setValue(e.newValue ?? starter());
      keeper.heard(e.newValue);
      kit.notice('your-code-tab', `Your code of ${name} was changed in another tab: the editor shows that version now.`, 'info');
    } else
      kit.notice(
        'your-code-tab',
        `Your code of ${name} was changed in another tab. This editor keeps yours; the other tab’s goes into Earlier work when yours is kept.`,
        'info',
      );
  };
  addEventListener('storage', heard);
  kit.signal.addEventListener('abort', () => removeEventListener('storage', heard), { once: true });

  // a version restored from Earlier work (the tools bar)
  const off = onCodeRestored((r, kept, code) => {
    if (r !== route) return;
    // Python's code is kept as NAME.py: restored into Python, the JavaScript's left as it was
    const name = kept.replace(/\.py$/, '');
    const l: Language = name === kept ? 'js' : 'python';
    if (l !== lang()) o.language?.(l);
    if (name !== o.hook().spec.name) o.choose(name);
    o.editor()?.setValue(code);
    keeper.heard(code);
    kit.notice('your-code', null);
    o.say(`Your code of ${name} is the restored version.`);
  });
  kit.signal.addEventListener('abort', off, { once: true });

  return {
    code: shown,
    keep,
    reset(text) {
      const refused = keeper.replace(text, null, 'reset');
      kit.notice(
        'your-code',
        refused ? `Reset to starter did not happen: your code could not be kept in Earlier work first (${refused}).` : null,
        'warn',
      );
      return !refused;
    },
    chose(hook) {
      keeper = keeperOf(hook);
      saveChosen(route, hook.spec.name);
      kit.notice('your-code', null);
      kit.notice('your-code-tab', null);
    },
  };
}
