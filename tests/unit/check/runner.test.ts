import { describe, expect, it } from 'vitest';
import type { Caller, CheckSpec, Outcome } from '../../../src/check/types.ts';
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
    expect(endless).toMatchObject({ failed: 1, firstFailure: { input: [1, 2], got: { timeout: 50 } } });
  });

  it('gives the same cases for the same seed and other cases for another', () => {
    expect(checkCases(add, 30, 7)).toEqual(checkCases(add, 30, 7));
    expect(checkCases(add, 30, 7)).not.toEqual(checkCases(add, 30, 8));
    expect(checkCases(add, 30, 7)[0]).toEqual([1, 2]);
  });
});

describe('runCheck: where a check stops', () => {
  /** A caller that answers add's cases rightly, except as `special` says for the n-th call (from 1). */
  const callerWith = (special: (n: number, signal?: AbortSignal) => Promise<Outcome> | null) => {
    let n = 0;
    const seen: (AbortSignal | undefined)[] = [];
    const caller: Caller = {
      call(_style, args, signal) {
        seen.push(signal);
        const s = special(++n, signal);
        return s ?? Promise.resolve({ kind: 'value', value: (args[0] as number) + (args[1] as number) });
      },
    };
    return { caller, seen, calls: () => n };
  };

  it('ends at the first case that runs out of time: that case failed, the cases after it not run nor counted', async () => {
    const endless = await runCheck(add, vmCaller('function add(a, b) { for (;;) {} }', 'add', 50), { cases: 20 });
    expect(endless).toMatchObject({
      cases: 1,
      passed: 0,
      failed: 1,
      stopped: 'timeout',
      firstFailure: { input: [1, 2], got: { timeout: 50 } },
    });
    const late = callerWith((n) => (n === 4 ? Promise.resolve({ kind: 'timeout', ms: 50 }) : null));
    const v = await runCheck(add, late.caller, { cases: 20 });
    expect(v).toMatchObject({ cases: 4, passed: 3, failed: 1, stopped: 'timeout', firstFailure: { got: { timeout: 50 } } });
    expect(late.calls()).toBe(4); // not shrunk: each try would cost the whole limit
  });

  it('ends at the first case that runs out of memory, which fails with "the code ran out of memory"', async () => {
    const bomb = callerWith((n) => (n === 2 ? Promise.resolve({ kind: 'memory', mb: 512 }) : null));
    const v = await runCheck(add, bomb.caller, { cases: 20 });
    expect(v).toMatchObject({ cases: 2, passed: 1, failed: 1, stopped: 'memory' });
    expect(v.firstFailure).toMatchObject({ got: { error: 'the code ran out of memory' }, why: 'ran out of memory (more than 512 MB)' });
    expect(bomb.calls()).toBe(2);
  });

  it('a case interrupted by Stop is not counted: 10 passed, then Stop, reads 10 of 10, none failed', async () => {
    const ac = new AbortController();
    const stop = callerWith((n) => {
      if (n !== 11) return null;
      ac.abort(); // the user's Stop while case 11 runs: the sandbox answers "stopped"
      return Promise.resolve({ kind: 'error', message: 'stopped', line: null });
    });
    const v = await runCheck(add, stop.caller, { cases: 20, signal: ac.signal });
    expect(v).toMatchObject({ cases: 10, passed: 10, failed: 0, firstFailure: null, stopped: 'aborted' });
  });

  it(
    'the whole check’s time limit stops the case running when it expires (its signal aborted), not counted',
    { timeout: 10_000 },
    async () => {
      // The third case never answers unless its signal is aborted: without the limit the check would hang.
      const hang = callerWith((n, signal) =>
        n === 3
          ? new Promise<Outcome>((resolve) =>
              signal?.addEventListener('abort', () => resolve({ kind: 'error', message: 'stopped', line: null })),
            )
          : null,
      );
      const v = await runCheck(add, hang.caller, { cases: 20, deadlineMs: 300 });
      expect(v).toMatchObject({ cases: 2, passed: 2, failed: 0, firstFailure: null, stopped: 'time' });
      expect(hang.seen[2]?.aborted).toBe(true);
      // A caller that ignores the signal does not hold the check either.
      const deaf = callerWith((n) => (n === 2 ? new Promise<Outcome>(() => {}) : null));
      expect(await runCheck(add, deaf.caller, { cases: 20, deadlineMs: 300 })).toMatchObject({ cases: 1, passed: 1, stopped: 'time' });
    },
  );

  it('making the cases counts in the time limit (100 000 of them take seconds)', async () => {
    // Each generated case takes 2 ms to make: 100 of them outlast a 50 ms limit before any case runs.
    const slow: CheckSpec<[number, number]> = {
      ...add,
      examples: [],
      arbitrary: (fc) =>
        add.arbitrary(fc).map((c) => {
          const t = Date.now();
          while (Date.now() - t < 2) {
            /* making this case is slow */
          }
          return c;
        }),
    };
    const v = await runCheck(slow, callerWith(() => null).caller, { cases: 100, deadlineMs: 50 });
    expect(v).toMatchObject({ cases: 0, passed: 0, failed: 0, stopped: 'time' });
  });
});
