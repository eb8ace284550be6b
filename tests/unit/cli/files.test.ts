// The CLI's files through the real Io (nodeIo): special files, size
// limits, control characters from a file's contents, the output checked before any work, and
// file errors in words.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, openSync, closeSync, constants } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { main, nodeIo } from '../../../src/cli/main.ts';
import type { Io } from '../../../src/cli/io.ts';
import { CUBE_OBJ } from '../../../src/geometry/bodies.ts';
import { tempFolder } from '../../test-utils.ts';

/** Runs icg with the real file system; stdout and stderr captured; `writes` lists writeFile calls when `fakeWrite`. */
async function runNode(argv: string[], fakeWrite = false) {
  let out = '',
    err = '';
  const writes: string[] = [];
  const real = await nodeIo();
  const io: Io = {
    ...real,
    out: (t) => void (out += t.endsWith('\n') ? t : t + '\n'),
    err: (t) => void (err += t.endsWith('\n') ? t : t + '\n'),
    ...(fakeWrite ? { writeFile: async (p: string) => void writes.push(p) } : {}),
  };
  const code = await main(argv, io);
  return { code, out, err, writes };
}

const { dir, file, path } = tempFolder('icg-files-');
let fifo = '';
beforeAll(() => {
  mkdirSync(path('sub'));
  file('nul.txt', '0 0 0\n1 1 1\0\n2 0 0\n');
  file('big.txt', '0 0 0\n'.repeat(700_000)); // 4.2 MB, over the point-list limit
  file('esc.obj', 'v 0 0 0\nv 1 0 0\n\x1b]0;pwned\x07 0\n');
  file('esc.txt', '0 0 0\n1 \x1b[31mred 0\n');
  file('cube.obj', CUBE_OBJ);
  fifo = path('fifo');
  execFileSync('mkfifo', [fifo]);
});
afterAll(() => {
  // Unblocks a reader still waiting on the FIFO (only a reader that opens it before checking its type waits there).
  try {
    closeSync(openSync(fifo, constants.O_WRONLY | constants.O_NONBLOCK));
  } catch {
    /* no reader */
  }
});

describe('only regular files are read, and at most the limit', () => {
  it('body /dev/null (a device) is refused as not a regular file', async () => {
    const r = await runNode(['body', '/dev/null']);
    expect([r.code, r.out, r.err]).toEqual([1, '', 'icg: /dev/null: not a regular file (a device, pipe or socket): give a file\n']);
  });
  it('body and bezier --file of /dev/zero are refused at once', async () => {
    for (const argv of [
      ['body', '/dev/zero'],
      ['bezier', '--file', '/dev/zero'],
      ['project', '/dev/zero', '--eye', '1,1,3', '--gaze', '0,0,0'],
    ]) {
      const r = await runNode(argv);
      expect([r.code, r.out, r.err]).toEqual([1, '', 'icg: /dev/zero: not a regular file (a device, pipe or socket): give a file\n']);
    }
  }, 5000);
  it('a FIFO without a writer is refused instead of waiting', async () => {
    const r = await runNode(['bezier', '--file', fifo]);
    expect([r.code, r.err]).toEqual([1, `icg: ${fifo}: not a regular file (a device, pipe or socket): give a file\n`]);
  }, 5000);
  it('bezier --file: a NUL byte is "not a text file", a file over 4 MB is too large', async () => {
    const n = await runNode(['bezier', '--file', path('nul.txt')]);
    expect([n.code, n.err]).toEqual([1, `icg: ${path('nul.txt')}: not a text file\n`]);
    const b = await runNode(['bezier', '--file', path('big.txt')]);
    expect([b.code, b.err]).toEqual([1, `icg: ${path('big.txt')}: the file is too large: 4.0 MB, the limit is 4 MB\n`]);
  });
  it('the bounded read returns at most maxBytes + 1 bytes of a regular file', async () => {
    const io = await nodeIo();
    await expect(io.readFile(path('big.txt'), 1000)).rejects.toMatchObject({ code: 'EFBIG', size: 4_200_000 });
    expect((await io.readFile(path('cube.obj'), 1e6)).length).toBe(CUBE_OBJ.length);
  });
});

describe('file errors in words, the same for every command', () => {
  it('bezier --file of a directory or a missing file says so like body does', async () => {
    const d = await runNode(['bezier', '--file', path('sub')]);
    expect([d.code, d.err]).toEqual([1, `icg: ${path('sub')}: is a directory\n`]);
    const b = await runNode(['body', path('sub')]);
    expect(b.err).toBe(`icg: ${path('sub')}: is a directory\n`);
    const m = await runNode(['bezier', '--file', path('nope.txt')]);
    expect([m.code, m.err]).toEqual([1, `icg: ${path('nope.txt')}: no such file\n`]);
    const t = await runNode(['bezier', '--file', join(dir, 'cube.obj', 'x')]);
    expect(t.err).toBe(`icg: ${join(dir, 'cube.obj', 'x')}: a part of the path is not a directory\n`);
  });
  it('--out /dev/full: "no space left on the device", not an internal error', async () => {
    const r = await runNode(['line', '0', '0', '3', '1', '--out', '/dev/full']);
    expect([r.code, r.out, r.err]).toEqual([1, '', 'icg: /dev/full: no space left on the device\n']);
  });
  it('--out naming a directory: "is a directory"', async () => {
    const r = await runNode(['line', '0', '0', '3', '1', '--out', path('sub')]);
    expect([r.code, r.err]).toEqual([1, `icg: ${path('sub')}: is a directory\n`]);
  });
});

describe('the output is checked before any work', () => {
  const bad = '/nonexistent-dir/x.png';
  it.each([
    ['line', ['line', '0', '0', '3', '1', '--size', '8x8']],
    ['polygon', ['polygon', '--points', '0,0 0,3 3,3']],
    ['render', ['render', 'cube', '--size', '8x8']],
    ['fractal', ['fractal', 'julia', '--size', '8x8']],
  ])('%s --out into a missing directory exits 1 before rendering or writing', async (_n, argv) => {
    const r = await runNode([...argv, '--out', bad], true);
    expect([r.code, r.out, r.err]).toEqual([1, '', `icg: ${bad}: no such directory\n`]);
    expect(r.writes).toEqual([]);
  });
  it('a path through a file is refused the same way', async () => {
    const p = join(dir, 'cube.obj', 'x.png');
    const r = await runNode(['line', '0', '0', '3', '1', '--out', p], true);
    expect([r.code, r.err, r.writes]).toEqual([1, `icg: ${p}: a part of the path is not a directory\n`, []]);
  });
});

describe('control characters from a file are shown escaped', () => {
  it('body: the unknown statement of an OBJ line carries no raw ESC or BEL', async () => {
    const r = await runNode(['body', path('esc.obj')]);
    expect(r.code).toBe(1);
    // eslint-disable-next-line no-control-regex -- the test looks for raw control characters
    expect(r.err).not.toMatch(/[\u0000-\u0009\u000b-\u001f\u007f]/);
    expect(r.err).toContain('\\x1b]0;pwned\\x07');
  });
  it('bezier --file: ESC [ 31 m is shown as \\x1b[31m', async () => {
    const r = await runNode(['bezier', '--file', path('esc.txt')]);
    expect(r.code).toBe(1);
    // eslint-disable-next-line no-control-regex -- the test looks for raw control characters
    expect(r.err).not.toMatch(/[\u0000-\u0009\u000b-\u001f\u007f]/);
    expect(r.err).toContain('\\x1b[31m');
  });
});
