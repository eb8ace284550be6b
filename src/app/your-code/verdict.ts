// The words of a check's verdict and of one answer: "300 of 300 cases passed", or the first failing
// case (shrunk) with expected and got side by side and a button that puts it on the page.
import { h } from '../../ui/dom.ts';
import type { CheckSpec, Json, Problem, Verdict } from '../../check/types.ts';
import { pixelPairs, pixelView, valueView } from './compare.ts';

/** The call as the student would write it: line(0, 0, 3, 1). */
export function callText(spec: CheckSpec, input: Json[]): string {
  if (spec.call) return spec.call(input);
  const args = input.map((a) => JSON.stringify(a)).join(', ');
  return `${spec.name}(${args}${spec.style === 'pixels' ? (args ? ', setPixel' : 'setPixel') : ''})`;
}

/** What a case that gave no answer says (the runner's problem: a time-out, a throw…), or null for an answer, whatever its shape. */
export function gotProblem(r: { got: Json; problem?: Problem }): string | null {
  const got = r.got && typeof r.got === 'object' && !Array.isArray(r.got) ? r.got : {};
  switch (r.problem) {
    case 'timeout':
      return `Your code ran out of time: no answer within ${String(got.timeout)} ms (an endless loop?). It was stopped.`;
    case 'memory':
      return 'Your code ran out of memory. It was stopped.';
    case 'output':
      return `Your code ${String(got.error).replace(/^setPixel called/, 'called setPixel')}. It was stopped.`;
    case 'error':
      return `Your code threw: ${String(got.error)}`;
    default:
      return null;
  }
}

/**
 * Expected and got side by side: the pixel picture, or the value table. `result` says whether the
 * case gave no answer (its problem) and, in paste mode, the precision of each printed number.
 */
export function sideBySide(
  spec: CheckSpec,
  expected: Json,
  got: Json,
  label: string,
  result: { problem?: Problem; within?: Json } = {},
): HTMLElement {
  const problem = gotProblem({ got, problem: result.problem });
  if (problem) return h('p', { class: 'yc-problem', 'data-testid': 'yc-problem', text: problem });
  const ours = spec.style === 'pixels' ? pixelPairs(expected) : null;
  const theirs = spec.style === 'pixels' ? pixelPairs(got) : null;
  if (ours && theirs)
    return pixelView(ours, theirs, label, Array.isArray(got) ? got.filter((p) => Array.isArray(p)).length : theirs.length);
  return valueView(expected, got, result.within);
}

export interface VerdictView {
  el: HTMLElement;
  /** One sentence for the live region. */
  say: string;
}

/** The verdict's first sentence: how many cases passed, or why the check stopped. */
function verdictSentence(
  spec: CheckSpec,
  v: Verdict,
  f: NonNullable<Verdict['firstFailure']> | null,
  how: { stoppedByUser: boolean; timedOut: boolean },
): string {
  if (f?.problem === 'timeout') return `Out of time: ${callText(spec, f.input)} did not answer in time, so the check stopped there.`;
  if (f?.problem === 'output' && v.stopped === 'output')
    return `Too many pixels: ${callText(spec, f.input)} ${String((f.got as { error?: Json }).error).replace(/^setPixel called/, 'called setPixel')}, so the check stopped there.`;
  if (how.timedOut) return `${v.passed} of ${v.cases} cases passed; then a case ran out of time, so the check stopped there.`;
  if (how.stoppedByUser) return `Stopped: ${v.passed} of ${v.cases} cases passed before you stopped the check.`;
  if (v.stopped === 'time') return `Out of time: the check's time limit ran out after ${v.cases} cases (${v.passed} passed).`;
  if (!f) return `${v.passed} of ${v.cases} cases passed.`;
  return `${v.passed} of ${v.cases} cases passed; ${v.failed} failed.`;
}

