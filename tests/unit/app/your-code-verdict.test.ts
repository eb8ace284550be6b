// What the page says about a case that gave no answer (a time-out, a throw, too many pixels) and
// about one that returned a value, whatever its shape: a returned { timeout: 1 } is an answer.
import { describe, expect, it } from 'vitest';
import { gotProblem } from '../../../src/app/your-code/verdict.ts';
import { judgeOutcome } from '../../../src/check/runner.ts';
import { checkCode, specNamed } from '../../check-utils.ts';
import type { Json } from '../../../src/check/types.ts';

const escape = specNamed('escape');
const input = [0, 0, 0, 0, 2, 10];

describe('the runner’s outcome and a returned object are different kinds', () => {
  it('a returned { timeout: 1 } or { error: "…" } is a wrong answer, not a time-out or an error', () => {
    for (const value of [{ timeout: 1 }, { error: 'no' }] as Json[]) {
      const r = judgeOutcome(escape, input, { kind: 'value', value });
      expect(r).toMatchObject({ ok: false, got: value });
      expect(r.problem).toBeUndefined();
      expect(gotProblem(r)).toBeNull();
    }
  });

  it('a time-out, a throw, too many pixels and running out of memory are the runner’s, and the page says which', () => {
    const timeout = judgeOutcome(escape, input, { kind: 'timeout', ms: 1000 });
    expect(timeout.problem).toBe('timeout');
    expect(gotProblem(timeout)).toMatch(/ran out of time: no answer within 1000 ms/);
    const thrown = judgeOutcome(escape, input, { kind: 'error', message: 'Error: no', line: 3 });
    expect(thrown.problem).toBe('error');
    expect(gotProblem(thrown)).toBe('Your code threw: Error: no (line 3)');
    const memory = judgeOutcome(escape, input, { kind: 'memory', mb: 512 });
    expect(gotProblem(memory)).toMatch(/ran out of memory/);
    const output = judgeOutcome(specNamed('line'), [0, 0, 1, 1], { kind: 'output', limit: 1000000 });
    expect(gotProblem(output)).toMatch(/called setPixel more than 1000000 times/);
  });

  it('a check’s first failure says which kind it is', async () => {
    const returned = await checkCode('escape', 'function escape() { return { error: "a string" }; }', 3);
    expect(returned.firstFailure).toMatchObject({ got: { error: 'a string' } });
    expect(returned.firstFailure!.problem).toBeUndefined();
    expect(gotProblem(returned.firstFailure!)).toBeNull();
    const thrown = await checkCode('escape', 'function escape() { throw new Error("a string"); }', 3);
    expect(thrown.firstFailure!.problem).toBe('error');
    expect(gotProblem(thrown.firstFailure!)).toMatch(/^Your code threw: Error: a string/);
  });
});
