// `icg <command> ...`: the headless core on the command line.
import { commands } from './commands/index.ts';
import { InputError, UsageError } from './args.ts';
import type { Io } from './io.ts';

export function usage(): string {
  const lines = ['usage: icg <command> [arguments]', '', 'commands:'];
  for (const c of commands) lines.push(`  ${c.usage}`);
  lines.push('', 'Every command takes --json for machine-readable output.');
  return lines.join('\n');
}

export async function nodeIo(): Promise<Io> {
  const fs = await import('node:fs/promises');
  return {
    out: (t) => process.stdout.write(t.endsWith('\n') ? t : t + '\n'),
    err: (t) => process.stderr.write(t.endsWith('\n') ? t : t + '\n'),
    writeFile: (p, d) => fs.writeFile(p, d),
    readFile: async (p) => new Uint8Array(await fs.readFile(p)),
  };
}

/** Runs one command line; returns the exit code (0 ok, 1 bad input, 2 usage mistake). */
export async function main(argv: string[], io?: Io): Promise<number> {
  const sink = io ?? (await nodeIo());
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h' || name === 'help') {
    (name ? sink.out : sink.err)(usage());
    return name ? 0 : 2;
  }
  const cmd = commands.find((c) => c.name === name);
  if (!cmd) {
    sink.err(`icg: unknown command "${name}"\n${usage()}`);
    return 2;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    sink.out(`usage: icg ${cmd.usage}`);
    return 0;
  }
  // Buffer stdout so that a failing command prints nothing there.
  const outBuf: string[] = [];
  const buffered: Io = { ...sink, out: (t) => outBuf.push(t) };
  try {
    await cmd.run(rest, buffered);
    for (const t of outBuf) sink.out(t);
    return 0;
  } catch (e) {
    if (e instanceof UsageError) {
      sink.err(`icg: ${e.message}\nusage: icg ${cmd.usage}`);
      return 2;
    }
    if (e instanceof InputError) {
      sink.err(`icg: ${e.message}`);
      return 1;
    }
    const code = (e as NodeJS.ErrnoException)?.code;
    if (code === 'ENOENT' || code === 'EACCES' || code === 'EISDIR') {
      sink.err(`icg: ${(e as Error).message}`);
      return 1;
    }
    sink.err(`icg: internal error: ${e instanceof Error ? e.message : String(e)}`);
    return 1;
  }
}
