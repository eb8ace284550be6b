// What a command writes and reads. Commands print and touch files only through this, so tests can
// capture stdout and stderr and fake the file system. The helpers below turn every file problem
// (a missing file, a device, a full disk, …) into one InputError naming the file and the problem.
import { InputError } from './args.ts';

export interface Io {
  out(text: string): void;
  err(text: string): void;
  writeFile(path: string, data: Uint8Array): Promise<void>;
  /**
   * The bytes of a regular file; reads at most `maxBytes` + 1 bytes (so a caller can tell "too
   * large"). Fails with a Node-style `code`: ENOENT, EISDIR, ENOTREG (a device, pipe or socket), EFBIG, ….
   */
  readFile(path: string, maxBytes?: number): Promise<Uint8Array>;
  /** Fails (with a Node-style `code`) when `path` cannot be written; optional, for fake Io in tests. */
  checkWritable?(path: string): Promise<void>;
}

/** A file name as it may be printed on one line: control characters shown as "?", at most 200 characters. */
// eslint-disable-next-line no-control-regex -- control characters are what it replaces
export const shownName = (s: string): string => s.replace(/[\u0000-\u001f\u007f-\u009f]/g, '?').slice(0, 200);

/**
 * Text for a terminal: control characters (ESC, BEL, CR, …, C1 controls and the bidirectional
 * overrides) written as \xNN / \u{NNNN}, so a file's contents cannot drive the terminal.
 */
export function escapeControls(s: string): string {
  // eslint-disable-next-line no-control-regex -- control characters are what it escapes
  return s.replace(/[\u0000-\u001f\u007f-\u009f\u200e\u200f\u202a-\u202e\u2066-\u2069]/g, (c) => {
    const n = c.charCodeAt(0);
    return n < 0x100 ? `\\x${n.toString(16).padStart(2, '0')}` : `\\u{${n.toString(16)}}`;
  });
}

/** 4194304 → "4 MB" (a limit); with `exact`, one decimal ("4.0 MB", a size near a limit). */
const mb = (b: number, exact = false) =>
  b >= 1048576 ? `${exact ? (b / 1048576).toFixed(1) : +(b / 1048576).toFixed(1)} MB` : `${b} bytes`;

/** An error with a Node-style code, as the Io functions throw. */
function codedError(code: string, message: string, extra: Record<string, unknown> = {}): Error {
  return Object.assign(new Error(message), { code, ...extra });
}

/** The problems of a failed read or write that read the same for both, by Node error code. */
const FILE_PROBLEMS: Record<string, string> = {
  ENOTDIR: 'a part of the path is not a directory',
  EISDIR: 'is a directory',
  EACCES: 'permission denied',
  EPERM: 'permission denied',
  EROFS: 'read-only file system',
  ENOSPC: 'no space left on the device',
  EDQUOT: 'disk quota exceeded',
  ENOTREG: 'not a regular file (a device, pipe or socket): give a file',
  ELOOP: 'too many symbolic links',
  ENAMETOOLONG: 'the name is too long',
  EMFILE: 'too many open files',
  ENFILE: 'too many open files',
  EIO: 'input/output error',
  EBUSY: 'busy',
  ETXTBSY: 'busy (a running program)',
};

/** The problem of a failed read or write in words (from its Node error code). */
export function fileProblem(e: unknown, op: 'read' | 'write', maxBytes?: number): string {
  const err = e as NodeJS.ErrnoException & { size?: number };
  const code = err?.code;
  if (code === 'ENOENT') return op === 'read' ? 'no such file' : 'no such directory';
  if (code === 'EFBIG')
    return `the file is too large: ${typeof err.size === 'number' ? `${mb(err.size, true)}, ` : 'over '}the limit is ${mb(maxBytes ?? 0)}`;
  if (code && Object.hasOwn(FILE_PROBLEMS, code)) return FILE_PROBLEMS[code];
  return `cannot be ${op === 'read' ? 'read' : 'written'}${code ? ` (${code})` : ''}`;
}

