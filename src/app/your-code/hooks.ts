// The hooks of a lab's functions for the "Your code" panel, paired with their checks.
import { specByName } from '../../check/index.ts';
import type { FunctionName } from '../../check/types.ts';
import type { CodeHooks } from './types.ts';

export type Hook = Omit<CodeHooks, 'spec'>;

/** The hooks of the functions whose checks exist (a missing spec leaves its function out). */
export function withSpecs(list: [FunctionName, Hook][]): CodeHooks[] {
  return list.flatMap(([name, hook]) => {
    const spec = specByName(name);
    return spec ? [{ spec, ...hook }] : [];
  });
}
