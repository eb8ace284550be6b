// Pasted program output: every number read with the precision it was printed with, and a paste of
// C++ cout / printf("%f") / Python "%.6f" output compared within that precision.
import { describe, expect, it } from 'vitest';
import { readPrinted } from '../../../src/check/printed.ts';
import { judgeOutcome } from '../../../src/check/runner.ts';
import { parseViewMatrix, parseProjected } from '../../../src/labs/projection/code.ts';
import { specNamed } from '../../check-utils.ts';
import type { Json } from '../../../src/check/types.ts';

const close = (a: number, b: number) => Math.abs(a - b) <= 1e-3 * b;

describe('readPrinted', () => {
  it('gives each number half a unit of its last printed digit, exponents included', () => {
    const r = readPrinted('-0.707107 0.000001 1.5e-07 2.50E+3 12.25');
    expect(r.values).toEqual([-0.707107, 0.000001, 1.5e-7, 2500, 12.25]);
    expect(close(r.within[0], 5e-7)).toBe(true);
    expect(close(r.within[1], 5e-7)).toBe(true); // printf("%f") of 1.2e-6
    expect(close(r.within[2], 5e-9)).toBe(true);
    expect(close(r.within[3], 5)).toBe(true); // 2.50E+3: its mantissa's last digit is tens
    expect(close(r.within[4], 5e-5)).toBe(true); // 12.25 beside six-digit numbers: cout’s 12.2500
  });

  it('holds a number printed short (cout drops trailing zeros: 0.5, 1) to the digits the program prints elsewhere', () => {
    const r = readPrinted('0.707107 0.5 1 -1');
    expect(close(r.within[1], 5e-7)).toBe(true); // cout's 0.5 is 0.500000
    expect(close(r.within[2], 5e-6)).toBe(true); // cout's 1 is 1.00000
    const ints = readPrinted('[x y z] = [1 2 3]');
    expect(ints.within.every((w) => w <= 5e-5)).toBe(true); // a whole number alone is never ± 0.5
  });

  it('reads NaN and infinities with no precision, and Python’s full digits nearly exactly', () => {
    const r = readPrinted('nan -inf 0.30000000000000004');
    expect(r.values).toEqual([{ nonFinite: 'NaN' }, { nonFinite: '-Infinity' }, 0.30000000000000004]);
    expect(r.within[2]).toBeLessThan(1e-16);
  });
});

/** T as C++'s cout prints it (6 significant digits, trailing zeros dropped) and as printf("%f"). */
const cout = (x: number) => String(Number(x.toPrecision(6)));
const fixed = (x: number) => x.toFixed(6);

describe('paste mode compares within the precision printed', () => {
  const view = specNamed('viewMatrix');
  const eye: Json = [1, 1, 3],
    gaze: Json = [0, 0, 0];
  const T = view.expected([eye, gaze]) as number[][];

  it('accepts lab 5’s T printed by cout, printf("%f") and Python "%.6f"', () => {
    for (const fmt of [cout, fixed]) {
      const text = 'T =\n' + T.map((row) => row.map(fmt).join(' ')).join('\n');
      const r = judgeOutcome(view, [eye, gaze], parseViewMatrix(text) as never);
      expect(r.ok, `${text}\n${r.why}`).toBe(true);
      expect(r.got).toEqual(T.map((row) => row.map((x) => Number(fmt(x)))));
    }
  });

  it('still refuses a T one digit off, naming the number as printed', () => {
    const rows = T.map((row) => row.map(fixed));
    rows[0][0] = (T[0][0] + 2e-6).toFixed(6);
    const r = judgeOutcome(view, [eye, gaze], parseViewMatrix(rows.map((row) => row.join(' ')).join('\n')) as never);
    expect(r.ok).toBe(false);
    expect(r.why).toMatch(/^T\[0\]\[0\] is -0\.70710[0-9], expected -0\.7071067811865475/);
  });

  it('names the usual mistakes of a T printed with six decimals too (no T5, transposed)', () => {
    const paste = (M: number[][]) => parseViewMatrix(M.map((row) => row.map(fixed).join(' ')).join('\n')) as never;
    const noT5 = judgeOutcome(view, [eye, gaze], paste(T.map((row) => [-row[0], ...row.slice(1)])));
    expect(noT5.why).toMatch(/T5 \(5\.5\) changes the sign of x/);
    const transposed = judgeOutcome(view, [eye, gaze], paste(T[0].map((_, j) => T.map((row) => row[j]))));
    expect(transposed.why).toMatch(/your T is transposed/);
  });

  it('accepts xp, yp printed with 6 decimals', () => {
    const project = specNamed('project');
    const c: Json = [eye, gaze, [1, -1, 0]];
    const want = project.expected(c as never) as number[];
    const r = judgeOutcome(project, c as never, parseProjected(`xp = ${fixed(want[0])}, yp = ${fixed(want[1])}`) as never);
    expect(r.ok, r.why).toBe(true);
  });
});
