// icg check shows what the student's code printed with console.log: its first lines, on stderr
// after the verdict (the page shows the same lines in its Console block).
import { describe, expect, it } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';
import { LINE_RIGHT } from '../../check-utils.ts';

const tmp = tempFolder('icg-check-console-');

describe('icg check and console.log', () => {
  it('prints the first lines the code printed on stderr, the top level’s first, then how many more', async () => {
    const code = `console.log('loaded', [1, 2]);\n${LINE_RIGHT.replace('{\n', "{\n  console.log('from', x1, y1, { to: [x2, y2] });\n")}`;
    const r = await runCli(['check', 'line', '--code', tmp.file('printing.js', code), '--cases', '30']);
    expect(r.code).toBe(0);
    expect(r.out).toContain('30 of 30 cases passed');
    const lines = r.err.trimEnd().split('\n');
    expect(lines[0]).toBe('console: the first lines your code printed');
    expect(lines[1]).toBe('  loaded [1,2]');
    expect(lines[2]).toMatch(/^ {2}from -?\d+ -?\d+ \{"to":\[-?\d+,-?\d+\]\}$/);
    expect(lines).toHaveLength(22);
    expect(lines[21]).toBe('  … and 11 more lines');
  });

  it('prints nothing on stderr for code that prints nothing', async () => {
    const r = await runCli(['check', 'line', '--code', tmp.file('quiet.js', LINE_RIGHT), '--cases', '5']);
    expect(r.err).toBe('');
  });
});
