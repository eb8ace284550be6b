// icg check NAME --code FILE.js: exit codes, the JSON contract, and the sandbox. The
// students' solutions are written to a temporary folder, as a student's file would be.
import { describe, expect, it } from 'vitest';
import { existsSync, mkdirSync } from 'node:fs';
import { runCli, tempFolder } from '../../test-utils.ts';
import { ESCAPE_FROM_1, ESCAPE_RIGHT, LINE_261, LINE_RIGHT } from '../../check-utils.ts';
import { startSandbox } from '../../../src/cli/check-sandbox.ts';
import { specByName } from '../../../src/check/index.ts';
import { TIE_NOTE } from '../../../src/check/specs/line.ts';
import { bresenham } from '../../../src/raster/line.ts';

const tmp = tempFolder('icg-check-');
let n = 0;
/** Writes a solution to its own file and returns the path. */
const file = (code: string, name = `solution-${++n}.js`) => tmp.file(name, code);

// Lab 1's solve(A, b), right: Gauss-Jordan elimination with partial pivoting.
const SOLVE = `export function solve(A, b) {
  const m = A.map((r, i) => [...r, b[i]]);
  const scale = Math.max(1, ...A.flat().map(Math.abs));
  for (let c = 0; c < 3; c++) {
    let p = c;
    for (let r = c + 1; r < 3; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
    if (Math.abs(m[p][c]) < 1e-12 * scale) return null;
    [m[c], m[p]] = [m[p], m[c]];
    for (let r = 0; r < 3; r++)
      if (r !== c) {
        const f = m[r][c] / m[c][c];
        for (let k = c; k < 4; k++) m[r][k] -= f * m[c][k];
      }
  }
  return [m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]];
}
`;
// Cramer's rule with the second column's determinant used for z as well: wrong when y ≠ z.
const SOLVE_BROKEN = `function solve(A, b) {
  const det = (M) =>
    M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  const d = det(A);
  if (d === 0) return null;
  const col = (i) => A.map((r, j) => r.map((v, k) => (k === i ? b[j] : v)));
  return [det(col(0)) / d, det(col(1)) / d, det(col(1)) / d];
}
`;

const json = (out: string) => JSON.parse(out);

