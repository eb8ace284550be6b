// icg check NAME --code FILE.js: a student's own function held against ours, headless.
// The same checks as the pages' "Your code" panel (src/check), the code in the sandbox of
// ../check-sandbox.ts. Exit 0 when every case passed, 3 when one failed, 4 when the check's time
// limit ended it before every case ran and none failed (the verdict is printed in each case), 1 when
// the file cannot be read or defines no such function, 2 for usage mistakes.
import { SPECS, specByName } from '../../check/index.ts';
import { DEFAULT_DEADLINE_MS, runCheck } from '../../check/runner.ts';
import type { Caller, Json, Verdict } from '../../check/types.ts';
import { consoleLines } from '../../check/sandbox-program.ts';
import { parseArgs, InputError, UsageError } from '../args.ts';
import { escapeControls, readTextFile, shownName } from '../io.ts';
import { startSandbox } from '../check-sandbox.ts';
import { checkClass, splitFiles } from '../check-class.ts';
import { startExec } from '../exec-caller.ts';
import type { Command } from '../command.ts';

/** Largest student file read (a lab function is a few kB). */
const MAX_CODE_BYTES = 1024 * 1024;
const MAX_CASES = 100_000;
const MAX_TIMEOUT_MS = 60_000;
/** The smallest --timeout: below it a right solution can miss the limit on a busy machine (the first call compiles it). */
const MIN_TIMEOUT_MS = 100;
/** Exit code of a check that ran and found a failing case. */
export const EXIT_FAILED = 3;
/** Exit code of a check that its time limit ended before every case ran, none failing: not all passed, none failed. */
export const EXIT_STOPPED = 4;

/** The exit code of a verdict: a failure first, then a check ended early, else 0. */
export const checkExitCode = (v: Verdict): number => (v.failed > 0 ? EXIT_FAILED : v.stopped ? EXIT_STOPPED : 0);

/** The whole number of flag `--name` in [min, max], or a usage error that says what it must be. */
function wholeFlag(flag: string | true | undefined, name: string, fallback: number, min: number, max: number): number {
  if (flag === undefined) return fallback;
  const text = String(flag).trim();
  const v = /^[+-]?\d+$/.test(text) ? Number(text) : NaN;
  if (!Number.isSafeInteger(v) || v < min || v > max)
    throw new UsageError(`--${name} must be a whole number from ${min} to ${max}, not "${escapeControls(String(flag).slice(0, 40))}"`);
  return v;
}

/**
 * What `--json` prints: the verdict without `why`, these keys in this order, and `stopped` after
 * them only when the check ended before every case ran ('timeout', 'memory', 'output', 'time').
 * `failures` holds each distinct failure (firstFailure is the first), with its `problem` when the
 * case gave no answer ('error', 'timeout', 'memory', 'output'; none for a wrong answer).
 */
export function verdictJson(v: Verdict): {
  function: string;
  cases: number;
  passed: number;
  failed: number;
  note: string | null;
  firstFailure: { input: Json[]; expected: Json; got: Json } | null;
  failures: { input: Json[]; expected: Json; got: Json; problem?: string }[];
  stopped?: string;
} {
  const f = v.firstFailure;
  return {
    function: v.function,
    cases: v.cases,
    passed: v.passed,
    failed: v.failed,
    note: v.note,
    firstFailure: f ? { input: f.input, expected: f.expected, got: f.got } : null,
    failures: v.failures.map((x) => ({ input: x.input, expected: x.expected, got: x.got, ...(x.problem ? { problem: x.problem } : {}) })),
    ...(v.stopped ? { stopped: v.stopped } : {}),
  };
}

/**
 * JSON for a terminal: JSON.stringify escapes the C0 controls; the C1 controls and the
 * bidirectional overrides (a student's error message may hold them) are written as \u escapes too.
 */
