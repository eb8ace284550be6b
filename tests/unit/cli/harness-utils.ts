// What the harness tests share: writing a harness with a solution spliced between its markers, and
// finding whether a compiler or interpreter is on the machine and which processes this one started.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { specByName } from '../../../src/check/index.ts';
import { harnessFor, type Lang } from '../../../src/check/harness/index.ts';

/** `text` with everything between the two marker lines replaced by `solution`. */
export function splice(text: string, solution: string): string {
  const lines = text.split('\n');
  const begin = lines.findIndex((l) => l.includes('YOUR CODE BEGINS'));
  const end = lines.findIndex((l) => l.includes('YOUR CODE ENDS'));
  if (begin < 0 || end < begin) throw new Error('no markers in the harness');
  return [...lines.slice(0, begin + 1), solution.trimEnd(), ...lines.slice(end)].join('\n');
}

/** Writes function `name`'s harness in `lang` into `dir` with `solution` between the markers; its path. */
export function writeHarness(dir: string, name: string, lang: Lang, solution?: string): string {
  const h = harnessFor(specByName(name)!, lang)!;
  const path = join(dir, h.file);
  writeFileSync(path, solution === undefined ? h.text : splice(h.text, solution));
  return path;
}

/** Whether `cmd --version` runs (the tests that need it say so and skip when it does not). */
export function hasCommand(cmd: string, arg = '--version'): boolean {
  try {
    execFileSync(cmd, [arg], { stdio: 'ignore', timeout: 20_000 });
    return true;
  } catch {
    return false;
  }
}

/** The processes descended from this one (Linux: read from /proc), by pid. */
export function descendants(root = process.pid): number[] {
  const parent = new Map<number, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      // the fields after the command's closing parenthesis: state, ppid, pgrp, …
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const after = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      parent.set(Number(d), Number(after[1]));
    } catch {
      // it ended meanwhile
    }
  }
  const out: number[] = [];
  const walk = (p: number) => {
    for (const [c, pp] of parent)
      if (pp === p) {
        out.push(c);
        walk(c);
      }
  };
  walk(root);
  return out;
}

/** The processes in process group `pgid` (Linux), to tell whether a killed group is gone. */
export function groupMembers(pgid: number): number[] {
  const out: number[] = [];
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const after = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      if (Number(after[2]) === pgid && after[0] !== 'Z') out.push(Number(d));
    } catch {
      // it ended meanwhile
    }
  }
  return out;
}
