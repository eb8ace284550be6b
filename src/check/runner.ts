// Runs one check: the spec's examples, then generated cases (seeded), each through the sandbox;
// the first case of each distinct failure (up to three: a wrong answer, an error by its place, a
// time-out…) is shrunk with fast-check to the smallest input that still fails the same way. The one
// procedure of the page and of `icg check`: it ends at the first case that runs out of time or
// memory or calls setPixel past its cap (each further one would cost as much), at Stop, and at the whole check's time
// limit, which also ends the case running then; a case so interrupted is not counted.
import * as fc from 'fast-check';
import { OUTPUT_LIMIT } from './sandbox-program.ts';
import type { CallStyle, CaseResult, Caller, CheckOptions, CheckSpec, Failure, Json, Outcome, Stopped, Verdict } from './types.ts';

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
      return { ok: false, why: `ran out of time (more than ${outcome.ms} ms)`, got: { timeout: outcome.ms }, problem: 'timeout' };
    case 'memory':
      return {
        ok: false,
        why: `ran out of memory (more than ${outcome.mb} MB)`,
        got: { error: 'the code ran out of memory' },
        problem: 'memory',
      };
    case 'error': {
      const at = outcome.line === null ? '' : ` (line ${outcome.line})`;
      return {
        ok: false,
        why: `${outcome.crash ? '' : 'threw '}${outcome.message}${at}`,
        got: { error: outcome.message + at },
        problem: 'error',
      };
    }
    case 'output':
      return {
        ok: false,
        why: `called setPixel more than ${outcome.limit} times`,
        got: { error: `setPixel called more than ${outcome.limit} times` },
        problem: 'output',
      };
    default:
      return spec.judge(input, outcome);
  }
}

/** The most distinct failures a verdict lists (Verdict.failures). */
export const MAX_FAILURES = 3;
/** A case may call setPixel this many times its expected pixels, and at least OUTPUT_CAP_MIN times (a line has a few hundred). */
export const OUTPUT_CAP_FACTOR = 10;
export const OUTPUT_CAP_MIN = 10_000;

/**
 * The setPixel cap of one case: ten times its expected pixels, at least 10 000, at most the
 * sandbox's OUTPUT_LIMIT. Generous for any answer worth judging (a line drawn twice over is judged
 * as the wrong answer it is), and reached in milliseconds by a loop that never ends: at the
 * sandbox's 1 000 000 such a loop ran out of time (or memory) instead, slowly.
 */
export function outputCap<I extends Json[]>(spec: CheckSpec<I>, input: I): number {
  const expected = spec.style === 'pixels' ? spec.expected(input) : null;
  const n = Array.isArray(expected) ? expected.length : 0;
  return Math.min(OUTPUT_LIMIT, Math.max(OUTPUT_CAP_MIN, OUTPUT_CAP_FACTOR * n));
}

/** What a failure is told apart by: its problem, a thrown error by its type and line (else its message, numbers aside). */
function kindOf(outcome: Outcome, result: CaseResult): string {
  if (outcome.kind !== 'error') return result.problem ?? 'wrong';
  const type = /^([\w$.]+): /.exec(outcome.message)?.[1];
  return outcome.line !== null && type
    ? `error ${type} @${outcome.line}`
    : `error ${outcome.message.replace(/[-+]?\d+(\.\d+)?(e[-+]?\d+)?/gi, '#')}`;
}

/** Runs the check of `spec` on the student's function behind `caller`. */
export async function runCheck<I extends Json[]>(spec: CheckSpec<I>, caller: Caller, o: CheckOptions = {}): Promise<Verdict> {
  const seed = o.seed ?? 1;
  const deadline = Date.now() + (o.deadlineMs ?? DEFAULT_DEADLINE_MS); // making the cases counts too (100 000 take seconds)
  const cases = checkCases(spec, o.cases ?? DEFAULT_CASES, seed);
  const args = (input: I) => (spec.args ? spec.args(input) : input);
  /** The case's result, or why it was interrupted (then it is not counted). */
  const judge = async (input: I): Promise<Judged | Interrupted> => {
    const ran = await bounded(caller, spec.style, args(input), deadline, o.signal, outputCap(spec, input));
    if ('interrupted' in ran) return ran;
    const k = ran.outcome.kind;
    const result = judgeOutcome(spec, input, ran.outcome);
    return { ...result, cap: k === 'timeout' || k === 'memory' || k === 'output' ? k : null, kind: kindOf(ran.outcome, result) };
  };

  let passed = 0;
  let failed = 0;
  let stopped: Stopped | null = null;
  const notes = new Set<string>();
  const found: Found<I>[] = []; // the first case of each distinct failure
  for (const input of cases) {
    if (o.signal?.aborted) stopped = 'aborted';
    else if (Date.now() >= deadline) stopped = 'time';
    if (stopped) break;
    const result = await judge(input);
    if ('interrupted' in result) {
      stopped = result.interrupted;
      break;
    }
    if (result.ok) {
      passed++;
      if (result.note) notes.add(result.note);
    } else {
      failed++;
      keepFailure(found, input, result);
    }
    o.onProgress?.(passed + failed, cases.length);
    if (result.cap) {
      stopped = result.cap;
      break;
    }
  }

  const failures: Failure[] = [];
  for (const f of found) {
    const shrunk = f.result.cap ? f : await shrink(spec, f, judge, deadline, seed, o.signal);
    failures.push(failureOf(spec, shrunk, args));
  }
  return {
    function: spec.name,
    cases: passed + failed,
    passed,
    failed,
    note: notes.size ? [...notes].join(' ') : null,
    firstFailure: failures[0] ?? null,
    failures,
    stopped,
  };
}

