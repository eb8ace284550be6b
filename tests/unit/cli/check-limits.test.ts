// icg check at its limits: a case's time and memory caps end the check, loading has its own limit,
// a syntax error says its line, the whole check's time limit ends the case running then, and a
// check stopped with no failure has its own exit code. The students' files go to a temporary folder.
import { describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { startSandbox } from '../../../src/cli/check-sandbox.ts';
import { EXIT_FAILED, EXIT_STOPPED, checkExitCode, verdictJson, verdictText } from '../../../src/cli/commands/check.ts';
import type { Verdict } from '../../../src/check/types.ts';

const tmp = tempFolder('icg-check-limits-');
let n = 0;
const file = (code: string) => tmp.file(`solution-${++n}.js`, code);
const json = (out: string) => JSON.parse(out);

// Lab 1's solve(A, b) by Cramer's rule, right.
const SOLVE = `function solve(A, b) {
  const det = (M) =>
    M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  const d = det(A);
  if (Math.abs(d) < 1e-12 * Math.max(1, ...A.flat().map(Math.abs)) ** 3) return null;
  const col = (i) => A.map((r, j) => r.map((v, k) => (k === i ? b[j] : v)));
  return [det(col(0)) / d, det(col(1)) / d, det(col(2)) / d];
}
`;
/** SOLVE with `before` run first on the assignment's example (the first case) only. */
const onFirst = (before: string) =>
  SOLVE.replace(
    '  const det',
    `  if (JSON.stringify([A, b]) === '[[[1,1,1],[-1,-2,1],[2,1,3]],[6,-2,13]]') {\n${before}\n  }\n  const det`,
  );
// 16 ArrayBuffers of 256 MB, each written through (4 GB of memory the V8 heap cap does not see),
// then the right answer.
const BUFFER_BOMB = onFirst(
  '    const all = [];\n    for (let i = 0; i < 16; i++) { const a = new Uint8Array(256 * 1024 * 1024); a.fill(1); all.push(a); }',
);
const HEAP_BOMB = onFirst('    const all = [];\n    for (;;) all.push(new Array(1e6).fill(1.5));');

describe('icg check: a case’s caps end the check', () => {
  it('an endless loop ends the check at the first case: exit 3, one case counted, "stopped": "timeout"', async () => {
    const r = await runCli([
      'check',
      'solve',
      '--code',
      file('function solve(A, b) {\n  for (;;) {}\n}\n'),
      '--timeout',
      '100',
      '--cases',
      '20',
      '--json',
    ]);
    expect(r.code).toBe(EXIT_FAILED);
    expect(json(r.out)).toEqual({
      function: 'solve',
      cases: 1,
      passed: 0,
      failed: 1,
      note: null,
      firstFailure: { input: expect.any(Array), expected: expect.any(Array), got: { timeout: 100 } },
      failures: [{ input: expect.any(Array), expected: expect.any(Array), got: { timeout: 100 }, problem: 'timeout' }],
      stopped: 'timeout',
    });
  });

  it(
    'a bomb of ArrayBuffers is stopped at the memory cap, even with a long --timeout: "the code ran out of memory"',
    { timeout: 60_000 },
    async () => {
      const r = await runCli(['check', 'solve', '--code', file(BUFFER_BOMB), '--timeout', '30000', '--cases', '5', '--json']);
      expect(r.err).toBe('');
      expect(json(r.out)).toMatchObject({
        cases: 1,
        passed: 0,
        failed: 1,
        stopped: 'memory',
        firstFailure: { got: { error: 'the code ran out of memory' } },
      });
      expect(r.code).toBe(EXIT_FAILED);
    },
  );

  it('memory bombs read "ran out of memory" at the default --timeout too, not "ran out of time"', { timeout: 60_000 }, async () => {
    for (const bomb of [BUFFER_BOMB, HEAP_BOMB]) {
      const r = await runCli(['check', 'solve', '--code', file(bomb), '--cases', '5']);
      expect(r.code).toBe(EXIT_FAILED);
      expect(r.out).toMatch(/^solve: 0 of 1 cases passed; first failing case/);
      expect(r.out).toMatch(/got: +\{"error":"the code ran out of memory"\}/);
      expect(r.out).toMatch(/why: +ran out of memory \(more than \d+ MB\)/);
    }
  });
});

describe('icg check: loading and the limits of the command line', () => {
  it('a syntax error names its line in the student’s file', async () => {
    const f = file('// lab 1\nfunction solve(A, b) {\n  return [0, 0, 0;\n}\n');
    const r = await runCli(['check', 'solve', '--code', f]);
    expect(r.code).toBe(1);
    expect(r.err.trim()).toMatch(/solution-\d+\.js:3: SyntaxError: Unexpected token ';'$/);
    const end = await runCli(['check', 'solve', '--code', file('function solve(A, b) {\n  return null;\n')]);
    expect(end.err.trim()).toMatch(/solution-\d+\.js:2: SyntaxError: /);
  });

  it('loading has its own limit: a top level of 300 ms loads under --timeout 100, and a right solution passes', async () => {
    const slow = `const t0 = Date.now();\nwhile (Date.now() - t0 < 300) {}\n${SOLVE}`;
    const r = await runCli(['check', 'solve', '--code', file(slow), '--timeout', '100', '--cases', '20', '--json']);
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    expect(json(r.out)).toMatchObject({ cases: 20, passed: 20, failed: 0 });
  });

  it('a top level that never ends is stopped at the loading limit', async () => {
    const s = await startSandbox('for (;;) {}\nfunction solve() {}\n', 'solve', 100, { loadMs: 300 });
    expect(s).toEqual({ ok: false, message: 'the code did not finish loading within 300 ms', line: null });
  });

  it('a --timeout below the smallest accepted is a usage error naming it (exit 2)', async () => {
    for (const t of ['1', '5', '99']) {
      const r = await runCli(['check', 'solve', '--code', file(SOLVE), '--timeout', t]);
      expect(r.code, t).toBe(2);
      expect(r.err).toMatch(new RegExp(`^icg: --timeout must be a whole number from 100 to 60000, not "${t}"`));
    }
  });
});

describe('icg check: the whole check’s time limit', () => {
  it(
    'aborting a call ends the running case at once (the child killed); the next case runs in a fresh child',
    { timeout: 20_000 },
    async () => {
      const s = await startSandbox('function f(x) {\n  if (x) for (;;) {}\n  return 7;\n}\n', 'f', 60_000);
      if (!s.ok) throw new Error(s.message);
      try {
        const ac = new AbortController();
        setTimeout(() => ac.abort(), 200);
        expect(await s.caller.call('value', [true], ac.signal)).toEqual({ kind: 'error', message: 'stopped', line: null });
        expect(await s.caller.call('value', [false])).toEqual({ kind: 'value', value: 7 });
      } finally {
        await s.caller.dispose();
      }
    },
  );

  const stoppedAt = (failed: number): Verdict => ({
    function: 'solve',
    cases: 39_000,
    passed: 39_000 - failed,
    failed,
    note: null,
    firstFailure: null,
    failures: [],
    stopped: 'time',
  });

  it('a check stopped by its time limit with no failure exits 4 and says "stopped": "time"; with a failure, 3', () => {
    expect(checkExitCode(stoppedAt(0))).toBe(EXIT_STOPPED);
    expect(EXIT_STOPPED).toBe(4);
    expect(verdictJson(stoppedAt(0))).toMatchObject({ cases: 39_000, failed: 0, stopped: 'time' });
    expect(verdictText(stoppedAt(0))).toMatch(/stopped: the check's time limit \(60 s\) ran out before every case was run/);
    expect(checkExitCode(stoppedAt(1))).toBe(EXIT_FAILED);
    expect(checkExitCode({ ...stoppedAt(0), stopped: null })).toBe(0);
    expect(Object.keys(verdictJson({ ...stoppedAt(0), stopped: null }))).not.toContain('stopped');
  });
});
