// icg harness NAME --lang cpp|python|java|js [--out DIR]: a whole program for function NAME in that
// language, the student's function between the markers, speaking the line protocol of
// `icg check NAME --exec "CMD"` (src/check/harness). Printed, or written into DIR under the name
// it needs (its path printed). Exit 1 when DIR cannot be written, 2 for usage mistakes.
import { SPECS, specByName } from '../../check/index.ts';
import { harnessFor, LANGS, type Lang } from '../../check/harness/index.ts';
import { parseArgs, UsageError, InputError } from '../args.ts';
import { escapeControls, writeOutput } from '../io.ts';
import type { Command } from '../command.ts';

const names = () => SPECS.map((s) => s.name).join(', ');

export const harnessCommand: Command = {
  name: 'harness',
  usage: `harness NAME --lang ${LANGS.join('|')} [--out DIR]   a program around your function for icg check NAME --exec (build: and run: in its first lines)`,
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['lang', 'out'], []);
    if (positionals.length === 0) throw new UsageError(`give the function: one of ${names()}`);
    if (positionals.length > 1)
      throw new UsageError(`one function at a time, not "${escapeControls(positionals.slice(1).join(' ').slice(0, 60))}"`);
    const spec = specByName(positionals[0]);
    if (!spec) throw new UsageError(`no function named "${escapeControls(positionals[0].slice(0, 40))}": the functions are ${names()}`);
    const lang = flags.get('lang');
    if (typeof lang !== 'string') throw new UsageError(`--lang is missing: one of ${LANGS.join(', ')}`);
    if (!(LANGS as readonly string[]).includes(lang))
      throw new UsageError(`--lang must be one of ${LANGS.join(', ')}, not "${escapeControls(lang.slice(0, 40))}"`);
    const h = harnessFor(spec, lang as Lang);
    if (!h)
      throw new InputError(
        `there is no ${lang} harness yet; the languages with one: ${LANGS.filter((l) => harnessFor(spec, l)).join(', ')}`,
      );
    const out = flags.get('out');
    if (out === undefined) {
      io.out(h.text);
      return 0;
    }
    if (out === true || out === '') throw new UsageError('--out: the folder name is empty');
    const path = `${out.replace(/\/+$/, '') || '/'}/${h.file}`.replace(/^\/\//, '/');
    await writeOutput(io, path, new TextEncoder().encode(h.text));
    io.out(path);
    return 0;
  },
};
