// `icg project FILE` reads a scene of plain numbers (5.3: the eye, the gaze,
// then the vertices, one x y z a line) as it reads the app's own scene format.
import { describe, it, expect } from 'vitest';
import { runCli, tempFolder } from '../../test-utils.ts';

const { path } = tempFolder('icg-project-plain-', {
  'plain.txt': '1 1 3\n0 0 0\n0 0 0\n1 0 0\n0 0 1\n',
  'plain-bad.txt': '1 1 3\n0 0 0\n0 0\n',
});

describe('icg project, a plain-number scene file', () => {
  it('gives the same as the eye, the gaze and the points on the command line', async () => {
    const a = await runCli(['project', path('plain.txt'), '--json']);
    expect(a.code, a.err).toBe(0);
    const b = await runCli(['project', '--eye', '1,1,3', '--gaze', '0,0,0', '--points', '0,0,0 1,0,0 0,0,1', '--json']);
    expect(JSON.parse(a.out)).toEqual(JSON.parse(b.out));
  });
  it('a malformed one names the file and the line', async () => {
    const r = await runCli(['project', path('plain-bad.txt')]);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/plain-bad\.txt:3: a vertex needs 3 coordinates/);
  });
});
