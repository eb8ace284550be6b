// The harness of each language, by its --lang name. A language is added by writing its generator
// (see ./common.ts: HarnessGenerator, built from ./protocol.ts's PROTOCOL table) and listing it here.
import type { CheckSpec } from '../types.ts';
import { LANGS, PROTOCOL, type HarnessGenerator, type Lang } from './common.ts';
import { python } from './python.ts';
import { js } from './js.ts';
import { cpp } from './cpp.ts';
import { java } from './java.ts';

export const HARNESSES: Partial<Record<Lang, HarnessGenerator>> = { python, js, cpp, java };

/** The program of spec's function in `lang`, its file name and its build and run commands; null when that language has no harness yet. */
export function harnessFor(spec: CheckSpec, lang: Lang): { file: string; build: string | null; run: string; text: string } | null {
  const g = HARNESSES[lang];
  if (!g) return null;
  return { file: g.file(spec.name), build: g.build(spec.name), run: g.run(spec.name), text: g.generate(spec, PROTOCOL[spec.name]) };
}

export { LANGS, type Lang, type HarnessGenerator };
