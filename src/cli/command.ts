// What every icg command is. The commands import this (never commands/index.ts, which lists them),
// so the list and the commands form no import circle.
import type { Io } from './io.ts';

export interface Command {
  name: string;
  /** One line: name and arguments. */
  usage: string;
  /** May return the exit code of a run that went through (icg check: 3 when a case failed); else 0. */
  run(args: string[], io: Io): void | number | Promise<void | number>;
}
