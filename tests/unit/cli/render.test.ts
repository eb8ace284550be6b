import { describe, it, expect } from 'vitest';
import { decodePng, runCli, tempFolder } from '../../test-utils.ts';

/** Width, height and a pixel's RGB (rows top-down) of a PNG written by encodePng. */
function decode(png: Uint8Array): { w: number; h: number; px: (x: number, yTop: number) => number[] } {
  const img = decodePng(png);
  const at = (x: number, y: number) => (y * img.width + x) * 4;
  return { w: img.width, h: img.height, px: (x, y) => Array.from(img.rgba.subarray(at(x, y), at(x, y) + 3)) };
}
const tmp = tempFolder('icg-render-');

describe('icg render', () => {
  it('defaults: the cube from O = (1, 1, 3), Gouraud, 512×512; only the top is visible, the rest is background', async () => {
    const r = await runCli(['render', '--out', 'cube.png', '--json']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const j = JSON.parse(r.out);
    expect(j).toMatchObject({
      width: 512,
      height: 512,
      shading: 'gouraud',
      faces: 12,
      drawn: 2,
      rear: { angle: 10, plane: 10, projection: 10 },
    });
    const img = decode(r.files.get('cube.png')!);
    expect([img.w, img.h]).toEqual([512, 512]);
    expect(img.px(0, 0)).toEqual([0, 0, 0]);
    const c = img.px(256, 256);
    expect(c[0]).toBeGreaterThan(60); // lit: more than the ambient 51
    expect(c[0]).toBe(c[1]); // grey
  });

  it('each shading mode draws; phong differs from gouraud on the icosphere; wire draws lines only', async () => {
    const got: Record<string, number[]> = {};
    for (const s of ['wire', 'flat', 'gouraud', 'phong']) {
      const r = await runCli([
        'render',
        'icosphere',
        '--shading',
        s,
        '--size',
        '64x48',
        '--eye',
        '2,1.5,2',
        '--specular',
        '--out',
        `${s}.png`,
      ]);
      expect(r.code, r.err).toBe(0);
      expect(r.out).toMatch(new RegExp(`^wrote ${s}\\.png \\(64×48\\): ${s}, `));
      const img = decode(r.files.get(`${s}.png`)!);
      expect([img.w, img.h]).toEqual([64, 48]);
      got[s] = [];
      for (let y = 0; y < 48; y++) for (let x = 0; x < 64; x++) got[s].push(img.px(x, y)[0]);
    }
    const differ = (a: number[], b: number[]) => a.filter((v, i) => v !== b[i]).length;
    expect(differ(got.phong, got.gouraud)).toBeGreaterThan(20);
    expect(differ(got.flat, got.gouraud)).toBeGreaterThan(20);
    expect(new Set(got.wire)).toEqual(new Set([0, 255]));
  });

  it('a malformed file exits 1 with one line naming the line; nothing on stdout', async () => {
    const f = tmp.file('bad.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n');
    const r = await runCli(['render', f, '--out', 'x.png']);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toMatch(/^icg: .*bad\.obj:4: /);
    expect(r.files.size).toBe(0);
  });

  it('an eye inside the body exits 1', async () => {
    const r = await runCli(['render', 'cube', '--eye', '0.2,0.1,0', '--out', 'x.png']);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/^icg: the eye \(0\.2, 0\.1, 0\) is inside the body/);
    expect(r.out).toBe('');
  });

  it('usage mistakes exit 2, bad values exit 1', async () => {
    expect((await runCli(['render', 'cube'])).code).toBe(2); // no --out
    expect((await runCli(['render', 'cube', '--out', 'a.png', '--bogus'])).code).toBe(2);
    const bad = [
      ['--shading', 'toon'],
      ['--size', '0x10'],
      ['--eye', '1,2'],
      ['--eye', '0,0,0', '--gaze', '0,0,0'],
      ['--backfaces', 'some'],
    ];
    for (const b of bad) {
      const r = await runCli(['render', 'bunny', ...b, '--out', 'a.png']);
      expect(r.code, b.join(' ')).toBe(1);
      expect(r.err).toMatch(/^icg: /);
    }
  });
});
