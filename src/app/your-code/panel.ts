// "Your code": the panel every lab page opens with one call, yourCode(kit, hooks). The student
// writes the lab's function in an editor (starting from the spec's starter), Runs it on the page's
// current input (their answer drawn beside ours), or Checks it on a few hundred cases (in a Web
// Worker, with a Stop button); a failing case, shrunk, can be put on the page. The code is kept per
// lab and function in localStorage (sync.ts), never in the link, and never runs before Run or Check.
// The editor and the runner are loaded when the panel is first opened (lazy.ts).
import { h, clear, button } from '../../ui/dom.ts';
import type { CodeEditor } from '../../ui/code-editor.ts';
import type { Caller, Json, Outcome } from '../../check/types.ts';
import type { CodeHooks, PanelKit } from './types.ts';
import { openSandbox, loadPython } from './python-bundle.ts';
import { languageSelect, loadLanguage, saveLanguage, starterOf, type Language } from './language.ts';
import { panelToggle } from './toggle.ts';
import { consoleView } from './console-view.ts';
import { loadChosen } from './store.ts';
import { editorSync } from './sync.ts';
import { callText, sideBySide, verdictView } from './verdict.ts';
import { pastePart } from './paste.ts';
import { loadEditor, loadRunner, loadFailure, type RunnerPart } from './lazy.ts';
import { runOnModEnter } from './keys.ts';
import './panel.css';

export type { PanelKit };

export const CHECK_CASES = 300;
export const CHECK_DEADLINE_MS = 60_000;