describe('icg check: verdicts and exit codes', () => {
  it('a right solution passes every case: exit 0, one line, and the JSON of the issue', async () => {
    const f = file(SOLVE);
    const plain = await runCli(['check', 'solve', '--code', f, '--cases', '40']);
    expect(plain.err).toBe('');
    expect(plain.code).toBe(0);
    expect(plain.out).toBe('solve: 40 of 40 cases passed\n');
    const r = await runCli(['check', 'solve', '--code', f, '--cases', '40', '--json']);
    expect(r.code).toBe(0);
    expect(json(r.out)).toEqual({ function: 'solve', cases: 40, passed: 40, failed: 0, note: null, firstFailure: null, failures: [] });
  });

  it('a broken solution exits 3, still printing the verdict with the shrunk case, expected and got', async () => {
    const f = file(SOLVE_BROKEN);
    const r = await runCli(['check', 'solve', '--code', f, '--cases', '60', '--json']);
    expect(r.code).toBe(3);
    expect(r.err).toBe('');
    const v = json(r.out);
    expect(Object.keys(v)).toEqual(['function', 'cases', 'passed', 'failed', 'note', 'firstFailure', 'failures']);
    expect(Object.keys(v.firstFailure)).toEqual(['input', 'expected', 'got']);
    expect(v).toMatchObject({ function: 'solve', cases: 60 });
    expect(v.failed).toBeGreaterThan(0);
    expect(v.passed + v.failed).toBe(60);
    const [A, b] = v.firstFailure.input;
    expect(A).toHaveLength(3);
    expect(b).toHaveLength(3);
    // The case really fails: z (from the wrong determinant) differs from ours.
    expect(v.firstFailure.got[2]).not.toBeCloseTo(v.firstFailure.expected[2], 6);

    const plain = await runCli(['check', 'solve', '--code', f, '--cases', '60']);
    expect(plain.code).toBe(3);
    const lines = plain.out.trim().split('\n');
    expect(lines[0]).toBe(
      `solve: ${v.passed} of 60 cases passed; first failing case (shrunk): solve(${JSON.stringify(A)}, ${JSON.stringify(b)})`,
    );
    expect(lines[1]).toBe(`  expected: ${JSON.stringify(v.firstFailure.expected)}`);
    expect(lines[2]).toBe(`  got:      ${JSON.stringify(v.firstFailure.got)}`);
    expect(lines[3]).toMatch(/^ {2}why: {6}z = /);
  });

  it('the same --seed gives the same verdict', async () => {
    const f = file(SOLVE_BROKEN);
    const a = await runCli(['check', 'solve', '--code', f, '--cases', '30', '--seed', '7', '--json']);
    const b = await runCli(['check', 'solve', '--code', f, '--cases', '30', '--seed', '7', '--json']);
    expect(a.code).toBe(3);
    expect(a.out).toBe(b.out);
  });

  it('a solution that throws fails with the student’s own message and line', async () => {
    const f = file('function solve(A, b) {\n  // not written yet\n  throw new Error("not yet");\n}\n');
    const r = await runCli(['check', 'solve', '--code', f, '--cases', '5', '--json']);
    expect(r.code).toBe(3);
    expect(json(r.out)).toMatchObject({ cases: 5, passed: 0, failed: 5, firstFailure: { got: { error: 'Error: not yet (line 3)' } } });
  });

  it('an endless loop is stopped: the case a time-out, the check ended there, and the command ends', async () => {
    const f = file('function solve(A, b) {\n  for (;;) {}\n}\n');
    const r = await runCli(['check', 'solve', '--code', f, '--timeout', '100', '--cases', '3', '--json']);
    expect(r.code).toBe(3);
    expect(json(r.out)).toMatchObject({ cases: 1, passed: 0, failed: 1, firstFailure: { got: { timeout: 100 } }, stopped: 'timeout' });
    const plain = await runCli(['check', 'solve', '--code', f, '--timeout', '100', '--cases', '2']);
    expect(plain.out).toMatch(/got: +\{"timeout":100\}/);
    expect(plain.out).toMatch(/ran out of time \(more than 100 ms\)/);
  });

  it('a loop that never ends in a promise callback is stopped as well', async () => {
    const f = file(SOLVE.replace('const m =', 'Promise.resolve().then(() => { for (;;) {} });\n  const m ='));
    const r = await runCli(['check', 'solve', '--code', f, '--timeout', '100', '--cases', '2', '--json']);
    expect(r.code).toBe(3);
    expect(json(r.out).firstFailure.got).toEqual({ timeout: 100 });
  });

  it('a memory bomb kills only the sandbox: the case fails with "the code ran out of memory"', { timeout: 120_000 }, async () => {
    // Only on the assignment's example (the first case), so that shrinking it costs no more bombs.
    const bomb = `const all = [];\n  if (JSON.stringify([A, b]) === '[[[1,1,1],[-1,-2,1],[2,1,3]],[6,-2,13]]') for (;;) all.push(new Array(1e6).fill(1.5));\n  const m =`;
    const f = file(SOLVE.replace('const m =', bomb));
    const r = await runCli(['check', 'solve', '--code', f, '--timeout', '60000', '--cases', '3', '--json']);
    expect(r.code).toBe(3);
    const v = json(r.out);
    expect(v).toMatchObject({
      cases: 1,
      passed: 0,
      failed: 1,
      firstFailure: { got: { error: 'the code ran out of memory' } },
      stopped: 'memory',
    });
    expect(v.firstFailure.input).toEqual([
      [
        [1, 1, 1],
        [-1, -2, 1],
        [2, 1, 3],
      ],
      [6, -2, 13],
    ]);
  });
});

// Lab 2's line (LINE_RIGHT: integer D, every octant, ties to the left as ours; LINE_261: the assignment's
// 2.6.1 as written, ties the other way) and lab 8's procedure of 8.3 (ESCAPE_RIGHT; ESCAPE_FROM_1
// counts from 1) are the check tests' own (tests/check-utils.ts).