/** Lists a failing case if its kind of failure is new and there is room; the failure that ends the check is always listed (it is why the check stopped), in the last place if need be. */
function keepFailure<I>(found: Found<I>[], input: I, result: Judged): void {
  if (!found.some((f) => f.result.kind === result.kind) && (found.length < MAX_FAILURES || result.cap))
    found.splice(Math.min(found.length, MAX_FAILURES - 1), 1, { input, result });
}

/** A (shrunk) failing case as the verdict lists it. */
function failureOf<I extends Json[]>(spec: CheckSpec<I>, shrunk: { input: I; result: CaseResult }, args: (input: I) => Json[]): Failure {
  return {
    input: args(shrunk.input),
    case: shrunk.input,
    expected: spec.expected(shrunk.input),
    got: shrunk.result.got,
    why: shrunk.result.why,
    ...(shrunk.result.problem ? { problem: shrunk.result.problem } : {}),
  };
}

type Interrupted = { interrupted: 'time' | 'aborted' };
/** A case's result, and whether it was stopped at the sandbox's time or memory cap (known from the outcome, never from the answer). */
type Judged = CaseResult & { cap: 'timeout' | 'memory' | 'output' | null; kind: string };
type Found<I> = { input: I; result: Judged };

/**
 * One call, ended at the deadline: the caller's signal is aborted then (the CLI kills its child) and
 * the answer is not waited for. A case Stop interrupted (the signal aborted by the time it answers)
 * is reported as such, unless it ran out of time or memory (the page stops on a time-out itself).
 */
async function bounded(
  caller: Caller,
  style: CallStyle,
  args: Json[],
  deadline: number,
  signal: AbortSignal | undefined,
  limit: number,
): Promise<{ outcome: Outcome } | Interrupted> {
  const ac = new AbortController();
  const onAbort = () => ac.abort();
  signal?.addEventListener('abort', onAbort, { once: true });
  let pastDeadline = false; // what answers after the deadline is not used, even an answer to the abort itself
  let timer: ReturnType<typeof setTimeout> | undefined;
  const expired = new Promise<'time'>((resolve) => {
    timer = setTimeout(
      () => {
        pastDeadline = true;
        resolve('time');
        ac.abort();
      },
      Math.max(0, deadline - Date.now()),
    );
  });
  try {
    const r = await Promise.race([caller.call(style, args, ac.signal, limit), expired]);
    if (r === 'time' || pastDeadline) return { interrupted: 'time' };
    if (r.kind !== 'timeout' && r.kind !== 'memory' && r.kind !== 'output' && signal?.aborted) return { interrupted: 'aborted' };
    return { outcome: r };
  } finally {
    clearTimeout(timer);
    signal?.removeEventListener('abort', onAbort);
  }
}

/**
 * The smallest case fast-check finds from `first` that fails the same way (a thrown error does not
 * shrink to a smaller wrong answer). One that ended the check is not shrunk: each try would cost as much.
 */
async function shrink<I extends Json[]>(
  spec: CheckSpec<I>,
  first: Found<I>,
  judge: (input: I) => Promise<Judged | Interrupted>,
  deadline: number,
  seed: number,
  signal?: AbortSignal,
): Promise<{ input: I; result: CaseResult }> {
  let last = first;
  const property = fc.asyncProperty(spec.arbitrary(fc), async (input) => {
    if (signal?.aborted) return true;
    const result = await judge(input);
    if ('interrupted' in result || result.cap) return true; // not a way to shrink: a smaller case must fail by itself
    if (result.ok || result.kind !== first.result.kind) return true;
    last = { input, result };
    return false;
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
