import { describe, expect, it } from 'vitest';
import type { CheckSpec } from '../../../src/check/types.ts';
import { checkCases, runCheck } from '../../../src/check/runner.ts';
import { vmCaller } from '../../check-utils.ts';

/** A toy check: add(a, b) over small integers. */
const add: CheckSpec<[number, number]> = {
  name: 'solve',
  lab: 1,
  route: 'vectors',
  signature: 'add(a, b)',
  starter: 'function add(a, b) {\n  return 0;\n}\n',
  style: 'value',
  arbitrary: (fc) => fc.tuple(fc.integer({ min: -1000, max: 1000 }), fc.integer({ min: -1000, max: 1000 })),
  examples: [[1, 2]],
  expected: ([a, b]) => a + b,
  judge: ([a, b], o) => {
    const got = o.kind === 'value' ? o.value : null;
    return got === a + b ? { ok: true, why: '', got } : { ok: false, why: `expected ${a + b}`, got };
  },
};

describe('runCheck', () => {
  it('counts every case of a right solution as passed', async () => {
    const v = await runCheck(add, vmCaller('function add(a, b) { return a + b; }', 'add'), { cases: 50 });
    expect(v).toMatchObject({ cases: 50, passed: 50, failed: 0, firstFailure: null, stopped: null });
  });

  it('shrinks the first failing case to the smallest input that still fails', async () => {
    const v = await runCheck(add, vmCaller('function add(a, b) { return a > 10 && b > 3 ? a + b + 1 : a + b; }', 'add'), { cases: 200 });
    expect(v.failed).toBeGreaterThan(0);
    expect(v.passed + v.failed).toBe(200);
    expect(v.firstFailure).toMatchObject({ input: [11, 4], case: [11, 4], expected: 15, got: 16 });
  });

  it('reports a thrown error with the student’s message and line, and an endless loop as a time-out', async () => {
    const thrown = await runCheck(add, vmCaller('function add(a, b) {\n  throw new Error("not yet");\n}', 'add'), { cases: 5 });
    expect(thrown.firstFailure?.got).toEqual({ error: 'Error: not yet (line 2)' });
    const endless = await runCheck(add, vmCaller('function add(a, b) { for (;;) {} }', 'add', 50), { cases: 3 });
    expect(endless).toMatchObject({ failed: 3, firstFailure: { input: [1, 2], got: { timeout: 50 } } });
  });

  it('gives the same cases for the same seed and other cases for another', () => {
    expect(checkCases(add, 30, 7)).toEqual(checkCases(add, 30, 7));
    expect(checkCases(add, 30, 7)).not.toEqual(checkCases(add, 30, 8));
    expect(checkCases(add, 30, 7)[0]).toEqual([1, 2]);
  });
});
