// `icg <command> ...`: the headless core on the command line.
import { commands } from './commands/index.ts';
import { InputError, UsageError } from './args.ts';
import { nodeIo, escapeControls, fileProblem, shownName, type Io } from './io.ts';

export { nodeIo };

export function usage(): string {
  const lines = ['usage: icg <command> [arguments]', '', 'commands:'];
  for (const c of commands) lines.push(`  ${c.usage}`);
  lines.push('', 'Every command takes --json for machine-readable output.');
  return lines.join('\n');
}

/** Runs one command line; returns the exit code (0 ok, 1 bad input, 2 usage mistake, or the command's own: icg check's 3). */
export async function main(argv: string[], io?: Io): Promise<number> {
  const sink = io ?? (await nodeIo());
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h' || name === 'help') {
    (name ? sink.out : sink.err)(usage());
    return name ? 0 : 2;
  }
  const cmd = commands.find((c) => c.name === name);
  if (!cmd) {
    sink.err(`icg: unknown command "${escapeControls(name)}"\n${usage()}`);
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
    const code = await cmd.run(rest, buffered);
    for (const t of outBuf) sink.out(t);
    return typeof code === 'number' ? code : 0;
  } catch (e) {
    return reportFailure(e, cmd.usage, sink);
  }
}

/** Says why a command failed, on stderr; the exit code (2 a usage mistake, 1 bad input or anything else). */
function reportFailure(e: unknown, cmdUsage: string, sink: Io): number {
  // Messages may quote a file's contents or an argument: control characters are shown escaped.
  if (e instanceof UsageError) {
    sink.err(`icg: ${escapeControls(e.message)}\nusage: icg ${cmdUsage}`);
    return 2;
  }
  if (e instanceof InputError) {
    sink.err(`icg: ${escapeControls(e.message)}`);
    return 1;
  }
  // A file error that a command did not turn into words itself (the helpers of io.ts do).
  const err = e as NodeJS.ErrnoException;
  if (typeof err?.code === 'string' && /^E[A-Z]+$/.test(err.code)) {
    sink.err(
      `icg: ${escapeControls(`${err.path ? `${shownName(err.path)}: ` : ''}${fileProblem(err, err.syscall === 'open' || err.syscall === 'read' ? 'read' : 'write')}`)}`,
    );
    return 1;
  }
  sink.err(`icg: internal error: ${escapeControls(e instanceof Error ? e.message : String(e))}`);
  return 1;
}
