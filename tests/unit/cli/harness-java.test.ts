// icg check NAME --exec "java -cp DIR Name" on the Java harness of each of the 14 functions: a right
// solution spliced between the markers passes, a wrong one fails with a small shrunk case; the
// starters compile as written; a thrown exception, a StackOverflowError and System.out's debugging
// lines are told as the protocol says. Skipped, saying so, when javac or java is not on the machine.
// javac takes a second or more per call, so every folder's classes (one class per function, named
// after it) compile in one call: the starters, the right, the wrong and the odd solutions.
import { execFile } from 'node:child_process';
import { mkdirSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { beforeAll, describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { SPECS } from '../../../src/check/index.ts';
import { harnessFor } from '../../../src/check/harness/index.ts';
import { JAVA } from './harness-solutions-java.ts';
import { hasCommand, writeHarness } from './harness-utils.ts';

const java = hasCommand('javac', '-version') && hasCommand('java', '-version');
if (!java) console.warn('harness-java.test.ts: javac or java was not found, so the Java harness tests are skipped');
const tmp = tempFolder('icg-harness-java-');
const CASES = process.env.HARNESS_CASES ?? '60';
// a quick start-up: the cases are few and short
const JVM = 'java -XX:+UseSerialGC -XX:TieredStopAtLevel=1 -Xshare:auto';
const cls = (name: string) =>
  harnessFor(
    SPECS.find((s) => s.name === name)!,
    'java',
  )!.file.replace(/\.java$/, '');

/** The odd solutions: each shows one thing the harness must tell. */
const ODD: Record<string, string> = {
  line: JAVA.line.right.replace(
    'int dx =',
    'System.out.println("debugging " + x1);\n    if (x2 < x1) throw new IllegalStateException("left-going\\nline");\n    int dx =',
  ),
  solve: 'static double[] solve(double[][] A, double[] b) {\n    return solve(A, b);\n}',
  project: 'static double[] project(double[] eye, double[] gaze, double[] point) {\n    return null;\n}',
  fillPolygon: 'static void fillPolygon(int[][] points) {\n    for (;;) setPixel(0, 0);\n}',
};

/** Writes the harness of every function of `solutions` (all 14 when undefined: the starters) into DIR and compiles them in one javac call. */
async function build(dir: string, solutions?: Record<string, string>): Promise<string> {
  const src = join(tmp.dir, dir);
  mkdirSync(src, { recursive: true });
  const files = SPECS.filter((s) => !solutions || s.name in solutions).map((s) => writeHarness(src, s.name, 'java', solutions?.[s.name]));
  const out = join(src, 'out');
  await promisify(execFile)('javac', ['-J-XX:TieredStopAtLevel=1', '-J-XX:+UseSerialGC', '-d', out, ...files], { timeout: 120_000 });
  return out;
}

const pick = (k: 'right' | 'wrong') => Object.fromEntries(SPECS.map((s) => [s.name, JAVA[s.name][k]]));
const dirs: Record<'starter' | 'right' | 'wrong' | 'odd', string> = { starter: '', right: '', wrong: '', odd: '' };

const check = (name: string, dir: string, cases = CASES) =>
  runCli(['check', name, '--exec', `${JVM} -cp ${dir} ${cls(name)}`, '--cases', cases, '--json']);

describe.skipIf(!java)('the Java harness, through icg check --exec', () => {
  beforeAll(async () => {
    // two javac at a time: the machine may have two cores
    [dirs.starter, dirs.right] = await Promise.all([build('starter'), build('right', pick('right'))]);
    [dirs.wrong, dirs.odd] = await Promise.all([build('wrong', pick('wrong')), build('odd', ODD)]);
  }, 180_000);

  it('every starter compiles as written (the class named after the file)', () => {
    const classes = readdirSync(dirs.starter).filter((f) => !f.includes('$'));
    expect(classes.sort()).toEqual(SPECS.map((s) => `${cls(s.name)}.class`).sort());
  });

  for (const spec of SPECS) {
    it(`${spec.name}: a right solution passes, a wrong one fails with a small shrunk case`, async () => {
      const [ok, bad] = await Promise.all([check(spec.name, dirs.right), check(spec.name, dirs.wrong)]);
      expect(ok.err).toBe('');
      const v = JSON.parse(ok.out);
      expect(v, ok.out).toMatchObject({ function: spec.name, passed: v.cases, failed: 0, firstFailure: null });
      expect(ok.code).toBe(0);

      expect(bad.code, bad.out + bad.err).toBe(3);
      const w = JSON.parse(bad.out);
      expect(w.failed).toBeGreaterThan(0);
      expect(w.firstFailure.got, bad.out).not.toHaveProperty('error');
      expect(JSON.stringify(w.firstFailure.input).length).toBeLessThan(400);
    }, 60_000);
  }

  it('the starter runs and fails (its body does nothing useful yet)', async () => {
    const r = await runCli(['check', 'line', '--exec', `${JVM} -cp ${dirs.starter} Line`, '--cases', '5']);
    expect(r.code).toBe(3);
    expect(r.out).toMatch(/^line: \d of 5 cases passed; first failing case \(shrunk\): line\(/);
  }, 30_000);

  it("a thrown exception is the case's error, with its type, message on one line and the line in the file; System.out goes to stderr", async () => {
    const r = await check('line', dirs.odd, '30');
    expect(r.code).toBe(3);
    const v = JSON.parse(r.out);
    // the line of the throw: the harness's lines above the markers, then the solution's third line
    const text = harnessFor(
      SPECS.find((s) => s.name === 'line')!,
      'java',
    )!.text;
    const at = text.split('\n').findIndex((l) => l.includes('YOUR CODE BEGINS')) + 1 + 3;
    expect(r.out).not.toContain('cannot be read'); // "debugging 0" went to stderr
    expect(v.failures.map((f: { got: unknown }) => f.got)).toContainEqual({ error: `IllegalStateException: left-going line (line ${at})` });
  }, 60_000);

  it('a StackOverflowError is caught and told; null is no solution', async () => {
    const [deep, none] = await Promise.all([check('solve', dirs.odd, '5'), check('project', dirs.odd, '20')]);
    expect(deep.code).toBe(3);
    expect(JSON.parse(deep.out).firstFailure.got.error).toMatch(/^StackOverflowError \(line \d+\)$/);
    expect(none.code).toBe(3);
    const p = JSON.parse(none.out);
    expect(p.firstFailure.got).toBeNull();
    expect(p.firstFailure.expected).not.toBeNull();
  }, 60_000);

  it('a setPixel loop that never ends stops the check at its first case', async () => {
    const r = await check('fillPolygon', dirs.odd);
    expect(r.code).toBe(3);
    const v = JSON.parse(r.out);
    expect(v).toMatchObject({ cases: 1, failed: 1, stopped: 'output' });
    expect(v.firstFailure.got.error).toMatch(/^setPixel called more than \d+ times$/);
  }, 30_000);

  it('the harness itself stops setPixel past 1,000,000 calls and says overflow', async () => {
    const run = promisify(execFile)('java', ['-cp', dirs.odd, 'FillPolygon'], { maxBuffer: 64 << 20, timeout: 30_000 });
    run.child.stdin!.end('fillPolygon 3 0 0 1 0 0 1\n');
    const lines = (await run).stdout.split('\n');
    expect(lines.slice(0, 2)).toEqual(['ready', '0 0']);
    expect(lines.length).toBe(1 + 1_000_000 + 3); // ready, the pixels, overflow, end and the last newline
    expect(lines.slice(-3)).toEqual(['overflow', 'end', '']);
  }, 30_000);

  it('the file is ASCII (javac of JDK 17 reads it in the locale charset) and starts with its build and run lines', () => {
    for (const spec of SPECS) {
      const h = harnessFor(spec, 'java')!;
      expect(h.text).toMatch(/^[ -~\n]*$/);
      const c = cls(spec.name);
      expect(h.file).toBe(`${c}.java`);
      expect(h.text.split('\n').slice(0, 2)).toEqual([`// build: javac ${c}.java`, `// run: java ${c}`]);
      expect(h.text).toContain(`public class ${c} {`);
    }
  });
});
