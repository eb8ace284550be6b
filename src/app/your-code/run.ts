// Run and Check on the "Your code" panel: the student's function in the sandbox on the page's current
// input (its answer beside ours) or on CHECK_CASES cases (the verdict, a failing case shrunk).
import { h, clear } from '../../ui/dom.ts';
import type { Caller, Outcome } from '../../check/types.ts';
import type { CodeHooks } from './types.ts';
import { openSandbox } from './python-bundle.ts';
import { consoleView } from './console-view.ts';
import { callText, sideBySide, verdictView } from './verdict.ts';
import { loadRunner, loadFailure, type RunnerPart } from './lazy.ts';
import { say, show, type PanelState } from './panel-state.ts';

export const CHECK_CASES = 300;
const CHECK_DEADLINE_MS = 60_000;

type Sandbox = Exclude<Awaited<ReturnType<typeof openSandbox>>, string>;

/** Our answer beside the student's outcome for the page's current input. */
function showAnswer(
  p: PanelState,
  judgeOutcome: RunnerPart['judgeOutcome'],
  outcome: Outcome,
  from: string,
  against: Pick<CodeHooks, 'spec' | 'current'> = p.hook, // paste mode may compare with another case (lab 6: the whole curve)
): void {
  const input = against.current();
  if (typeof input === 'string') return show(p, h('p', { class: 'yc-problem', text: input }));
  const spec = against.spec;
  const r = judgeOutcome(spec, input, outcome);
  const call = callText(spec, spec.args ? spec.args(input) : input); // the arguments the function got
  const text = `${from} for ${call}: ${r.ok ? 'the same as ours' : r.why}${r.note ? ` (${r.note})` : ''}.`;
  // every pixel drawn and counted, as the verdict judged them (the case's got may hold the first 200 only)
  const got = outcome.kind === 'pixels' ? outcome.pixels : (r.got ?? null);
  show(
    p,
    h('p', { class: `yc-verdict-line ${r.ok ? 'good' : 'bad'}`, 'data-testid': 'yc-run', text }),
    sideBySide(spec, spec.expected(input), got, `ours and yours for ${call}`, r),
  );
  say(p, text);
}

/** The sandbox over the editor's code, or null with the reason shown when it cannot start. */
async function sandboxOf(p: PanelState, signal: AbortSignal): Promise<Sandbox | null> {
  const sb = await openSandbox(p.lang, p.editor!.getValue(), p.hook.spec.name, signal, (t) => (p.progress.textContent = t));
  if (typeof sb !== 'string') return sb;
  p.progress.textContent = '';
  show(p, h('p', { class: 'yc-problem', role: 'alert', text: sb }));
  return null;
}

/** Run: the student's function on the page's current input, its answer beside ours. */
export async function runOnce(p: PanelState): Promise<void> {
  const input = p.hook.current();
  if (typeof input === 'string') return show(p, h('p', { class: 'yc-problem', text: input }));
  if (!p.editor || !p.runner) return;
  const { judgeOutcome } = p.runner;
  const ac = (p.running = new AbortController());
  p.busy(true);
  p.progress.textContent = 'Running your code…';
  const sandbox = await sandboxOf(p, ac.signal);
  if (!sandbox) return void ((p.running = null), p.busy(false));
  try {
    const outcome = await sandbox.call(p.hook.spec.style, p.hook.spec.args ? p.hook.spec.args(input) : input);
    if (!ac.signal.aborted) showAnswer(p, judgeOutcome, outcome, 'Your result');
    p.out.append(...consoleView(sandbox.printed()));
    p.progress.textContent = ac.signal.aborted ? 'Stopped.' : '';
  } finally {
    sandbox.dispose();
    p.running = null;
    p.busy(false);
  }
}

/** A caller into the sandbox that keeps the last outcomes by arguments (the failing case's every pixel) and calls onTimeout at an endless loop. */
function keepingCaller(sandbox: Sandbox, seen: Map<string, Outcome>, onTimeout: () => void): Caller {
  return {
    async call(style, args, signal, limit) {
      const o = await sandbox.call(style, args, signal, limit);
      const k = JSON.stringify(args);
      seen.delete(k);
      seen.set(k, o);
      if (seen.size > 64) seen.delete(seen.keys().next().value as string);
      if (o.kind === 'timeout') onTimeout();
      return o;
    },
  };
}

/** Check: the student's function on CHECK_CASES cases, then the verdict with the first failure's every pixel. */
export async function checkCases(p: PanelState): Promise<void> {
  if (!p.editor || !p.runner) return;
  const { runCheck } = p.runner;
  const spec = p.hook.spec;
  const ac = (p.running = new AbortController());
  p.busy(true);
  clear(p.out);
  p.progress.textContent = `Checking ${spec.name} on ${CHECK_CASES} cases…`;
  say(p, p.progress.textContent);
  const sandbox = await sandboxOf(p, ac.signal);
  if (!sandbox) return void ((p.running = null), p.busy(false));
  let timedOut = false;
  const seen = new Map<string, Outcome>();
  const caller = keepingCaller(sandbox, seen, () => {
    timedOut = true; // an endless loop: stop here
    ac.abort();
  });
  let stoppedByUser = false;
  ac.signal.addEventListener('abort', () => (stoppedByUser = !timedOut), { once: true });
  try {
    let v = await runCheck(spec, caller, {
      cases: CHECK_CASES,
      deadlineMs: CHECK_DEADLINE_MS,
      signal: ac.signal,
      onProgress: (done, total) => (p.progress.textContent = `Checking ${spec.name}: case ${done} of ${total}…`),
    });
    if (p.kit.signal.aborted) return;
    const f = v.firstFailure;
    const full = f && seen.get(JSON.stringify(f.input));
    if (f && full?.kind === 'pixels') v = { ...v, firstFailure: { ...f, got: full.pixels } };
    const view = verdictView(spec, v, { stoppedByUser, timedOut, show: (input) => p.hook.show(input) });
    p.progress.textContent = '';
    show(p, view.el, ...consoleView(sandbox.printed()));
    say(p, view.say);
  } catch (e) {
    show(p, h('p', { class: 'yc-problem', text: `The check failed: ${e instanceof Error ? e.message : String(e)}` }));
  } finally {
    sandbox.dispose();
    p.running = null;
    p.busy(false);
  }
}

/** Paste mode: a program's pasted output judged against ours; it needs the runner only (a student who writes C++ needs no editor). */
export async function comparePasted(p: PanelState, o: Outcome): Promise<void> {
  try {
    p.runner ??= await loadRunner();
  } catch (e) {
    return show(p, h('p', { class: 'yc-problem', role: 'alert', text: loadFailure('checker', e) }));
  }
  if (!p.kit.signal.aborted) showAnswer(p, p.runner.judgeOutcome, o, 'Your program’s output', p.hook.paste?.against ?? p.hook);
}