/** A text file of at most `maxBytes` bytes, or an InputError "FILE: what is wrong". */
export async function readTextFile(io: Io, path: string, maxBytes: number): Promise<string> {
  let data: Uint8Array;
  try {
    data = await io.readFile(path, maxBytes);
  } catch (e) {
    throw new InputError(`${shownName(path)}: ${fileProblem(e, 'read', maxBytes)}`);
  }
  if (data.length > maxBytes)
    throw new InputError(`${shownName(path)}: ${fileProblem(codedError('EFBIG', '', { size: data.length }), 'read', maxBytes)}`);
  if (data.includes(0)) throw new InputError(`${shownName(path)}: not a text file`);
  return new TextDecoder('utf-8').decode(data);
}

/** Refuses an output path that cannot be written, before any work is done for it. */
export async function checkOutput(io: Io, path: string): Promise<void> {
  if (path === '') throw new InputError('--out: the file name is empty');
  try {
    await io.checkWritable?.(path);
  } catch (e) {
    throw new InputError(`${shownName(path)}: ${fileProblem(e, 'write')}`);
  }
}

/** Writes `data` to `path`, or an InputError "FILE: what is wrong" (a full disk, …). */
export async function writeOutput(io: Io, path: string, data: Uint8Array): Promise<void> {
  try {
    await io.writeFile(path, data);
  } catch (e) {
    throw new InputError(`${shownName(path)}: ${fileProblem(e, 'write')}`);
  }
}

/** The Io of the real process: stdout, stderr and the file system. */
export async function nodeIo(): Promise<Io> {
  const fs = await import('node:fs/promises');
  const { constants } = await import('node:fs');
  const { dirname } = await import('node:path');
  return {
    out: (t) => process.stdout.write(t.endsWith('\n') ? t : t + '\n'),
    err: (t) => process.stderr.write(t.endsWith('\n') ? t : t + '\n'),
    writeFile: (p, d) => fs.writeFile(p, d),
    async readFile(p, maxBytes = Infinity) {
      // O_NONBLOCK: opening a FIFO without a writer would otherwise wait forever; fstat then refuses it.
      const fh = await fs.open(p, constants.O_RDONLY | constants.O_NONBLOCK);
      try {
        const st = await fh.stat();
        if (st.isDirectory()) throw codedError('EISDIR', `${p}: is a directory`);
        if (!st.isFile()) throw codedError('ENOTREG', `${p}: not a regular file`);
        if (st.size > maxBytes) throw codedError('EFBIG', `${p}: too large`, { size: st.size });
        // At most maxBytes + 1 bytes, whatever the file does meanwhile (it may grow while read).
        const cap = Math.min(maxBytes + 1, Math.max(st.size, 0) + 1, 2 ** 31 - 1);
        let buf = new Uint8Array(Math.max(cap, 1));
        let n = 0;
        for (;;) {
          if (n === buf.length) {
            if (n > maxBytes) break;
            const next = new Uint8Array(Math.min(maxBytes + 1, buf.length * 2, 2 ** 31 - 1));
            if (next.length <= n) break;
            next.set(buf);
            buf = next;
          }
          const { bytesRead } = await fh.read(buf, n, buf.length - n, null);
          if (bytesRead === 0) break;
          n += bytesRead;
        }
        return buf.subarray(0, n);
      } finally {
        await fh.close();
      }
    },
    async checkWritable(p) {
      let st: import('node:fs').Stats | null = null;
      try {
        st = await fs.stat(p);
      } catch (e) {
        if ((e as NodeJS.ErrnoException).code !== 'ENOENT') throw e;
      }
      if (st) {
        if (st.isDirectory()) throw codedError('EISDIR', `${p}: is a directory`);
        await fs.access(p, constants.W_OK);
        return;
      }
      // A new file: its directory must exist and be writable.
      const dir = dirname(p);
      const ds = await fs.stat(dir);
      if (!ds.isDirectory()) throw codedError('ENOTDIR', `${dir}: not a directory`);
      await fs.access(dir, constants.W_OK);
    },
  };
}
