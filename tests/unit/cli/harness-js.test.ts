// icg check NAME --exec "node NAME.js" on the JavaScript harness of each of the 14 functions: a
// right solution spliced between the markers passes, a wrong one fails with a small shrunk case.
// Skipped, saying so, when node is not on the machine.
import { describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { SPECS } from '../../../src/check/index.ts';
import { JAVASCRIPT } from './harness-solutions.ts';
import { hasCommand, writeHarness } from './harness-utils.ts';

const node = hasCommand('node');
if (!node) console.warn('harness-js.test.ts: node was not found, so the JavaScript harness tests are skipped');
const tmp = tempFolder('icg-harness-js-');
const CASES = process.env.HARNESS_CASES ?? '50';

describe.skipIf(!node)('the JavaScript harness, through icg check --exec', () => {
  for (const spec of SPECS) {
    it(`${spec.name}: a right solution passes, a wrong one fails with a small shrunk case`, async () => {
      const right = writeHarness(`${tmp.dir}`, spec.name, 'js', JAVASCRIPT[spec.name].right);
      const ok = await runCli(['check', spec.name, '--exec', `node ${right}`, '--cases', CASES, '--json']);
      expect(ok.err).toBe('');
      const v = JSON.parse(ok.out);
      expect(v, ok.out).toMatchObject({ function: spec.name, passed: v.cases, failed: 0, firstFailure: null });
      expect(ok.code).toBe(0);

      const wrong = writeHarness(tmp.dir, spec.name, 'js', JAVASCRIPT[spec.name].wrong);
      const bad = await runCli(['check', spec.name, '--exec', `node ${wrong}`, '--cases', CASES, '--json']);
      expect(bad.code, bad.out + bad.err).toBe(3);
      const w = JSON.parse(bad.out);
      expect(w.failed).toBeGreaterThan(0);
      expect(w.firstFailure.got).not.toHaveProperty('error');
      expect(JSON.stringify(w.firstFailure.input).length).toBeLessThan(400);
    }, 60_000);
  }

  it('the starter as written runs and fails (the body does nothing useful yet)', async () => {
    const starter = writeHarness(tmp.dir, 'line', 'js');
    const r = await runCli(['check', 'line', '--exec', `node ${starter}`, '--cases', '5']);
    expect(r.code).toBe(3);
    expect(r.out).toMatch(/^line: \d of 5 cases passed; first failing case \(shrunk\): line\(/);
  }, 30_000);
});
