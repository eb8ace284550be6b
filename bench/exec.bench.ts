// icg check --exec: the time of a 300-case check of a right line() in Python, C++ (built first with
// the harness's build: line; not timed) and the JavaScript harness, through the kept-alive process, beside the program's own time for the same 300 case
// lines piped in at once (no waiting for each answer): the difference is what the protocol costs.
import { execFileSync, execSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { specByName } from '../src/check/index.ts';
import { checkCases, runCheck } from '../src/check/runner.ts';
import { harnessFor, type Lang } from '../src/check/harness/index.ts';
import { encodeCase } from '../src/check/harness/protocol.ts';
import type { CheckSpec } from '../src/check/types.ts';
import { startExec } from '../src/cli/exec-caller.ts';
import { JAVASCRIPT, PYTHON } from '../tests/unit/cli/harness-solutions.ts';
import { CPP } from '../tests/unit/cli/harness-solutions-cpp.ts';
import { splice } from '../tests/unit/cli/harness-utils.ts';

const spec = specByName('line') as CheckSpec;
const dir = mkdtempSync(join(tmpdir(), 'icg-exec-bench-'));
const lines = checkCases(spec, 300, 1)
  .map((c) => encodeCase('line', c))
  .join('\n');

const has = (cmd: string) => spawnSync(cmd, ['--version'], { stdio: 'ignore' }).status === 0;
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** `interpreter` null: the program is the file built by the harness's build: line. */
async function measure(lang: Lang, interpreter: string | null, solution: string) {
  const h = harnessFor(spec, lang)!;
  const file = join(dir, h.file);
  writeFileSync(file, splice(h.text, solution));
  if (h.build) execSync(h.build, { cwd: dir, stdio: 'inherit' });
  const [exe, args] = interpreter ? [interpreter, [file]] : [join(dir, h.run), []];
  const own: number[] = [];
  const check: number[] = [];
  for (let i = 0; i < 3; i++) {
    const t0 = performance.now();
    execFileSync(exe, args, { input: `${lines}\n`, stdio: ['pipe', 'ignore', 'ignore'] });
    own.push(performance.now() - t0);
    const t1 = performance.now();
    const s = await startExec([exe, ...args].join(' '), 'line', 1000);
    if (!s.ok) throw new Error(s.message);
    const v = await runCheck(spec, s.caller, { cases: 300 });
    await s.caller.dispose();
    check.push(performance.now() - t1);
    if (v.passed !== 300) throw new Error(`the right ${lang} line() passed ${v.passed} of 300`);
  }
  const [o, c] = [median(own), median(check)];
  console.log(
    `${`300-case check of a right ${lang} line()`.padEnd(56)} median ${c.toFixed(0).padStart(6)} ms; the program alone ${o.toFixed(0)} ms; the protocol ${(c - o).toFixed(0)} ms (3 runs)`,
  );
}

try {
  if (has('python3')) await measure('python', 'python3', PYTHON.line.right);
  else console.log('python3 was not found: the Python figure is left out');
  if (has('g++')) await measure('cpp', null, CPP.line.right);
  else console.log('g++ was not found: the C++ figure is left out');
  await measure('js', 'node', JAVASCRIPT.line.right);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
