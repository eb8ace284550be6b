// --up y|z of icg body, project and render: a y-up file (a tall box 0.2 × 1 × 0.2 along y) stands
// upright (tall along z) with --up y and lies with the default --up z, which leaves today's outputs as they were.
import { describe, it, expect } from 'vitest';
import { decodePng, runCli, tempFolder, TALL_BOX_Y_UP_OBJ } from '../../test-utils.ts';

const tmp = tempFolder('icg-up-');
const file = () => tmp.file('tall.obj', TALL_BOX_Y_UP_OBJ + '\n');

/** Width and height of the box around the pixels that are not the background (black). */
function extent(png: Uint8Array): { w: number; h: number } {
  const img = decodePng(png);
  let x0 = Infinity,
    x1 = -1,
    y0 = Infinity,
    y1 = -1;
  for (let y = 0; y < img.height; y++)
    for (let x = 0; x < img.width; x++) {
      const i = (y * img.width + x) * 4;
      if (img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2] === 0) continue;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
  return { w: x1 - x0 + 1, h: y1 - y0 + 1 };
}

describe('--up y|z', () => {
  it('icg render FILE --up y draws a y-up box upright (taller than wide); --up z and the default draw it lying', async () => {
    const f = file();
    const args = ['render', f, '--eye', '4,0,0.5', '--gaze', '0,0,0', '--shading', 'flat', '--size', '200x200', '--json'];
    const y = await runCli([...args, '--up', 'y', '--out', 'y.png']);
    expect(y.err).toBe('');
    expect(y.code).toBe(0);
    const ey = extent(y.files.get('y.png')!);
    expect(ey.h).toBeGreaterThan(2.5 * ey.w);
    const z = await runCli([...args, '--up', 'z', '--out', 'z.png']);
    const ez = extent(z.files.get('z.png')!);
    expect(ez.w).toBeGreaterThan(2.5 * ez.h);
    const d = await runCli([...args, '--out', 'd.png']);
    expect(Buffer.from(d.files.get('d.png')!).equals(Buffer.from(z.files.get('z.png')!))).toBe(true);
    expect(JSON.parse(d.out)).toEqual(JSON.parse(z.out.replace('z.png', 'd.png')));
  });

  it('icg body FILE --up y: the box and planes of the turned body; the default is --up z', async () => {
    const f = file();
    const y = JSON.parse((await runCli(['body', f, '--up', 'y', '--json'])).out);
    expect(y.size).toEqual([0.2, 0.2, 1]);
    expect(y.min).toEqual([0, -0.2, 0]);
    expect(y.max).toEqual([0.2, 0, 1]);
    expect(y.convex).toBe(true);
    expect(y.test).toBe('inside');
    // face 3 (the top, y = 1, normal +y) faces +z once turned
    expect(y.planes[2].slice(0, 3).map((x: number) => Math.sign(Math.round(x * 1e9)))).toEqual([0, 0, 1]);
    const z = await runCli(['body', f, '--up', 'z', '--json']);
    expect(JSON.parse(z.out).size).toEqual([0.2, 1, 0.2]);
    expect((await runCli(['body', f, '--json'])).out).toBe(z.out);
  });

  it('icg project FILE --up y: the projected box is taller than wide', async () => {
    const f = file();
    const span = (pts: number[][], k: number) => Math.max(...pts.map((p) => p[k])) - Math.min(...pts.map((p) => p[k]));
    const y = JSON.parse((await runCli(['project', '--eye', '4,0,0.5', '--gaze', '0,0,0', f, '--up', 'y', '--json'])).out);
    expect(span(y.projected, 1)).toBeGreaterThan(2.5 * span(y.projected, 0));
    const z = await runCli(['project', '--eye', '4,0,0.5', '--gaze', '0,0,0', f, '--json']);
    const pz = JSON.parse(z.out).projected;
    expect(span(pz, 0)).toBeGreaterThan(2.5 * span(pz, 1));
    expect((await runCli(['project', '--eye', '4,0,0.5', '--gaze', '0,0,0', f, '--up', 'z', '--json'])).out).toBe(z.out);
  });

  it('a bad --up is refused in words, and every usage line names it', async () => {
    const r = await runCli(['body', 'cube', '--up', 'x']);
    expect(r.code).not.toBe(0);
    expect(r.err).toContain('--up must be y or z');
    const help = await runCli(['--help']);
    const usage = help.out + help.err;
    for (const c of ['body FILE|NAME', 'project --eye', 'render FILE|NAME'])
      expect(usage.split('\n').find((l) => l.includes(c))).toContain('--up y|z');
  });
});
