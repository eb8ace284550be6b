// icg check NAME --code FILE FILE…: a whole class's submissions, each checked as one file is (its
// own sandbox child, the same cases and seed, its own 60 s), a few at a time: as many as the
// machine has cores, since each child runs its code on one. Rows come out in the files' order,
// whichever finishes first.
import { availableParallelism } from 'node:os';
import { runCheck } from '../check/runner.ts';
import { consoleLines } from '../check/sandbox-program.ts';
import type { Caller, CheckSpec, Json, Verdict } from '../check/types.ts';
import { InputError } from './args.ts';
import { startSandbox } from './check-sandbox.ts';
import { escapeControls, readTextFile, shownName, type Io } from './io.ts';

export interface ClassOptions {
  cases: number;
  seed: number;
  /** Each case's limit (ms). */
  timeout: number;
  /** Each file's whole check's limit (ms), loading included. */
  deadlineMs: number;
  maxBytes: number;
  json: boolean;
  /** Checks run at once (default: the machine's cores, at most one per file). */
  parallel?: number;
}

/** How a single check's verdict is printed and judged (src/cli/commands/check.ts), handed in so that the two files form no import circle. */
export interface VerdictShown {
  json(v: Verdict): Record<string, unknown>;
  /** JSON text safe for a terminal. */
  text(value: unknown): string;
  exit(v: Verdict): number;
}

/**
 * The class's further files: the words right after `--code FILE` up to the next option, taken out
 * of argv (so `check solve barycentric --code a.js` still names two functions, a usage mistake).
 */
export function splitFiles(argv: string[]): { rest: string[]; more: string[] } {
  const at = argv.findIndex((a) => a === '--code' || a.startsWith('--code='));
  if (at < 0) return { rest: argv, more: [] };
  const from = at + (argv[at] === '--code' ? 2 : 1);
  let to = from;
  while (to < argv.length && !argv[to].startsWith('--')) to++;
  return { rest: [...argv.slice(0, from), ...argv.slice(to)], more: argv.slice(from, to) };
}

/** One file's result: its verdict (and what its code printed), or why it could not be checked. */
type Checked = { ok: true; verdict: Verdict; printed: string[] } | { ok: false; error: string };

/** Exit codes of a class run: 3 when any file failed a case or could not be checked, else 4 when a check's time limit ended one, else 0. */
export async function checkClass(spec: CheckSpec, files: string[], o: ClassOptions, io: Io, shown: VerdictShown): Promise<number> {
  const results: (Checked | undefined)[] = files.map(() => undefined);
  let next = 0;
  let written = 0;
  const flush = () => {
    for (; written < files.length && results[written]; written++) emit(spec, files[written], results[written]!, o.json, io, shown);
  };
  const pool = Math.max(1, Math.min(files.length, o.parallel ?? availableParallelism()));
  await Promise.all(
    Array.from({ length: pool }, async () => {
      while (next < files.length) {
        const i = next++;
        results[i] = await checkFile(spec, files[i], o, io);
        flush();
      }
    }),
  );
  const done = results as Checked[];
  const verdicts = done.flatMap((r) => (r.ok ? [r.verdict] : []));
  const passed = verdicts.filter((v) => shown.exit(v) === 0).length;
  const failed = verdicts.filter((v) => v.failed > 0).length;
  const unchecked = done.length - verdicts.length;
  if (!o.json) {
    const parts = [`${passed} passed every case`, `${failed} failed`];
    if (unchecked) parts.push(`${unchecked} could not be checked`);
    const ended = verdicts.length - passed - failed;
    if (ended) parts.push(`${ended} ended by the time limit`);
    io.out(`${files.length} files: ${parts.join(', ')}`);
  }
  return failed || unchecked ? 3 : passed < files.length ? 4 : 0;
}

/** The check of one file, as a single `icg check --code FILE` runs it. */
async function checkFile(spec: CheckSpec, file: string, o: ClassOptions, io: Io): Promise<Checked> {
  try {
    const code = await readTextFile(io, file, o.maxBytes);
    const start = Date.now();
    const started = await startSandbox(code, spec.name, o.timeout);
    if (!started.ok)
      return { ok: false, error: `${shownName(file)}${started.line === null ? '' : `:${started.line}`}: ${started.message}` };
    const printed = consoleLines();
    const caller: Caller = {
      async call(style, args, signal, limit) {
        const out = await started.caller.call(style, args, signal, limit);
        printed.add((out as { console?: unknown }).console);
        return out;
      },
    };
    try {
      const verdict = await runCheck(spec, caller, { cases: o.cases, seed: o.seed, deadlineMs: o.deadlineMs - (Date.now() - start) });
      return { ok: true, verdict, printed: printed.all() };
    } finally {
      await started.caller.dispose();
    }
  } catch (e) {
    if (e instanceof InputError) return { ok: false, error: e.message };
    throw e;
  }
}

/** A case as a call, cut to one short line. */
function callText(name: string, input: Json[]): string {
  const t = escapeControls(`${name}(${input.map((a) => JSON.stringify(a)).join(', ')})`);
  return t.length > 200 ? `${t.slice(0, 200)}…` : t;
}

/** One file's row: a JSON line, or "FILE: k of N cases passed; first failing case: …". */
function emit(spec: CheckSpec, file: string, r: Checked, json: boolean, io: Io, shown: VerdictShown): void {
  if (json) io.out(shown.text(r.ok ? { file, ...shown.json(r.verdict) } : { file, error: r.error }));
  else if (!r.ok) io.out(`${r.error} (not checked)`);
  else {
    const v = r.verdict;
    const f = v.firstFailure;
    const why = f?.why ? ` (${escapeControls(f.why).slice(0, 200)})` : '';
    const stop = !f && v.stopped ? ` (the check's time limit ended it)` : '';
    io.out(
      `${shownName(file)}: ${v.passed} of ${v.cases} cases passed${f ? `; first failing case: ${callText(spec.name, f.input)}${why}` : stop}`,
    );
  }
  if (r.ok && r.printed.length)
    io.err(`console: the first lines ${shownName(file)} printed\n${r.printed.map((l) => `  ${escapeControls(l)}`).join('\n')}`);
}
