// icg check NAME --exec ./NAME on the C++ harness of each of the 14 functions, built with the
// harness's own build: line (g++ -O2 -std=c++17): a right solution spliced between the markers
// passes, a wrong one fails with a small shrunk case; the starters compile as given; a throw and a
// setPixel loop that never ends get their own verdicts. Every program is built once, two at a
// time, before the tests. Skipped, saying so, when g++ is not on the machine.
import { exec } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { beforeAll, describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { SPECS, specByName } from '../../../src/check/index.ts';
import { harnessFor } from '../../../src/check/harness/index.ts';
import { CPP } from './harness-solutions-cpp.ts';
import { hasCommand, writeHarness } from './harness-utils.ts';

const run = promisify(exec);
const gpp = hasCommand('g++');
if (!gpp) console.warn('harness-cpp.test.ts: g++ not found, so the C++ harness tests are skipped');
const tmp = tempFolder('icg-harness-cpp-');
const CASES = process.env.HARNESS_CASES ?? '60';

const THROWS = `void line(int x1, int y1, int x2, int y2) {
  if (x2 < x1) throw std::invalid_argument("left-going lines are not done yet");
  for (int x = x1; x <= x2; x++) setPixel(x, y1 + (y2 - y1) * (x - x1) / (x2 == x1 ? 1 : x2 - x1));
}`;
const LOOPS = `void line(int x1, int y1, int x2, int y2) {
  for (;;) setPixel(x1, y1);
}`;

/** A folder's program: `dir/name` built from `dir/name.cpp`. */
const program = (dir: string, name: string) => join(tmp.dir, dir, name);
/** The g++ messages of each build that failed, by its program's path. */
const failed = new Map<string, string>();

/** Runs each command in its folder, `width` at a time; a failure's stderr goes into `failed`. */
async function buildAll(jobs: { cwd: string; cmd: string; key: string }[], width = 2): Promise<void> {
  let next = 0;
  const worker = async () => {
    while (next < jobs.length) {
      const job = jobs[next++];
      try {
        await run(job.cmd, { cwd: job.cwd, timeout: 120_000 });
      } catch (e) {
        failed.set(job.key, String((e as { stderr?: string }).stderr ?? e));
      }
    }
  };
  await Promise.all(Array.from({ length: width }, worker));
}

describe.skipIf(!gpp)('the C++ harness, built with g++ and run through icg check --exec', () => {
  beforeAll(async () => {
    if (!gpp) return;
    const jobs: { cwd: string; cmd: string; key: string }[] = [];
    const add = (dir: string, name: string, solution?: string, syntaxOnly = false) => {
      const cwd = join(tmp.dir, dir);
      mkdirSync(cwd, { recursive: true });
      writeHarness(cwd, name, 'cpp', solution);
      const h = harnessFor(specByName(name)!, 'cpp')!;
      // the starters are only compiled (the whole check of a built one is below): -fsyntax-only is all of
      // C++'s checks, at a third of the time
      const cmd = syntaxOnly ? `g++ -std=c++17 -Wall -Werror -fsyntax-only ${h.file}` : h.build!;
      jobs.push({ cwd, cmd, key: program(dir, name) });
    };
    for (const spec of SPECS) {
      add('right', spec.name, CPP[spec.name].right);
      add('wrong', spec.name, CPP[spec.name].wrong);
      add('starter', spec.name, undefined, spec.name !== 'line');
    }
    add('throws', 'line', THROWS);
    add('loops', 'line', LOOPS);
    add('prints', 'line', CPP.line.right.replace('{\n', '{\n  std::printf("x1 = %d\\n", x1);\n'));
    add('types', 'escape', CPP.escape.right.replace('int escape(', 'long escape(').replace('int k =', 'long k ='));
    await buildAll(jobs);
  }, 240_000);

  for (const spec of SPECS) {
    it(`${spec.name}: a right solution passes, a wrong one fails with a small shrunk case`, async () => {
      const right = program('right', spec.name);
      expect(failed.get(right), 'the right solution builds').toBeUndefined();
      const ok = await runCli(['check', spec.name, '--exec', right, '--cases', CASES, '--json']);
      expect(ok.err).toBe('');
      const v = JSON.parse(ok.out);
      expect(v, ok.out).toMatchObject({ function: spec.name, passed: v.cases, failed: 0, firstFailure: null });
      expect(ok.code).toBe(0);

      const wrong = program('wrong', spec.name);
      expect(failed.get(wrong), 'the wrong solution builds').toBeUndefined();
      const bad = await runCli(['check', spec.name, '--exec', wrong, '--cases', CASES, '--json']);
      expect(bad.code, bad.out + bad.err).toBe(3);
      const w = JSON.parse(bad.out);
      expect(w.failed).toBeGreaterThan(0);
      expect(w.firstFailure.got).not.toHaveProperty('error');
      expect(JSON.stringify(w.firstFailure.input).length).toBeLessThan(400);
    }, 60_000);
  }

  it('every starter compiles as given, without a warning of -Wall', () => {
    const errors = SPECS.map((s) => failed.get(program('starter', s.name))).filter((e) => e !== undefined);
    expect(errors).toEqual([]);
  });

  it('the line starter as built runs and fails (its body does nothing useful yet)', async () => {
    const r = await runCli(['check', 'line', '--exec', program('starter', 'line'), '--cases', '5']);
    expect(r.code).toBe(3);
    expect(r.out).toMatch(/^line: \d of 5 cases passed; first failing case \(shrunk\): line\(/);
  }, 30_000);

  it("a thrown std::exception is the failure's error, with its kind and message", async () => {
    const r = await runCli(['check', 'line', '--exec', program('throws', 'line'), '--cases', CASES, '--json']);
    expect(r.code).toBe(3);
    const errors = JSON.parse(r.out).failures.map((f: { got: { error?: string } }) => f.got.error);
    expect(errors).toContain('std::invalid_argument: left-going lines are not done yet');
  }, 30_000);

  it('a printf on standard output is told at its first case, as what cannot be read (std::cout goes to stderr)', async () => {
    const r = await runCli(['check', 'line', '--exec', program('prints', 'line'), '--cases', CASES, '--json']);
    expect(r.code).toBe(3);
    expect(JSON.parse(r.out).firstFailure.got.error).toMatch(/^the program printed what cannot be read: "x1" is not a number/);
  }, 30_000);

  it('a return type of its own (long for int) is read as well', async () => {
    const r = await runCli(['check', 'escape', '--exec', program('types', 'escape'), '--cases', '30']);
    expect(r.out).toMatch(/^escape: 30 of 30 cases passed/);
    expect(r.code).toBe(0);
  }, 30_000);

  it('a setPixel loop that never ends stops the check at its first case', async () => {
    const r = await runCli(['check', 'line', '--exec', program('loops', 'line'), '--cases', CASES, '--json']);
    expect(r.code).toBe(3);
    const v = JSON.parse(r.out);
    expect(v.cases).toBe(1);
    expect(JSON.stringify(v.firstFailure)).toMatch(/setPixel/);
  }, 30_000);
});

describe('the C++ harness as docs/your-code.md shows it', () => {
  it("the Signatures table's C++ column is each harness's signature", () => {
    const doc = readFileSync(new URL('../../../docs/your-code.md', import.meta.url), 'utf8');
    const tight = (t: string) => t.replace(/,\s+/g, ',');
    for (const spec of SPECS) {
      const row = doc.split('\n').find((l) => l.startsWith(`| ${spec.name} |`));
      const shown = /^\| \w+ \| `([^`]+)`/.exec(row ?? '')?.[1];
      expect(shown, `${spec.name}'s row`).toBeDefined();
      expect(tight(harnessFor(spec, 'cpp')!.text)).toContain(`${tight(shown!)} {`);
    }
  });
});
