// The contract of "Your code, checked": a student's function held against ours. DOM-free, so the
// same checks run on the page (the student's code in a Web Worker) and in `icg check` (in a child
// process with a fresh vm context).
import type { Arbitrary } from 'fast-check';

/** A value that crosses the sandbox's wall: JSON, plus the markers `plain()` writes for what JSON cannot hold. */
export type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

/** The names of the checked functions (one per check, the table of the issue). */
export type FunctionName =
  | 'solve'
  | 'barycentric'
  | 'line'
  | 'edges'
  | 'insidePolygon'
  | 'fillPolygon'
  | 'planes'
  | 'insideBody'
  | 'viewMatrix'
  | 'project'
  | 'bezier'
  | 'backFacing'
  | 'intensity'
  | 'escape';

/**
 * How the student's function is called: 'value' returns its answer; 'pixels' gets a `setPixel(x, y)`
 * as its last argument and its answer is the list of calls.
 */
export type CallStyle = 'value' | 'pixels';

/**
 * What one call of the student's function gave, as the sandbox reports it.
 * `value` is the returned value passed through `plain()` (src/check/sandbox-program.ts): numbers
 * that JSON cannot hold come as { nonFinite: 'NaN' | 'Infinity' | '-Infinity' }, undefined as
 * { undefined: true }, a function as { function: true }, typed arrays as arrays. `pixels` holds the
 * setPixel calls in order, each [x, y] passed through `plain()` (the spec checks they are integers).
 * 'timeout' and 'memory' come from the sandbox's keeper (the case was stopped at its time or memory cap).
 */
export type Outcome =
  | {
      kind: 'value';
      value: Json;
      /** Pasted output only: per number of value, the precision it was printed with (readPrinted); the number is compared within it. */
      within?: Json;
    }
  | { kind: 'pixels'; pixels: Json[] }
  | {
      kind: 'error';
      message: string;
      line: number | null;
      /** Set by `icg check --exec`: the program itself crashed, printed garbage or would not start; the message says so in full (no "threw"). */
      crash?: true;
    }
  | { kind: 'timeout'; ms: number }
  | { kind: 'memory'; mb: number }
  | { kind: 'output'; limit: number };

/** The verdict on one case. `got` is what `icg check --json` prints as "got" for it. */
export interface CaseResult {
  ok: boolean;
  /** Why it failed ("pixel (3, 2) is missing", "returned NaN in row 2"), or '' when ok. */
  why: string;
  /** Set when the case passed by an answer the assignment also allows (the note names it). */
  note?: string;
  got: Json;
  /**
   * Set when the case gave no answer, by the runner (never by a spec): it ran out of time or memory,
   * threw, or called setPixel too often; `got` then holds { timeout: ms } or { error: message }. A
   * returned value never sets it, whatever its shape (a returned { timeout: 1 } is a wrong answer).
   */
  problem?: Problem;
  /** Paste mode: per number of `got`, the precision it was printed with (see src/check/printed.ts), so the page marks it as agreeing. */
  within?: Json;
}

export type Problem = 'timeout' | 'memory' | 'error' | 'output';

/**
 * One checked function. `I` is the case: the arguments themselves as plain JSON (for `line`,
 * [x1, y1, x2, y2]), so fast-check can shrink a failing case without context.
 */
export interface CheckSpec<I extends Json[] = Json[]> {
  name: FunctionName;
  /** The lab (1–8) and its route ('line'). */
  lab: number;
  route: string;
  /** 'line(x1, y1, x2, y2, setPixel)' */
  signature: string;
  /** The starter shown in the editor: the exact signature, a comment with what it receives and returns and the formula numbers, a body that does nothing useful. */
  starter: string;
  style: CallStyle;
  /** Generated cases of this lab's inputs. */
  arbitrary(fc: typeof import('fast-check')): Arbitrary<I>;
  /** Always run first: the assignment's own example and the edge cases that catch the usual mistakes. */
  examples: I[];
  /** How a case reads in messages, when not as name(arguments…): paste mode's whole curve of lab 6. */
  call?(input: I): string;
  /** The arguments given to the student's function (setPixel is appended for 'pixels'). Default: the case itself. */
  args?(input: I): Json[];
  /** Our answer for the case, as printed in "expected". */
  expected(input: I): Json;
  /** Judges the student's outcome (timeouts, errors and output overflows are judged by the runner). */
  judge(input: I, outcome: Outcome & { kind: 'value' | 'pixels' }): CaseResult;
}

/**
 * Runs the student's function on one case; the sandbox behind it enforces the time and output limits.
 * When `signal` aborts (the whole check's time is up) the case is ended at once: its answer is not used.
 */
export interface Caller {
  /** `limit`: the most setPixel calls this case may make (the runner's outputCap); default the sandbox's OUTPUT_LIMIT. */
  call(style: CallStyle, args: Json[], signal?: AbortSignal, limit?: number): Promise<Outcome>;
}

export interface CheckOptions {
  /** Cases in all, the examples included (default 300). */
  cases?: number;
  /** The seed of the generated cases (default 1): the same seed, the same cases. */
  seed?: number;
  /** The whole check's time limit in ms (default 60 000), the case running at its end included: that case is stopped and not counted. */
  deadlineMs?: number;
  signal?: AbortSignal;
  onProgress?(done: number, total: number): void;
}

export type Stopped = 'timeout' | 'memory' | 'output' | 'time' | 'aborted';

export interface Failure {
  /** The (shrunk) case, as the spec's arguments (what the student's function got). */
  input: Json[];
  /** The same case as the spec holds it (what "Show this case" puts on the page; equal to input unless the spec has args()). */
  case: Json[];
  expected: Json;
  got: Json;
  why: string;
  /** As CaseResult.problem: the case gave no answer (absent for a returned value). */
  problem?: Problem;
}

/** The verdict of a check; `icg check --json` prints it without `why`, and `stopped` only when set (see src/cli/commands/check.ts). */
export interface Verdict {
  function: FunctionName;
  cases: number;
  passed: number;
  failed: number;
  /** The accepted alternative answers the student's code gave (the tie convention…), or null. */
  note: string | null;
  firstFailure: Failure | null;
  /**
   * The distinct failures, at most MAX_FAILURES, in the order they were found (firstFailure is the
   * first): a wrong answer, a time-out, running out of memory, the setPixel cap, and each thrown
   * error by its type and line (its message, numbers aside, when it has no line). Each is shrunk to
   * a smaller case failing the same way; one that ended the check is not shrunk.
   */
  failures: Failure[];
  /**
   * Why the check ended before running every case, or null: 'timeout', 'memory' or 'output' (a case
   * ran out of time or memory or called setPixel past its cap: it is the failure, and each further
   * case would cost as much), 'time' (the
   * whole check's time limit; the case it interrupted is not counted), 'aborted' (Stop on the page;
   * likewise). Cases not run are not counted in `cases`.
   */
  stopped: Stopped | null;
}
