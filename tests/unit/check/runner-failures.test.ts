import { describe, expect, it } from 'vitest';
import type { Caller, Failure, Json } from '../../../src/check/types.ts';
import { outputCap, runCheck } from '../../../src/check/runner.ts';
import { OUTPUT_LIMIT } from '../../../src/check/sandbox-program.ts';
import { LINE_RIGHT, specNamed, vmCaller } from '../../check-utils.ts';

/** A caller that counts the cases it was given. */
const counted = (inner: Caller) => {
  let n = 0;
  const caller: Caller = { call: (style, args, signal, limit) => (n++, inner.call(style, args, signal, limit)) };
  return { caller, calls: () => n };
};
const size = (f: Failure) => (f.case as number[]).reduce((s, v) => s + Math.abs(v), 0);

// Throws on every left-going line; the others are right, except that steep lines going up end one pixel short.
const LEFT_THROWS = `function line(x1, y1, x2, y2, setPixel) {
  if (x2 < x1) throw new Error('left-going lines are not done yet');
  const right = ${JSON.stringify(LINE_RIGHT)};
  const pixels = [];
  new Function('return ' + right)()(x1, y1, x2, y2, (x, y) => pixels.push([x, y]));
  if (y2 - y1 > x2 - x1) pixels.pop();
  for (const [x, y] of pixels) setPixel(x, y);
}`;

describe('runCheck: distinct failures', () => {
  it('a line() that throws on left-going lines and misses a pixel elsewhere gets both failures, each shrunk the same way', async () => {
    const v = await runCheck(specNamed('line'), vmCaller(LEFT_THROWS, 'line'), { cases: 300 });
    expect(v.failures).toHaveLength(2);
    const [wrong, thrown] = v.failures;
    expect(v.firstFailure).toEqual(wrong); // the examples: [0, 0, 3, 7] (steep, going up) misses a pixel, then [0, 0, -3, 7] throws
    expect(thrown).toMatchObject({ problem: 'error', got: { error: 'Error: left-going lines are not done yet (line 2)' } });
    const [x1, , x2] = thrown.case as number[];
    expect(x2).toBeLessThan(x1); // still a left-going line
    expect(size(thrown)).toBe(1); // line(0, 0, -1, 0) or the like
    expect(wrong.problem).toBeUndefined();
    expect(wrong.why).toMatch(/missing/);
    expect(size(wrong)).toBeLessThanOrEqual(2); // line(0, 0, 0, 1): a steep line going up
  });

  it('a correct solution has no failures; one kind of failure is one entry', async () => {
    expect((await runCheck(specNamed('line'), vmCaller(LINE_RIGHT, 'line'), { cases: 100 })).failures).toEqual([]);
    const v = await runCheck(specNamed('line'), vmCaller('function line() { throw new Error("nothing yet"); }', 'line'), { cases: 100 });
    expect(v.failures).toHaveLength(1);
    expect(v.failures[0]).toMatchObject({ case: [0, 0, 0, 0], got: { error: 'Error: nothing yet (line 1)' } });
  });

  it('keeps at most three distinct failures, in the order they were found', async () => {
    // a different error line per quadrant of the end point, and a wrong answer for the rest
    const code = `function line(x1, y1, x2, y2, setPixel) {
  if (x2 < x1 && y2 < y1) throw new Error('a');
  if (x2 < x1) throw new Error('b');
  if (y2 < y1) throw new RangeError('c');
  setPixel(x1, y1);
}`;
    const v = await runCheck(specNamed('line'), vmCaller(code, 'line'), { cases: 300 });
    expect(v.failures).toHaveLength(3);
    expect(v.failures.map((f) => (f.got as { error?: Json }).error ?? 'wrong')).toEqual([
      'wrong',
      'Error: b (line 3)',
      'Error: a (line 2)',
    ]);
  });

  it('the failures found before a time-out are reported and shrunk; the time-out is the last one, not shrunk', async () => {
    const code = `function line(x1, y1, x2, y2, setPixel) {
  if (x1 === 0 && x2 === -7) for (;;) {}
  setPixel(x1, y1);
}`;
    const v = await runCheck(specNamed('line'), vmCaller(code, 'line', 50), { cases: 300 });
    expect(v.stopped).toBe('timeout');
    expect(v.failures).toHaveLength(2);
    expect(v.failures[0]).toMatchObject({ case: [0, 0, 0, 1] }); // the wrong answer, shrunk
    expect(v.failures[1]).toMatchObject({ case: [0, 0, -7, 3], problem: 'timeout', got: { timeout: 50 } });
  });
});

describe('runCheck: the setPixel cap', () => {
  it('ends the check at the first case that calls setPixel past its cap, which is ten times the case’s pixels (at least 10 000)', async () => {
    const spec = specNamed('line');
    const c = counted(vmCaller('function line(x1, y1, x2, y2, setPixel) { for (;;) setPixel(x1, y1); }', 'line'));
    const v = await runCheck(spec, c.caller, { cases: 300 });
    expect(c.calls()).toBe(1);
    expect(v).toMatchObject({ cases: 1, failed: 1, stopped: 'output' });
    expect(v.firstFailure).toMatchObject({
      case: [10, 10, 200, 100],
      problem: 'output',
      got: { error: 'setPixel called more than 10000 times' },
    });
    expect(v.failures).toHaveLength(1);
    expect(outputCap(spec, [10, 10, 200, 100])).toBe(10_000);
    expect(outputCap(spec, [0, 0, 2000, 10])).toBe(20_010);
    expect(
      outputCap(specNamed('fillPolygon'), [
        [
          [0, 0],
          [3000, 0],
          [3000, 100],
        ],
      ]),
    ).toBe(OUTPUT_LIMIT);
  });

  it('a failure found before the cap is still reported and shrunk', async () => {
    const code = `function line(x1, y1, x2, y2, setPixel) {
  if (x2 < 0 && y2 < 0) for (;;) setPixel(x1, y1);
  setPixel(x1, y1);
}`;
    const v = await runCheck(specNamed('line'), vmCaller(code, 'line'), { cases: 300 });
    expect(v.stopped).toBe('output');
    expect(v.failures.map((f) => f.problem ?? 'wrong')).toEqual(['wrong', 'output']);
    expect(v.failures[0].case).toEqual([0, 0, 0, 1]);
  });
});
