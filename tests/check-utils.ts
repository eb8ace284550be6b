// Runs a student's source in the check sandbox program inside a vm context, in this process: the
// unit tests of the checkers use it with correct and deliberately broken solutions.
import vm from 'node:vm';
import { SANDBOX_PROGRAM, OUTPUT_LIMIT } from '../src/check/sandbox-program.ts';
import type { Caller, Outcome } from '../src/check/types.ts';

export function vmCaller(code: string, name: string, timeoutMs = 1000): Caller {
  const ctx = vm.createContext(Object.create(null));
  vm.runInContext(SANDBOX_PROGRAM, ctx);
  const loaded = JSON.parse(vm.runInContext(`__icg.load(${JSON.stringify(code)}, ${JSON.stringify(name)})`, ctx));
  if (!loaded.ok) throw new Error(`the test's solution does not load: ${loaded.message}`);
  return {
    async call(style, args) {
      try {
        const src = `__icg.call(${JSON.stringify(style)}, ${JSON.stringify(JSON.stringify(args))}, ${OUTPUT_LIMIT})`;
        return JSON.parse(vm.runInContext(src, ctx, { timeout: timeoutMs })) as Outcome;
      } catch {
        return { kind: 'timeout', ms: timeoutMs };
      }
    },
  };
}
