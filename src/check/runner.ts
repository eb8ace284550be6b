// Runs one check: the spec's examples, then generated cases (seeded), each through the sandbox;
// the first failing case is shrunk with fast-check to the smallest input that still fails.
import * as fc from 'fast-check';
import type { CaseResult, Caller, CheckOptions, CheckSpec, Failure, Json, Outcome, Verdict } from './types.ts';

export const DEFAULT_CASES = 300;
export const DEFAULT_DEADLINE_MS = 60_000;

/** The cases a check runs: the examples first, then generated ones; the same seed gives the same list. */
export function checkCases<I extends Json[]>(spec: CheckSpec<I>, cases = DEFAULT_CASES, seed = 1): I[] {
  const examples = spec.examples.slice(0, cases);
  const rest = cases - examples.length;
  return rest > 0 ? [...examples, ...fc.sample(spec.arbitrary(fc), { seed, numRuns: rest })] : examples;
}

/** The verdict on one outcome: the runner judges time-outs, throws and output overflows, the spec the answers. */
export function judgeOutcome<I extends Json[]>(spec: CheckSpec<I>, input: I, outcome: Outcome): CaseResult {
  switch (outcome.kind) {
    case 'timeout':
      return { ok: false, why: `ran out of time (more than ${outcome.ms} ms)`, got: { timeout: outcome.ms } };
    case 'error': {
      const at = outcome.line === null ? '' : ` (line ${outcome.line})`;
      return { ok: false, why: `threw ${outcome.message}${at}`, got: { error: outcome.message + at } };
    }
    case 'output':
      return {
        ok: false,
        why: `called setPixel more than ${outcome.limit} times`,
        got: { error: `setPixel called more than ${outcome.limit} times` },
      };
    default:
      return spec.judge(input, outcome);
  }
}

/** Runs the check of `spec` on the student's function behind `caller`. */
export async function runCheck<I extends Json[]>(spec: CheckSpec<I>, caller: Caller, o: CheckOptions = {}): Promise<Verdict> {
  const seed = o.seed ?? 1;
  const cases = checkCases(spec, o.cases ?? DEFAULT_CASES, seed);
  const deadline = Date.now() + (o.deadlineMs ?? DEFAULT_DEADLINE_MS);
  const args = (input: I) => (spec.args ? spec.args(input) : input);
  const judge = async (input: I) => judgeOutcome(spec, input, await caller.call(spec.style, args(input)));

  let passed = 0;
  let failed = 0;
  let stopped: Verdict['stopped'] = null;
  const notes = new Set<string>();
  let first: { input: I; result: CaseResult } | null = null;
  for (const input of cases) {
    if (o.signal?.aborted) stopped = 'aborted';
    else if (Date.now() > deadline) stopped = 'deadline';
    if (stopped) break;
    const result = await judge(input);
    if (result.ok) {
      passed++;
      if (result.note) notes.add(result.note);
    } else {
      failed++;
      first ??= { input, result };
    }
    o.onProgress?.(passed + failed, cases.length);
  }

  let firstFailure: Failure | null = null;
  if (first) {
    const shrunk = isTimeout(first.result) ? first : await shrink(spec, first, judge, deadline, seed, o.signal);
    firstFailure = {
      input: args(shrunk.input),
      case: shrunk.input,
      expected: spec.expected(shrunk.input),
      got: shrunk.result.got,
      why: shrunk.result.why,
    };
  }
  return {
    function: spec.name,
    cases: passed + failed,
    passed,
    failed,
    note: notes.size ? [...notes].join(' ') : null,
    firstFailure,
    stopped,
  };
}

/** The smallest failing case fast-check finds from `first` (a time-out is not shrunk: each try would cost the whole limit). */
async function shrink<I extends Json[]>(
  spec: CheckSpec<I>,
  first: { input: I; result: CaseResult },
  judge: (input: I) => Promise<CaseResult>,
  deadline: number,
  seed: number,
  signal?: AbortSignal,
): Promise<{ input: I; result: CaseResult }> {
  let last = first;
  const property = fc.asyncProperty(spec.arbitrary(fc), async (input) => {
    if (signal?.aborted) return true;
    const result = await judge(input);
    if (isTimeout(result)) return true; // not a way to shrink: a smaller case must fail by itself
    if (!result.ok) last = { input, result };
    return result.ok;
  });
  const remaining = Math.max(1, deadline - Date.now());
  await fc.check(property, {
    examples: [[first.input]],
    numRuns: 1,
    seed,
    interruptAfterTimeLimit: remaining,
    markInterruptAsFailure: false,
  });
  return last;
}

const isTimeout = (r: CaseResult) => !!r.got && typeof r.got === 'object' && 'timeout' in r.got;
