// "export" is optional in the student's file: one set of rules (src/check/strip-exports.ts), used by
// the page's worker script and written into the sandbox program's strip() (the CLI's and the tests').
import { describe, it, expect } from 'vitest';
import { stripExports, exportRulesSource } from '../../../src/check/strip-exports.ts';
import { SANDBOX_PROGRAM } from '../../../src/check/sandbox-program.ts';
import { stripExports as pageStrip } from '../../../src/app/your-code/sandbox-source.ts';
import { vmCaller } from '../../check-utils.ts';

describe('stripExports', () => {
  it('takes export away from export function, export const, export default function and export { a, b }', () => {
    expect(stripExports('export function line(x1, y1) {}')).toBe('function line(x1, y1) {}');
    expect(stripExports('export async function f() {}')).toBe('async function f() {}');
    expect(stripExports('export const a = 1;\nexport let b = 2;\nexport var c = 3;')).toBe('const a = 1;\nlet b = 2;\nvar c = 3;');
    expect(stripExports('export default function f() {}')).toBe('function f() {}');
    expect(stripExports('export default class C {}')).toBe('class C {}');
    expect(stripExports('export { a, b };')).toBe('');
    expect(stripExports('  export { a, b }')).toBe('');
  });

  it('keeps the indentation and every line where it was', () => {
    const src = 'export default function f() {}\n  export const a = 1;\nexport { a };\n';
    const out = stripExports(src);
    expect(out).toBe('function f() {}\n  const a = 1;\n\n');
    expect(out.split('\n')).toHaveLength(src.split('\n').length);
  });

  it('leaves a string that contains "export " alone, and export not at a line’s start', () => {
    const src = 'const s = "export const x = 1";\nconst t = \'export { a, b }\';\nconst u = `export default function g`;';
    expect(stripExports(src)).toBe(src);
    expect(stripExports('const exported = 1; // export const')).toBe('const exported = 1; // export const');
  });

  it('is the function the page’s worker script uses', () => {
    expect(pageStrip).toBe(stripExports);
  });
});

describe('the sandbox program strips with the same rules', () => {
  it('holds the rules’ source in its strip()', () => {
    expect(exportRulesSource()).toContain('.replace(/^');
    expect(SANDBOX_PROGRAM).toContain(`return code${exportRulesSource()};`);
  });

  it('loads code with every kind of export and keeps a string that contains "export "', async () => {
    const code = [
      'export const a = 2;',
      "export const s = 'export const x = 1';",
      'export function twice(x) { return a * x; }',
      'export default function f(x) { return [twice(x), s, helper()]; }',
      'function helper() { return "export { a, b }"; }',
      'export { a, s };',
    ].join('\n');
    const caller = vmCaller(code, 'f');
    expect(await caller.call('value', [5])).toEqual({ kind: 'value', value: [10, 'export const x = 1', 'export { a, b }'] });
  });

  it('numbers the lines as the student wrote them after stripping', async () => {
    const code = 'export { f };\nexport const k = 1;\nexport function f() {\n  throw new Error("here");\n}';
    expect(await vmCaller(code, 'f').call('value', [])).toEqual({ kind: 'error', message: 'Error: here', line: 4 });
  });
});
