// What every language's harness generator shares: the registry's shape, file names, and the
// starter's comment (what the function receives and returns, which formulas), reused in each language.
import type { CheckSpec, FunctionName } from '../types.ts';
import { PROTOCOL, type FunctionProtocol } from './protocol.ts';

export type Lang = 'cpp' | 'python' | 'java' | 'js';
export const LANGS: readonly Lang[] = ['cpp', 'python', 'java', 'js'];

/** The marker lines around the student's part (a teacher's script splices a submission between them). */
export const BEGINS = 'YOUR CODE BEGINS';
export const ENDS = 'YOUR CODE ENDS';

/** One language's harness: the file it is written to, how it is built and run, and the program itself. */
export interface HarnessGenerator {
  lang: Lang;
  /** The file name the program needs ('line.py', 'Line.java'). */
  file(name: FunctionName): string;
  /** The build command (C++, Java) or null. */
  build(name: FunctionName): string | null;
  run(name: FunctionName): string;
  /** The whole program for spec's function: the build:/run: comment lines first, the student's part between the markers. */
  generate(spec: CheckSpec, proto: FunctionProtocol): string;
}

/** The name with a capital first letter: Java's class ('InsidePolygon'). */
export const className = (name: string): string => name[0].toUpperCase() + name.slice(1);

/** The comment lines of the JavaScript starter (its text after `// `), above its function. */
export function starterComment(spec: CheckSpec): string[] {
  const out: string[] = [];
  for (const l of spec.starter.split('\n')) {
    if (!l.startsWith('//')) break;
    out.push(l.replace(/^\/\/ ?/, ''));
  }
  return out;
}

/** The first comment lines of every harness: build (when there is one) and run. */
export function headLines(g: HarnessGenerator, name: FunctionName): string[] {
  const build = g.build(name);
  return [...(build ? [`build: ${build}`] : []), `run: ${g.run(name)}`];
}

export { PROTOCOL };
