// Runs a student's source in the check sandbox program inside a vm context, in this process: the
// unit tests of the checkers use it with correct and deliberately broken solutions. Below it, the
// fixtures the check tests, the CLI's tests of `icg check` and the e2e tests of "Your code" share.
import vm from 'node:vm';
import { expect } from 'vitest';
import { SANDBOX_PROGRAM, OUTPUT_LIMIT } from '../src/check/sandbox-program.ts';
import { judgeOutcome, runCheck } from '../src/check/runner.ts';
import { specByName } from '../src/check/index.ts';
import type { Caller, CheckSpec, Outcome, Verdict } from '../src/check/types.ts';

export function vmCaller(code: string, name: string, timeoutMs = 1000): Caller {
  const ctx = vm.createContext(Object.create(null));
  vm.runInContext(SANDBOX_PROGRAM, ctx);
  const loaded = JSON.parse(vm.runInContext(`__icg.load(${JSON.stringify(code)}, ${JSON.stringify(name)})`, ctx));
  if (!loaded.ok) throw new Error(`the test's solution does not load: ${loaded.message}`);
  return {
    async call(style, args, _signal, limit = OUTPUT_LIMIT) {
      try {
        const src = `__icg.call(${JSON.stringify(style)}, ${JSON.stringify(JSON.stringify(args))}, ${limit})`;
        return JSON.parse(vm.runInContext(src, ctx, { timeout: timeoutMs })) as Outcome;
      } catch {
        return { kind: 'timeout', ms: timeoutMs };
      }
    },
  };
}

/** The check of the function `name` (the test stops at once when there is none). */
export function specNamed(name: string): CheckSpec {
  const s = specByName(name);
  if (!s) throw new Error(`no check ${name}`);
  return s;
}

/** The check of `name` run on `code` (loaded in the vm sandbox) for `cases` cases. */
export const checkCode = (name: string, code: string, cases = 300): Promise<Verdict> =>
  runCheck(specNamed(name), vmCaller(code, name), { cases });

/** Every starter loads in the sandbox and fails its check on one of its examples at least. */
export async function expectStartersFail(specs: readonly CheckSpec[]): Promise<void> {
  for (const s of specs) {
    const caller = vmCaller(s.starter, s.name);
    const results = await Promise.all(s.examples.map(async (c) => judgeOutcome(s, c, await caller.call(s.style, s.args ? s.args(c) : c))));
    expect(
      results.some((r) => !r.ok),
      s.name,
    ).toBe(true);
  }
}

/** Lab 2's line, right: integer D, every octant by swapping roles; ties go left, as ours. */
export const LINE_RIGHT = `function line(x1, y1, x2, y2, setPixel) {
  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  let x = x1, y = y1;
  if (dx >= dy) {
    let e = 2 * dy - dx; const tie = sx > 0 ? -1 : 0;
    for (let i = 0; i <= dx; i++) { setPixel(x, y); if (e > tie) { y += sy; e -= 2 * dx; } e += 2 * dy; x += sx; }
  } else {
    let e = 2 * dx - dy; const tie = sx < 0 ? -1 : 0;
    for (let i = 0; i <= dy; i++) { setPixel(x, y); if (e > tie) { x += sx; e -= 2 * dy; } e += 2 * dx; y += sy; }
  }
}
`;

/** The assignment's 2.6.1 as written (float D, a step only when D > 0), every octant: ties the other way. */
export const LINE_261 = `function line(x1, y1, x2, y2, setPixel) {
  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1);
  const sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  const steep = dy > dx, major = steep ? dy : dx, minor = steep ? dx : dy;
  let x = x1, y = y1, D = major ? minor / major - 0.5 : -0.5;
  for (let i = 0; i <= major; i++) {
    setPixel(x, y);
    if (D > 0) { if (steep) x += sx; else y += sy; D -= 1; }
    if (steep) y += sy; else x += sx;
    D += major ? minor / major : 0;
  }
}
`;

/** Lab 8's procedure of 8.3, right. */
export const ESCAPE_RIGHT = `function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  let k = -1, x = z0Re, y = z0Im, r;
  do {
    k = k + 1;
    const t = x * x - y * y + cRe;
    y = 2 * x * y + cIm;
    x = t;
    r = Math.sqrt(x * x + y * y);
  } while (r < eps && k < m);
  return k;
}
`;

/** The same counted from 1: a while loop that tests before it iterates (one more than ours). */
export const ESCAPE_FROM_1 = `function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  let k = 0, x = z0Re, y = z0Im;
  while (Math.sqrt(x * x + y * y) < eps && k < m) {
    const t = x * x - y * y + cRe;
    y = 2 * x * y + cIm;
    x = t;
    k++;
  }
  return k;
}
`;