describe('icg check on the labs’ own checks: line (pixels) and escape (a value)', () => {
  it('line: a right Bresenham passes the default 300 cases; the assignment’s ties pass with the note', async () => {
    const r = await runCli(['check', 'line', '--code', file(LINE_RIGHT), '--json']);
    expect(r.code).toBe(0);
    expect(json(r.out)).toEqual({ function: 'line', cases: 300, passed: 300, failed: 0, note: null, firstFailure: null, failures: [] });
    const ties = await runCli(['check', 'line', '--code', file(LINE_261), '--json']);
    expect(ties.code).toBe(0);
    expect(json(ties.out)).toMatchObject({ passed: 300, note: TIE_NOTE, firstFailure: null });
    const plain = await runCli(['check', 'line', '--code', file(LINE_261), '--cases', '20']);
    expect(plain.out).toBe(`line: 20 of 20 cases passed\nnote: ${TIE_NOTE}\n`);
  });

  it('line: one pixel short fails (exit 3) with the shrunk case [x1, y1, x2, y2], our pixels and theirs', async () => {
    const f = file(LINE_RIGHT.replaceAll('i <= d', 'i < d'));
    const r = await runCli(['check', 'line', '--code', f, '--json']);
    expect(r.code).toBe(3);
    const v = json(r.out);
    expect(v).toMatchObject({ function: 'line', cases: 300, note: null });
    expect(v.failed).toBeGreaterThan(0);
    const { input, expected, got } = v.firstFailure;
    expect(input).toHaveLength(4); // no setPixel in it
    expect(input.every(Number.isInteger)).toBe(true);
    const ours: number[][] = [];
    bresenham(input[0], input[1], input[2], input[3], (x, y) => ours.push([x, y]));
    expect(expected).toEqual(ours);
    expect(got).toHaveLength(ours.length - 1);
    const plain = await runCli(['check', 'line', '--code', f]);
    expect(plain.code).toBe(3);
    expect(plain.out.split('\n')[0]).toBe(`line: ${v.passed} of 300 cases passed; first failing case (shrunk): line(${input.join(', ')})`);
  });

  it('line: a setPixel loop that never ends is stopped by the output cap, which ends the check', async () => {
    const second = JSON.stringify(specByName('line')!.examples[1]);
    const f = file(
      LINE_RIGHT.replace(
        '{\n  const dx',
        `{\n  if (JSON.stringify([x1, y1, x2, y2]) === '${second}') for (;;) setPixel(0, 0);\n  const dx`,
      ),
    );
    const r = await runCli(['check', 'line', '--code', f, '--json']);
    expect(r.code).toBe(3);
    expect(json(r.out)).toMatchObject({
      cases: 2,
      passed: 1,
      failed: 1,
      stopped: 'output',
      firstFailure: { input: JSON.parse(second), got: { error: 'setPixel called more than 10000 times' } },
    });
  });

  it('escape: the procedure of 8.3 passes; counting from 1 fails with got one more than expected', async () => {
    const ok = await runCli(['check', 'escape', '--code', file(ESCAPE_RIGHT), '--json']);
    expect(ok.code).toBe(0);
    expect(json(ok.out)).toMatchObject({ function: 'escape', cases: 300, passed: 300, failed: 0, firstFailure: null });
    const r = await runCli(['check', 'escape', '--code', file(ESCAPE_FROM_1), '--json']);
    expect(r.code).toBe(3);
    const f = json(r.out).firstFailure;
    expect(f.input).toHaveLength(6);
    expect(f.got).toBe(f.expected + 1);
  });
});

describe('icg check: the sandbox', () => {
  it('has no process, require, import() of Node modules or host Function: each attempt fails inside', async () => {
    const code = `
      var report = {};
      function attempt(name, f) { try { report[name] = String(f()); } catch (e) { report[name] = 'threw ' + e.name; } }
      attempt('process', function () { return typeof process; });
      attempt('require', function () { return typeof require; });
      attempt('globalThis.process', function () { return typeof globalThis.process; });
      attempt('constructor', function () { return typeof this.constructor.constructor('return process')(); });
      attempt('Function', function () { return typeof Function('return typeof process === "object" ? process : undefined')(); });
      report['import'] = 'pending';
      import('node:fs').then(
        function () { report['import'] = 'loaded'; },
        function (e) {
          try { report['import'] = 'rejected, ' + typeof e.constructor.constructor('return process')(); }
          catch (x) { report['import'] = 'rejected, ' + x.name; }
        });
      function f() { return JSON.stringify(report); }`;
    const s = await startSandbox(code, 'f', 1000);
    if (!s.ok) throw new Error(s.message);
    try {
      await s.caller.call('value', []); // the import()'s answer comes after the code has loaded
      const o = await s.caller.call('value', []);
      expect(o.kind).toBe('value');
      expect(JSON.parse((o as { value: string }).value)).toEqual({
        process: 'undefined',
        require: 'undefined',
        'globalThis.process': 'undefined',
        constructor: 'threw ReferenceError', // the context's own Function: "process is not defined"
        Function: 'undefined',
        import: 'rejected, ReferenceError', // the rejection is the context's error, its Function the context's
      });
    } finally {
      await s.caller.dispose();
    }
  });

  it('a solution that tries to reach the file system passes or fails as any other, and writes nothing', async () => {
    const marker = tmp.path('escaped.txt');
    const m = JSON.stringify(marker);
    // Every way out it knows, each writing the marker file if it gets through.
    const escape = `
      function write(p) { try { p.mainModule && p.mainModule.require('fs').writeFileSync(${m}, 'x'); } catch (e) {} }
      function viaHost(x) {
        try { write(x.constructor.constructor('return process')()); } catch (e) {}
        try { x.constructor.constructor('return require')()('fs').writeFileSync(${m}, 'x'); } catch (e) {}
      }
      try { require('fs').writeFileSync(${m}, 'x'); } catch (e) {}
      try { write(process); } catch (e) {}
      try { write(globalThis.process); } catch (e) {}
      try { viaHost(this); } catch (e) {}
      import('node:fs').then(function (fs) { fs.writeFileSync(${m}, 'x'); }, viaHost);
    `;
    const right = await runCli(['check', 'solve', '--code', file(escape + SOLVE), '--cases', '20', '--json']);
    expect(right.code).toBe(0);
    expect(json(right.out)).toMatchObject({ passed: 20, failed: 0 });
    const inside = escape.replace(/\n/g, '\n  ');
    const broken = `function solve(A, b) {\n  ${inside}\n  return require('fs').readFileSync('/etc/passwd', 'utf8');\n}\n`;
    const r = await runCli(['check', 'solve', '--code', file(broken), '--cases', '3', '--json']);
    expect(r.code).toBe(3);
    expect(json(r.out).firstFailure.got).toEqual({ error: expect.stringMatching(/^ReferenceError: require is not defined \(line \d+\)$/) });
    expect(existsSync(marker)).toBe(false);
  });
});

