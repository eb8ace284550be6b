// A flag's value that is one of the command's own options is a usage error.
import { describe, it, expect } from 'vitest';
import { parseArgs, UsageError } from '../../../src/cli/args.ts';
import { runCli } from '../../test-utils.ts';

describe('a value that is an option', () => {
  it('polygon --out --json exits 2 and writes nothing', async () => {
    const r = await runCli(['polygon', '--points', '0,0 0,3 3,3', '--out', '--json']);
    expect([r.code, r.out, r.files.size]).toEqual([2, '', 0]);
    expect(r.err).toMatch(/^icg: --out needs a value, not the option --json\n/);
  });
  it('parseArgs refuses valued and boolean options as values, with or without =', () => {
    expect(() => parseArgs(['--out', '--size'], ['out', 'size'])).toThrow(UsageError);
    expect(() => parseArgs(['--out', '--size=3x3'], ['out', 'size'])).toThrow(UsageError);
    expect(() => parseArgs(['--test', '--json'], ['test'])).toThrow(/--test needs a value, not the option --json/);
  });
  it('other values that start with a dash are still values', () => {
    expect(parseArgs(['--test', '-1,2'], ['test']).flags.get('test')).toBe('-1,2');
    expect(parseArgs(['--out', '--x.png'], ['out']).flags.get('out')).toBe('--x.png');
    expect(parseArgs(['--eye=--json'], ['eye']).flags.get('eye')).toBe('--json'); // explicit with =
  });
});
