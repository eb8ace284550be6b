// icg check --exec with programs that misbehave: a crash (a signal, an exit), a loop, garbage on
// stdout, a program that never says ready, the setPixel cap. Each gets a clear verdict, the program
// is started again for the next case, and no process is left behind. The programs are the
// JavaScript harness (node is always there) with a line() that misbehaves on some cases.
import { describe, expect, it } from 'vitest';
import { mkdirSync, readFileSync } from 'node:fs';
import { runCli, tempFolder } from '../../test-utils.ts';
import { decodeAnswer, encodeCase } from '../../../src/check/harness/protocol.ts';
import { deathWords, startExec } from '../../../src/cli/exec-caller.ts';
import { descendants, groupMembers, writeHarness } from './harness-utils.ts';

const tmp = tempFolder('icg-exec-');
let n = 0;
/** A line() program: `before` runs first in line(), then the right Bresenham. */
function lineProgram(before: string): string {
  const dir = tmp.path(`p${++n}`);
  mkdirSync(dir);
  return writeHarness(
    dir,
    'line',
    'js',
    `function line(x1, y1, x2, y2, setPixel) {
  ${before}
  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1), sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  if (dx >= dy) { let d = 2 * dy - dx, y = y1; for (let i = 0; i <= dx; i++) { setPixel(x1 + sx * i, y); if (d > 0) { y += sy; d -= 2 * dx; } d += 2 * dy; } }
  else { let d = 2 * dx - dy, x = x1; for (let i = 0; i <= dy; i++) { setPixel(x, y1 + sy * i); if (d > 0) { x += sx; d -= 2 * dy; } d += 2 * dx; } }
}`,
  );
}
const check = (file: string, ...more: string[]) => runCli(['check', 'line', '--exec', `node ${file}`, '--cases', '40', '--json', ...more]);