export function verdictView(
  spec: CheckSpec,
  v: Verdict,
  how: { stoppedByUser: boolean; timedOut: boolean; show(input: Json[]): void },
): VerdictView {
  const interrupted = (x: NonNullable<Verdict['firstFailure']>) => x.problem === 'error' && /stopped/.test(JSON.stringify(x.got));
  const f = v.firstFailure && !(how.stoppedByUser && interrupted(v.firstFailure)) ? v.firstFailure : null;
  const head = h('p', { class: 'yc-verdict-line', 'data-testid': 'yc-verdict' });
  const el = h('div', { class: `yc-verdict ${f || v.stopped ? 'bad' : 'good'}` }, head);
  let say = verdictSentence(spec, v, f, how);
  head.textContent = say;
  if (v.note && !f) el.append(h('p', { class: 'yc-note', 'data-testid': 'yc-note', text: `Note: ${v.note}` }));
  if (f) {
    el.append(
      h(
        'p',
        {},
        'The first failing case, shrunk to the smallest input that still fails: ',
        h('code', { 'data-testid': 'yc-case', text: callText(spec, f.input) }),
      ),
      h('p', { class: 'yc-why', 'data-testid': 'yc-why', text: f.why }),
      h('div', { class: 'yc-sides' }, sideBySide(spec, f.expected, f.got, `expected and got for ${callText(spec, f.input)}`, f)),
      h('details', { class: 'yc-raw' }, h('summary', { text: 'expected and got as JSON' }), rawPair(f.expected, f.got)),
      h('button', { type: 'button', class: 'small', 'data-action': 'show-case', text: 'Show this case', onclick: () => how.show(f.case) }),
    );
    if (!(f.problem === 'output' && v.stopped === 'output')) say += ` First failing case ${callText(spec, f.input)}: ${f.why}`;
    const others = v.failures.slice(1).filter((x) => !(how.stoppedByUser && interrupted(x)));
    if (others.length) el.append(othersView(spec, others, how.show));
  }
  return { el, say };
}

/** The other distinct failures, a line each: the shrunk case, why, and Show this case. */
function othersView(spec: CheckSpec, others: Verdict['failures'], show: (input: Json[]) => void): HTMLElement {
  const title = others.length === 1 ? 'Another failure, shrunk the same way:' : 'Other failures, each shrunk the same way:';
  const row = (x: Verdict['failures'][number]) =>
    h(
      'li',
      {},
      h('code', { text: callText(spec, x.input) }),
      `: ${gotProblem(x) ?? x.why} `,
      h('button', {
        type: 'button',
        class: 'small',
        'data-action': 'show-other-case',
        text: 'Show this case',
        onclick: () => show(x.case),
      }),
    );
  return h('div', { class: 'yc-others', 'data-testid': 'yc-others' }, h('p', { text: title }), h('ul', {}, ...others.map(row)));
}

/** How many entries of a long list the JSON text shows (the pictures and counts use them all). */
const LISTED = 200;

function rawPair(expected: Json, got: Json): HTMLElement {
  const clip = (v: Json) => {
    const s = JSON.stringify(v);
    return s.length > 4000 ? s.slice(0, 4000) + '…' : s;
  };
  /** A list as text: its first LISTED entries, and a title that says so ("got, the first 200 of 251"). */
  const part = (title: string, v: Json) => {
    const long = Array.isArray(v) && v.length > LISTED;
    const end = long ? v[v.length - 1] : null; // a check's got ends with { tooLong: n } past its first 200
    const n = end && typeof end === 'object' && !Array.isArray(end) && typeof end.tooLong === 'number' ? end.tooLong : long ? v.length : 0;
    return h(
      'div',
      {},
      h('strong', { text: long ? `${title}, the first ${LISTED} of ${n}` : title }),
      h('pre', { class: 'mono', text: clip(long ? v.slice(0, LISTED) : v) }),
    );
  };
  return h('div', { class: 'yc-raw-pair' }, part('expected', expected), part('got', got));
}
