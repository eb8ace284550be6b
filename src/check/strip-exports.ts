// "export" is optional in the student's file: the one set of rules that takes it away, keeping
// every line where it was (so error line numbers stay the student's). The sandbox program
// (sandbox-program.ts) writes these same rules into its strip(); the page's worker script
// (src/app/your-code/sandbox-source.ts) calls stripExports() below.

/** One rule: a regular expression (anchored at a line's start, flags gm) and what replaces it. */
export interface ExportRule {
  readonly re: RegExp;
  readonly by: string;
}

const EXPORT_RULES: readonly ExportRule[] = [
  // export default function f / export default async function f / export default class C
  { re: /^([ \t]*)export[ \t]+default[ \t]+(?=(async[ \t]+)?function|class)/gm, by: '$1' },
  // export function f / export const a / let / var / class
  { re: /^([ \t]*)export[ \t]+(?=(async[ \t]+)?function|const|let|var|class)/gm, by: '$1' },
  // export { a, b } on a line of its own
  { re: /^[ \t]*export[ \t]*\{[^}\n]*\}[ \t]*;?/gm, by: '' },
];

export function stripExports(code: string): string {
  return EXPORT_RULES.reduce((text, r) => text.replace(r.re, r.by), code);
}

/** The rules as JavaScript source: `.replace(/…/gm, '$1')…`, appended to an expression. */
export function exportRulesSource(): string {
  return EXPORT_RULES.map((r) => `.replace(${String(r.re)}, ${JSON.stringify(r.by)})`).join('');
}
