// The harness test of a language run by an interpreter (Python, JavaScript): for each of the 14
// functions, icg check NAME --exec "<interpreter> NAME.<ext>" with a right solution spliced between
// the markers passes, a wrong one fails with a small shrunk case, and the starter as written runs
// and fails. Skipped, saying so, when the interpreter is not on the machine.
import { describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { SPECS } from '../../../src/check/index.ts';
import type { Lang } from '../../../src/check/harness/index.ts';
import { hasCommand, writeHarness } from './harness-utils.ts';

export function describeInterpretedHarness(
  language: string,
  lang: Lang,
  interpreter: string,
  solutions: Record<string, { right: string; wrong: string }>,
): void {
  const found = hasCommand(interpreter);
  if (!found) console.warn(`the ${language} harness tests are skipped: ${interpreter} was not found`);
  const tmp = tempFolder(`icg-harness-${lang}-`);
  const cases = process.env.HARNESS_CASES ?? '50';
  const check = (name: string, file: string, more: string[]) => runCli(['check', name, '--exec', `${interpreter} ${file}`, ...more]);

  describe.skipIf(!found)(`the ${language} harness, through icg check --exec`, () => {
    for (const spec of SPECS) {
      it(`${spec.name}: a right solution passes, a wrong one fails with a small shrunk case`, async () => {
        const right = writeHarness(tmp.dir, spec.name, lang, solutions[spec.name].right);
        const ok = await check(spec.name, right, ['--cases', cases, '--json']);
        expect(ok.err).toBe('');
        const v = JSON.parse(ok.out);
        expect(v, ok.out).toMatchObject({ function: spec.name, passed: v.cases, failed: 0, firstFailure: null });
        expect(ok.code).toBe(0);

        const wrong = writeHarness(tmp.dir, spec.name, lang, solutions[spec.name].wrong);
        const bad = await check(spec.name, wrong, ['--cases', cases, '--json']);
        expect(bad.code, bad.out + bad.err).toBe(3);
        const w = JSON.parse(bad.out);
        expect(w.failed).toBeGreaterThan(0);
        expect(w.firstFailure.got).not.toHaveProperty('error');
        expect(JSON.stringify(w.firstFailure.input).length).toBeLessThan(400);
      }, 60_000);
    }

    it('the starter as written runs and fails (the body does nothing useful yet)', async () => {
      const r = await check('line', writeHarness(tmp.dir, 'line', lang), ['--cases', '5']);
      expect(r.code).toBe(3);
      expect(r.out).toMatch(/^line: \d of 5 cases passed; first failing case \(shrunk\): line\(/);
    }, 30_000);
  });
}
