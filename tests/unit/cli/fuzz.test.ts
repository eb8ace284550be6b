// Every icg command fed random and mutated arguments: exit 0, 1 or 2, never an internal error or a
// stack trace; on exit 1 exactly one line "icg: ..." on stderr and nothing on stdout; with --json and
// exit 0 the output parses (toJson refuses NaN and Infinity, so they cannot slip through as null).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { commands } from '../../../src/cli/commands/index.ts';
import { runCli } from '../../test-utils.ts';

const values = [
  '0',
  '1',
  '-1',
  '2.5',
  '1e3',
  '-0',
  '1e308',
  '1e-320',
  'abc',
  '',
  ' ',
  'NaN',
  'Infinity',
  '1,2',
  '1,2,3',
  '0,0,0',
  '-1,1',
  '1,1',
  '3,3,3',
  '10x10',
  '0x0',
  '99999x99999',
  '2x3',
  'cube',
  'torus',
  'mandelbrot',
  'julia',
  'wire',
  'flat',
  'gouraud',
  'phong',
  'bernstein',
  'casteljau',
  'weights',
  '"1,2 3,4"',
  '1,2 3,4 5,6',
  '0,0 10,0 10,10',
  '0,0,0 1,1,1',
  '/nonexistent/file.obj',
  '--',
  '-',
];

describe.each(commands.map((c) => [c.name, c] as const))('icg %s never crashes', (name, cmd) => {
  const flags = [...new Set(cmd.usage.match(/--[a-z][a-z-]*/g) ?? [])].filter((f) => f !== '--out');
  const token = fc.oneof(fc.constantFrom(...values), fc.constantFrom(...flags, '--json', '--bogus'), fc.string({ maxLength: 8 }));
  it('on random argument lists', async () => {
    await fc.assert(
      fc.asyncProperty(fc.array(token, { maxLength: 14 }), async (args) => {
        const r = await runCli([name, ...args]);
        expect([0, 1, 2]).toContain(r.code);
        expect(r.err).not.toMatch(/internal error/);
        expect(r.err).not.toMatch(/\n\s+at /);
        if (r.code === 1) {
          expect(r.out).toBe('');
          expect(r.err.trim().split('\n')).toHaveLength(1);
          expect(r.err).toMatch(/^icg: /);
        }
        if (r.code === 0 && args.includes('--json')) expect(() => JSON.parse(r.out)).not.toThrow();
      }),
      { numRuns: 60 },
    );
  }, 120_000);
});