describe('icg check --exec: a program that misbehaves', () => {
  it('a right program passes, and leaves no process behind', async () => {
    const before = descendants().length;
    const r = await check(lineProgram(''));
    expect(JSON.parse(r.out)).toMatchObject({ cases: 40, passed: 40, failed: 0 });
    expect(r.code).toBe(0);
    expect(descendants().length).toBe(before);
  }, 30_000);

  it('a signal: "the program died with SIGFPE (arithmetic error) on line(…)", restarted for the next case', async () => {
    const before = descendants().length;
    const r = await check(lineProgram('if (x1 === x2) process.kill(process.pid, "SIGFPE");'), '--cases', '15', '--timeout', '5000');
    const v = JSON.parse(r.out);
    expect(r.code).toBe(3);
    expect(v.passed).toBeGreaterThan(0); // the cases after a crash ran in a fresh process
    // one failure, whatever the case's numbers in its words (line(2, -1, 2, 0) and line(3, 0, 3, 0) alike)
    expect(v.failures).toHaveLength(1);
    const plain = await runCli([
      'check',
      'line',
      '--exec',
      `node ${lineProgram('if (x1 === x2) process.kill(process.pid, "SIGFPE");')}`,
      '--cases',
      '15',
      '--timeout',
      '5000', // a restarted node answers its first case late on a loaded machine: that is no second failure
    ]);
    expect(plain.out).toMatch(/why: {6}the program died with SIGFPE \(arithmetic error\) on line\(-?\d+, -?\d+, -?\d+, -?\d+\)/);
    expect(v.firstFailure.got.error).toMatch(/^the program died with SIGFPE \(arithmetic error\) on line\(/);
    expect(descendants().length).toBe(before);
  }, 60_000);

  it('an exit: "exited with code 1", with the last lines of its stderr', async () => {
    const r = await check(lineProgram('if (y1 === y2) { console.error("about to give up"); process.exit(1); }'), '--cases', '15');
    expect(r.code).toBe(3);
    const v = JSON.parse(r.out);
    expect(v.firstFailure.got.error).toMatch(
      /^the program exited with code 1 on line\(-?\d+, -?\d+, -?\d+, -?\d+\); its stderr ended with: about to give up$/,
    );
  }, 60_000);

  it('a loop: the case runs out of time, the check ends there, the looping process is killed', async () => {
    const before = descendants().length;
    const r = await check(lineProgram('if (x1 !== x2) for (;;) {}'), '--timeout', '300');
    expect(r.code).toBe(3);
    expect(JSON.parse(r.out)).toMatchObject({ failed: 1, stopped: 'timeout', firstFailure: { got: { timeout: 300 } } });
    expect(descendants().length).toBe(before);
  }, 30_000);

  it('garbage on stdout: "printed what cannot be read", quoted', async () => {
    const r = await check(lineProgram('if (x1 !== x2) process.stdout.write("hello world\\n");'), '--cases', '5');
    expect(r.code).toBe(3);
    expect(JSON.parse(r.out).firstFailure.got.error).toMatch(
      /^the program printed what cannot be read: "hello" is not a number \(in the line "hello world"\) on line\(/,
    );
  }, 30_000);

  it('setPixel without end: the cap ends the case, and the program is killed', async () => {
    const before = descendants().length;
    const r = await check(lineProgram('if (x1 !== x2) for (;;) setPixel(x1, y1);'), '--timeout', '20000');
    expect(r.code).toBe(3);
    expect(JSON.parse(r.out).firstFailure.got).toEqual({ error: 'setPixel called more than 10000 times' });
    expect(descendants().length).toBe(before);
  }, 60_000);

  it('a program that does not start: exit 1 with what it said', async () => {
    const sh = tmp.file('fails.sh', 'echo "cannot open the display" >&2\nexit 2\n');
    const r = await runCli(['check', 'line', '--exec', `sh ${sh}`]);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/the program exited with code 2 before it printed "ready"; its stderr ended with: cannot open the display/);
    const silent = await startExec('sleep 30', 'line', 1000, { readyMs: 300 });
    expect(silent).toEqual({ ok: false, message: 'the program did not print "ready" within 0.3 s' });
    const talks = await startExec('echo hello', 'line', 1000);
    expect(talks).toMatchObject({ ok: false, message: expect.stringMatching(/^the program's first line was "hello", not "ready"/) });
  }, 30_000);

  it('dispose kills the whole process group: the shell and what it started', async () => {
    const s = await startExec('sleep 60 & echo ready; sleep 60', 'line', 1000);
    expect(s.ok).toBe(true);
    const kids = descendants();
    expect(kids.length).toBeGreaterThan(0);
    if (s.ok) await s.caller.dispose();
    await new Promise((r) => setTimeout(r, 200));
    for (const k of kids) expect(groupMembers(k)).toEqual([]);
    expect(descendants().filter((d) => kids.includes(d))).toEqual([]);
  }, 30_000);
});

describe('the line protocol', () => {
  it('flattens each function’s arguments into one line of numbers', () => {
    expect(encodeCase('line', [3, 0, 3, 2])).toBe('line 3 0 3 2');
    expect(
      encodeCase('planes', [
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
        ],
        [[0, 1, 2]],
      ]),
    ).toBe('planes 3 0 0 0 1 0 0 0 1 0 1 0 1 2');
    expect(encodeCase('intensity', [[0, 0, 1], [0, 0, 1], { Ia: 255, ka: 0.2, Ii: 255, kd: 0.8 }])).toBe(
      'intensity 0 0 1 0 0 1 255 0.2 255 0.8',
    );
    expect(
      encodeCase('solve', [
        [
          [1, 2, 3],
          [4, 5, 6],
          [7, 8, 9],
        ],
        [1e-7, 0.1, -2],
      ]),
    ).toBe('solve 1 2 3 4 5 6 7 8 9 1e-7 0.1 -2');
  });

  it('reads answers as the JSON a JavaScript function would return', () => {
    expect(decodeAnswer('solve', ['null'])).toEqual({ ok: true, outcome: { kind: 'value', value: null } });
    expect(decodeAnswer('solve', ['1.0 2 3e-1'])).toEqual({ ok: true, outcome: { kind: 'value', value: [1, 2, 0.3] } });
    expect(decodeAnswer('insideBody', ['True'])).toEqual({ ok: true, outcome: { kind: 'value', value: true } });
    expect(decodeAnswer('bezier', ['nan -inf Infinity'])).toEqual({
      ok: true,
      outcome: { kind: 'value', value: [{ nonFinite: 'NaN' }, { nonFinite: '-Infinity' }, { nonFinite: 'Infinity' }] },
    });
    expect(decodeAnswer('line', ['1 2', '3 4'])).toEqual({
      ok: true,
      outcome: {
        kind: 'pixels',
        pixels: [
          [1, 2],
          [3, 4],
        ],
      },
    });
    expect(decodeAnswer('escape', ['1 2', 'error ZeroDivisionError: division by zero (line 12)'])).toEqual({
      ok: true,
      outcome: { kind: 'error', message: 'ZeroDivisionError: division by zero', line: 12 },
    });
    expect(decodeAnswer('escape', [])).toEqual({ ok: false, why: 'nothing before end where one number was due' });
    expect(decodeAnswer('line', ['1 2 3'])).toEqual({ ok: false, why: 'the line "1 2 3" is not a pixel "x y"' });
    expect(decodeAnswer('edges', ['0x10 1 2'])).toMatchObject({ ok: false });
  });

  it('says how a program ended in words', () => {
    expect(deathWords(null, 'SIGSEGV')).toBe('died with SIGSEGV (segmentation fault: a bad memory access)');
    expect(deathWords(136, null)).toBe('died with SIGFPE (arithmetic error)');
    expect(deathWords(1, null)).toBe('exited with code 1');
  });
});

describe('icg check --exec: interrupted', () => {
  it('Ctrl+C (SIGINT) to icg kills the program’s whole group before icg exits', async () => {
    const { spawn } = await import('node:child_process');
    const icg = spawn(process.execPath, ['bin/icg.js', 'check', 'line', '--exec', 'echo ready; exec sleep 61', '--timeout', '60000'], {
      stdio: 'ignore',
    });
    // wait until the program runs: a sleep among icg's descendants
    let group: number | undefined;
    for (let i = 0; i < 300 && group === undefined; i++) {
      await new Promise((r) => setTimeout(r, 100));
      for (const pid of descendants(icg.pid)) {
        try {
          const cmd = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
          if (cmd.startsWith('sleep\0')) group = pid;
        } catch {
          // gone
        }
      }
    }
    expect(group).toBeDefined();
    const exited = new Promise<number | null>((r) => icg.once('exit', (code) => r(code)));
    icg.kill('SIGINT');
    expect(await exited).toBe(130);
    await new Promise((r) => setTimeout(r, 200));
    expect(groupMembers(group!)).toEqual([]);
  }, 60_000);
});