export function yourCode(kit: PanelKit, hooks: CodeHooks[]): HTMLElement | null {
  if (!hooks.length) return null;
  const route = hooks[0].spec.route;
  const chosen = loadChosen(route);
  let hook = hooks.find((hk) => hk.spec.name === chosen) ?? hooks[0];
  let lang: Language = loadLanguage(route);

  const live = h('p', { class: 'visually-hidden', role: 'status', 'aria-live': 'polite', 'data-testid': 'yc-live' });
  const say = (text: string) => {
    live.textContent = '';
    requestAnimationFrame(() => (live.textContent = text));
  };
  const signature = h('p', { class: 'yc-signature muted' });
  let editor: CodeEditor | null = null; // made when the panel is first opened
  let runner: RunnerPart | null = null;
  const slot = h('div', { class: 'yc-editor-slot' });
  const sync = editorSync(kit, route, { hook: () => hook, editor: () => editor, choose, say, lang: () => lang, language: chooseLanguage });

  const progress = h('p', { class: 'yc-progress', 'data-testid': 'yc-progress' });
  const out = h('div', { class: 'yc-out', 'data-testid': 'yc-out' });
  const show = (...nodes: (Node | string)[]) => (clear(out), out.append(...nodes));

  /** Our answer beside the student's outcome for the page's current input. */
  const showAnswer = (
    judgeOutcome: RunnerPart['judgeOutcome'],
    outcome: Outcome,
    from: string,
    against: Pick<CodeHooks, 'spec' | 'current'> = hook, // paste mode may compare with another case (lab 6: the whole curve)
  ) => {
    const input = against.current();
    if (typeof input === 'string') return show(h('p', { class: 'yc-problem', text: input }));
    const spec = against.spec;
    const r = judgeOutcome(spec, input, outcome);
    const call = callText(spec, spec.args ? spec.args(input) : input); // the arguments the function got
    const text = `${from} for ${call}: ${r.ok ? 'the same as ours' : r.why}${r.note ? ` (${r.note})` : ''}.`;
    // every pixel drawn and counted, as the verdict judged them (the case's got may hold the first 200 only)
    const got = outcome.kind === 'pixels' ? outcome.pixels : (r.got ?? null);
    show(
      h('p', { class: `yc-verdict-line ${r.ok ? 'good' : 'bad'}`, 'data-testid': 'yc-run', text }),
      sideBySide(spec, spec.expected(input), got, `ours and yours for ${call}`, r),
    );
    say(text);
  };

  let running: AbortController | null = null;
  const runBtn = button('Run', () => void run(), { 'data-action': 'yc-run', title: 'run your function on the page’s current input' });
  const checkBtn = button('Check', () => void check(), { 'data-action': 'yc-check', title: `check your function on ${CHECK_CASES} cases` });
  const stopBtn = button('Stop', () => stop(), { 'data-action': 'yc-stop', disabled: true });
  const resetBtn = button(
    'Reset to starter',
    () => {
      if (!editor || !sync.reset(editor.getValue())) return;
      editor.setValue(starterOf(hook.spec, lang));
      say('Your code is the starter again; the code it replaced is in Earlier work.');
    },
    { class: 'small', 'data-action': 'yc-reset' },
  );
  const busy = (on: boolean) => {
    runBtn.disabled = checkBtn.disabled = resetBtn.disabled = on || !editor || !runner;
    stopBtn.disabled = !on;
    if (chooserSelect) chooserSelect.disabled = on; // the function stays the one being checked
    langSelect.disabled = on;
  };
  const stop = () => running?.abort();
  kit.signal.addEventListener('abort', stop, { once: true });

  const sandboxOf = async (signal: AbortSignal) => {
    const sb = await openSandbox(lang, editor!.getValue(), hook.spec.name, signal, (t) => (progress.textContent = t));
    if (typeof sb !== 'string') return sb;
    progress.textContent = '';
    show(h('p', { class: 'yc-problem', role: 'alert', text: sb }));
    return null;
  };
  async function run() {
    const input = hook.current();
    if (typeof input === 'string') return show(h('p', { class: 'yc-problem', text: input }));
    if (!editor || !runner) return;
    const { judgeOutcome } = runner;
    const ac = (running = new AbortController());
    busy(true);
    progress.textContent = 'Running your code…';
    const sandbox = await sandboxOf(ac.signal);
    if (!sandbox) return void ((running = null), busy(false));
    try {
      const outcome = await sandbox.call(hook.spec.style, hook.spec.args ? hook.spec.args(input) : input);
      if (!ac.signal.aborted) showAnswer(judgeOutcome, outcome, 'Your result');
      out.append(...consoleView(sandbox.printed()));
      progress.textContent = ac.signal.aborted ? 'Stopped.' : '';
    } finally {
      sandbox.dispose();
      running = null;
      busy(false);
    }
  }

  async function check() {
    if (!editor || !runner) return;
    const { runCheck } = runner;
    const spec = hook.spec;
    const ac = (running = new AbortController());
    busy(true);
    clear(out);
    progress.textContent = `Checking ${spec.name} on ${CHECK_CASES} cases…`;
    say(progress.textContent);
    const sandbox = await sandboxOf(ac.signal);
    if (!sandbox) return void ((running = null), busy(false));
    let timedOut = false;
    const seen = new Map<string, Outcome>(); // the last outcomes by arguments: the failing case's every pixel
    const caller: Caller = {
      async call(style, args, signal, limit) {
        const o = await sandbox.call(style, args, signal, limit);
        const k = JSON.stringify(args);
        seen.delete(k);
        seen.set(k, o);
        if (seen.size > 64) seen.delete(seen.keys().next().value as string);
        if (o.kind === 'timeout') {
          timedOut = true; // an endless loop: stop here
          ac.abort();
        }
        return o;
      },
    };
    let stoppedByUser = false;
    ac.signal.addEventListener('abort', () => (stoppedByUser = !timedOut), { once: true });
    try {
      let v = await runCheck(spec, caller, {
        cases: CHECK_CASES,
        deadlineMs: CHECK_DEADLINE_MS,
        signal: ac.signal,
        onProgress: (done, total) => (progress.textContent = `Checking ${spec.name}: case ${done} of ${total}…`),
      });
      if (kit.signal.aborted) return;
      const f = v.firstFailure;
      const full = f && seen.get(JSON.stringify(f.input));
      if (f && full?.kind === 'pixels') v = { ...v, firstFailure: { ...f, got: full.pixels } };
      const view = verdictView(spec, v, { stoppedByUser, timedOut, show: (input) => hook.show(input) });
      progress.textContent = '';
      show(view.el, ...consoleView(sandbox.printed()));
      say(view.say);
    } catch (e) {
      show(h('p', { class: 'yc-problem', text: `The check failed: ${e instanceof Error ? e.message : String(e)}` }));
    } finally {
      sandbox.dispose();
      running = null;
      busy(false);
    }
  }

  // the function chooser, when the lab has several
  const chooserSelect =
    hooks.length > 1
      ? h(
          'select',
          {
            'data-action': 'yc-function',
            onchange: (e: Event) => choose((e.target as HTMLSelectElement).value),
          },
          ...hooks.map((hk) => h('option', { value: hk.spec.name, text: hk.spec.signature, selected: hk === hook })),
        )
      : null;
  function choose(name: string) {
    hook = hooks.find((hk) => hk.spec.name === name) ?? hook;
    if (chooserSelect) chooserSelect.value = hook.spec.name;
    sync.chose(hook);
    editor?.setValue(sync.code());
    clear(out);
    describe();
  }
  const chooser = chooserSelect ? h('label', { class: 'yc-chooser' }, 'function ', chooserSelect) : null;
  const langSelect = languageSelect(lang, (l) => chooseLanguage(l));
  function chooseLanguage(l: Language) {
    lang = langSelect.value = l;
    saveLanguage(route, l);
    choose(hook.spec.name);
    if (l === 'python')
      void loadPython((f) => (progress.textContent = f < 1 ? `Loading Python… ${Math.round(f * 100)} %` : '')).catch(() => {});
  }
  const paste = h('div', { class: 'yc-paste-slot' });
  const describe = () => {
    signature.textContent = `Write ${lang === 'python' ? `def ${hook.spec.name}(…) in Python 3` : `${hook.spec.signature} in plain JavaScript (export is optional)`}. Run tries it on the page’s input; Check tries ${CHECK_CASES} cases.`;
    clear(paste);
    const unread = () => clear(out); // an unreadable paste: the last verdict no longer stands
    if (hook.paste) paste.append(pastePart(hook.paste, (o) => void compareOutput(o), unread));
  };
  describe();

  /** Paste mode needs the runner only (a student who writes C++ needs no editor). */
  async function compareOutput(o: Outcome) {
    try {
      runner ??= await loadRunner();
    } catch (e) {
      return show(h('p', { class: 'yc-problem', role: 'alert', text: loadFailure('checker', e) }));
    }
    if (!kit.signal.aborted) showAnswer(runner.judgeOutcome, o, 'Your program’s output', hook.paste?.against ?? hook);
  }

  /** Loads the editor and the runner (once): "Loading the editor…" until then, a clear message if it fails. */
  let loading = false;
  async function openEditor() {
    if ((editor && runner) || loading) return;
    loading = true;
    clear(slot);
    slot.append(h('p', { class: 'yc-editor-state muted', role: 'status', 'data-testid': 'yc-loading', text: 'Loading the editor…' }));
    busy(false);
    try {
      const [ed, rn] = await Promise.all([loadEditor(), loadRunner()]);
      if (kit.signal.aborted) return;
      runner = rn;
      if (!editor) {
        const made = (editor = ed.codeEditor(sync.code(), { label: 'your code', describedBy: 'yc-keys' }));
        made.onChange((text) => sync.keep(text));
        kit.signal.addEventListener('abort', () => made.destroy(), { once: true });
      }
      clear(slot);
      slot.append(editor.el);
      busy(false);
      if (!body.hidden) editor.focus();
    } catch (e) {
      if (kit.signal.aborted) return;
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
      say(text);
    } finally {
      loading = false;
    }
  }
  busy(false);

  const body = h(
    'div',
    { class: 'yc-body', id: `yc-body-${route}`, hidden: true },
    h('div', { class: 'yc-bar' }, chooser ?? '', h('label', { class: 'yc-chooser' }, 'Language ', langSelect)),
    signature,
    h(
      'div',
      { class: 'yc-cols' },
      h(
        'div',
        { class: 'yc-editor-col' },
        slot,
        // after the editor, so that Tab reaches them once the code is written
        h('div', { class: 'yc-bar' }, runBtn, checkBtn, stopBtn, resetBtn),
        h('p', { class: 'yc-keys muted', id: 'yc-keys', text: 'Tab indents; Escape, then Tab, leaves the editor. Ctrl+Enter runs.' }),
      ),
      h('div', { class: 'yc-result-col' }, progress, out),
    ),
    paste,
    live,
  );
  runOnModEnter(body, () => void (runBtn.disabled || run()));
  const { toggle, hint } = panelToggle(
    body,
    hooks.length > 1
      ? `Write your own ${hooks.map((hk) => hk.spec.name).join(', ')} and check them against ours.`
      : `Write your own ${hook.spec.signature} and check it against ours.`,
    () => (editor && runner ? editor.focus() : void openEditor()),
  );
  const section = h('section', { class: 'panel your-code', 'aria-label': 'your code panel' }, toggle, hint, body);
  kit.root.append(section);
  return section;
}

export type { Json };
