// icg check NAME --code FILE…: a whole class at once (a row or a JSON line per file, in the files'
// order, and one exit code), and what a single check prints of its distinct failures and of the setPixel cap.
import { describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { LINE_RIGHT } from '../../check-utils.ts';

const tmp = tempFolder('icg-check-class-');
const LEFT_THROWS = `function line(x1, y1, x2, y2, setPixel) {
  if (x2 < x1) throw new Error('left-going lines are not done yet');
  for (let x = x1; x <= x2; x++) setPixel(x, y1 + Math.round(((y2 - y1) * (x - x1)) / Math.max(1, x2 - x1)));
}
`;
const a = tmp.file('a.js', LINE_RIGHT);
const b = tmp.file('b.js', LEFT_THROWS);
const c = tmp.file('c.js', LINE_RIGHT.replace('function line', 'function lines'));
const d = tmp.file('d.js', `${LINE_RIGHT}\nconsole.log('hello from d');\n`);
const rows = (out: string) => out.trimEnd().split('\n');

describe('icg check --code FILE…: a whole class', () => {
  it('prints a row per file in their order and a summary; exit 0 when every file passes', async () => {
    const r = await runCli(['check', 'line', '--code', a, d, '--cases', '40']);
    expect(rows(r.out)).toEqual([`${a}: 40 of 40 cases passed`, `${d}: 40 of 40 cases passed`, '2 files: 2 passed every case, 0 failed']);
    expect(r.err).toContain(`console: the first lines ${d} printed\n  hello from d`);
    expect(r.code).toBe(0);
  });

  it('exits 3 when one file fails, its row naming the first failing case; a file that does not load is a row too', async () => {
    const r = await runCli(['check', 'line', '--code', a, b, c, '--cases', '60']);
    const [ra, rb, rc, sum] = rows(r.out);
    expect(ra).toBe(`${a}: 60 of 60 cases passed`);
    expect(rb).toMatch(new RegExp(`^${b.replace(/[.\\/]/g, '\\$&')}: \\d+ of 60 cases passed; first failing case: line\\(`));
    expect(rc).toBe(`${c}: the code defines no function named line (not checked)`);
    expect(sum).toBe('3 files: 1 passed every case, 1 failed, 1 could not be checked');
    expect(r.code).toBe(3);
    expect((await runCli(['check', 'line', '--code', a, b, '--cases', '60'])).code).toBe(3);
  });

  it('--json prints one object per line, the single check’s object with "file" first', async () => {
    const r = await runCli(['check', 'line', '--code', a, b, c, '--cases', '60', '--json']);
    const lines = rows(r.out).map((l) => JSON.parse(l));
    expect(lines).toHaveLength(3);
    expect(Object.keys(lines[0])[0]).toBe('file');
    expect(lines[0]).toEqual({ file: a, function: 'line', cases: 60, passed: 60, failed: 0, note: null, firstFailure: null, failures: [] });
    expect(lines[1]).toMatchObject({ file: b, function: 'line', cases: 60 });
    expect(lines[1].failures.length).toBeGreaterThan(0);
    expect(lines[2]).toEqual({ file: c, error: `${c}: the code defines no function named line` });
    expect(r.code).toBe(3);
  });
});

describe('icg check: distinct failures and the setPixel cap', () => {
  it('--json lists each distinct failure under "failures", firstFailure the first of them', async () => {
    const r = await runCli(['check', 'line', '--code', b, '--json']);
    const v = JSON.parse(r.out);
    expect(v.failures).toHaveLength(2);
    expect(v.firstFailure).toEqual({ input: v.failures[0].input, expected: v.failures[0].expected, got: v.failures[0].got });
    const thrown = v.failures.find((f: { problem?: string }) => f.problem === 'error');
    expect(thrown.got).toEqual({ error: 'Error: left-going lines are not done yet (line 2)' });
    expect(Math.abs(thrown.input[0]) + Math.abs(thrown.input[2])).toBe(1); // shrunk: line(0, 0, -1, 0) or the like
    const plain = await runCli(['check', 'line', '--code', b]);
    expect(plain.out).toMatch(/\nanother failure \(shrunk\): line\(.*\): threw Error: left-going lines are not done yet \(line 2\)\n/);
  });

  it('a line() that never stops calling setPixel ends the check at its first case, saying so', async () => {
    const f = tmp.file('cap.js', 'function line(x1, y1, x2, y2, setPixel) { for (;;) setPixel(x1, y1); }\n');
    const r = await runCli(['check', 'line', '--code', f, '--json']);
    expect(JSON.parse(r.out)).toMatchObject({
      cases: 1,
      failed: 1,
      stopped: 'output',
      firstFailure: { input: [10, 10, 200, 100], got: { error: 'setPixel called more than 10000 times' } },
    });
    expect(r.code).toBe(3);
    const plain = await runCli(['check', 'line', '--code', f]);
    expect(plain.out).toContain('stopped: the case called setPixel past its cap, so the check ended there');
  });
});