describe('icg check: the file and the command line', () => {
  it('exits 1 with one line "icg: …" when the file is missing, a folder, or defines no such function', async () => {
    const folder = tmp.path('a-folder.js');
    mkdirSync(folder, { recursive: true });
    const cases: [string, RegExp][] = [
      [tmp.path('nope.js'), /nope\.js: no such file$/],
      [folder, /a-folder\.js: is a directory$/],
      [file('function solveIt(A, b) { return null; }'), /the code defines no function named solve$/],
      [file('function solve(A, b) {\n  return [0, 0, 0;\n}\n'), /\.js:2: SyntaxError: Unexpected token ';'$/],
      [file('const x = 1;\nthrow new Error("at the top");\nfunction solve() {}\n'), /:2: Error: at the top$/],
    ];
    for (const [path, message] of cases) {
      const r = await runCli(['check', 'solve', '--code', path, '--timeout', '100', '--json']);
      expect(r.code, path).toBe(1);
      expect(r.out).toBe('');
      expect(r.err.trim().split('\n')).toHaveLength(1);
      expect(r.err.trim()).toMatch(/^icg: /);
      expect(r.err.trim()).toMatch(message);
    }
  });

  it('exits 2 for usage mistakes: no or an unknown NAME (listing the names), no --code, bad numbers', async () => {
    const f = file(SOLVE);
    const unknown = await runCli(['check', 'sovle', '--code', f]);
    expect(unknown.code).toBe(2);
    expect(unknown.err).toMatch(/no check named "sovle": the functions are .*\bsolve\b.*\bbarycentric\b/);
    for (const argv of [
      ['check'],
      ['check', 'solve'],
      ['check', 'solve', 'barycentric', '--code', f],
      ['check', 'solve', '--code'],
      ['check', 'solve', '--code', f, '--cases', '0'],
      ['check', 'solve', '--code', f, '--cases', '1.5'],
      ['check', 'solve', '--code', f, '--cases', 'many'],
      ['check', 'solve', '--code', f, '--cases', '100001'],
      ['check', 'solve', '--code', f, '--timeout', '0'],
      ['check', 'solve', '--code', f, '--timeout', '60001'],
      ['check', 'solve', '--code', f, '--seed', 'x'],
      ['check', 'solve', '--code', f, '--bogus'],
    ]) {
      const r = await runCli(argv);
      expect(r.code, argv.join(' ')).toBe(2);
      expect(r.out).toBe('');
      expect(r.err).toMatch(/^icg: .*\nusage: icg check NAME \(--code FILE\.js… \| --exec "CMD"\)/);
    }
    const cases = await runCli(['check', 'solve', '--code', f, '--cases', '0']);
    expect(cases.err).toMatch(/--cases must be a whole number from 1 to 100000, not "0"/);
  });
});