function safeJson(value: unknown): string {
  return JSON.stringify(value).replace(
    /[\u007f-\u009f\u200e\u200f\u202a-\u202e\u2066-\u2069]/g,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
}

/** A value in the plain output: JSON, cut at `max` characters. */
function shown(value: Json, max = 2000): string {
  const t = escapeControls(JSON.stringify(value));
  return t.length > max ? `${t.slice(0, max)}… (${t.length} characters)` : t;
}

/** The plain output's `stopped:` line, after the verdict. */
const STOP_LINES: Record<string, string> = {
  timeout: 'the case ran out of time, so the check ended there (each further case would cost the whole limit)',
  memory: 'the case ran out of memory, so the check ended there',
  output: 'the case called setPixel past its cap, so the check ended there',
  time: `the check's time limit (${DEFAULT_DEADLINE_MS / 1000} s) ran out before every case was run`,
};

/** The plain verdict: one line, then the failing case with expected and got, a line per other distinct failure, then the note. */
export function verdictText(v: Verdict): string {
  const head = `${v.function}: ${v.passed} of ${v.cases} cases passed`;
  const lines: string[] = [];
  const f = v.firstFailure;
  if (f) {
    lines.push(`${head}; first failing case (shrunk): ${v.function}(${f.input.map((a) => shown(a, 400)).join(', ')})`);
    lines.push(`  expected: ${shown(f.expected)}`);
    lines.push(`  got:      ${shown(f.got)}`);
    if (f.why) lines.push(`  why:      ${escapeControls(f.why)}`);
    for (const x of v.failures.slice(1))
      lines.push(`another failure (shrunk): ${v.function}(${x.input.map((a) => shown(a, 200)).join(', ')}): ${escapeControls(x.why)}`);
  } else lines.push(head);
  const stop = STOP_LINES[v.stopped ?? ''];
  if (stop) lines.push(`stopped: ${stop}`);
  if (v.note) lines.push(`note: ${escapeControls(v.note)}`);
  return lines.join('\n');
}

const names = () => SPECS.map((s) => s.name).join(', ');

export const checkCommand: Command = {
  name: 'check',
  usage:
    'check NAME (--code FILE.js… | --exec "CMD") [--cases N] [--seed S] [--timeout MS] [--json]   your function (or your program, see icg harness) held against ours (exit 3 when a case fails, 4 when the time limit ends it first)',
  async run(argv, io) {
    const { rest, more } = splitFiles(argv); // --code a.js b.js …: a class's files
    const { positionals, flags } = parseArgs(rest, ['code', 'exec', 'cases', 'seed', 'timeout'], ['json']);
    if (positionals.length === 0) throw new UsageError(`give the function to check: one of ${names()}`);
    if (positionals.length > 1)
      throw new UsageError(`one function at a time, not "${escapeControls(positionals.slice(1).join(' ').slice(0, 60))}"`);
    const name = positionals[0];
    const spec = specByName(name);
    if (!spec) throw new UsageError(`no check named "${escapeControls(name.slice(0, 40))}": the functions are ${names()}`);
    const file = flags.get('code');
    const exec = flags.get('exec');
    if (file !== undefined && exec !== undefined) throw new UsageError('--code or --exec, not both');
    if (exec === undefined && typeof file !== 'string')
      throw new UsageError('--code FILE.js (the file with your function) or --exec "CMD" (your program) is missing');
    if (file === '') throw new UsageError('--code: the file name is empty');
    if (exec !== undefined && (typeof exec !== 'string' || exec.trim() === '')) throw new UsageError('--exec: the command is empty');
    const cases = wholeFlag(flags.get('cases'), 'cases', 300, 1, MAX_CASES);
    const seed = wholeFlag(flags.get('seed'), 'seed', 1, -(2 ** 31), 2 ** 31 - 1);
    const timeout = wholeFlag(flags.get('timeout'), 'timeout', 1000, MIN_TIMEOUT_MS, MAX_TIMEOUT_MS);
    if (more.length) {
      const o = { cases, seed, timeout, deadlineMs: DEFAULT_DEADLINE_MS, maxBytes: MAX_CODE_BYTES, json: flags.has('json') };
      return checkClass(spec, [String(file), ...more], o, io, { json: verdictJson, text: safeJson, exit: checkExitCode });
    }
    if (typeof exec === 'string') {
      // the program's own start-up (a JVM's) is not the check's 60 s
      const started = await startExec(exec, spec.name, timeout);
      if (!started.ok) throw new InputError(escapeControls(started.message));
      let verdict: Verdict;
      try {
        verdict = await runCheck(spec, started.caller, { cases, seed });
      } finally {
        await started.caller.dispose();
      }
      io.out(flags.has('json') ? safeJson(verdictJson(verdict)) : verdictText(verdict));
      return checkExitCode(verdict);
    }

    const code = await readTextFile(io, file as string, MAX_CODE_BYTES);
    const start = Date.now(); // the time limit is the whole check's, loading included
    const started = await startSandbox(code, spec.name, timeout);
    if (!started.ok) {
      const at = started.line === null ? '' : `:${started.line}`;
      throw new InputError(`${shownName(file as string)}${at}: ${started.message}`);
    }
    // what the code printed with console.log: its first lines, on stderr after the verdict
    const printed = consoleLines();
    const caller: Caller = {
      async call(style, args, signal, limit) {
        const o = await started.caller.call(style, args, signal, limit);
        printed.add((o as { console?: unknown }).console);
        return o;
      },
    };
    let verdict: Verdict;
    try {
      verdict = await runCheck(spec, caller, { cases, seed, deadlineMs: DEFAULT_DEADLINE_MS - (Date.now() - start) });
    } finally {
      await started.caller.dispose();
    }
    io.out(flags.has('json') ? safeJson(verdictJson(verdict)) : verdictText(verdict));
    const lines = printed.all();
    if (lines.length) io.err(`console: the first lines your code printed\n${lines.map((l) => `  ${escapeControls(l)}`).join('\n')}`);
    return checkExitCode(verdict);
  },
};
