// Lab 7's default picture: with the page's default parameters the shading and a
// highlight are visible — the body is not washed out to white (I_a k_a + I_i k_d must leave room),
// and the default light is not at the eye, so the sphere shows a gradient from lit to dark.
import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba, red } from '../../../src/raster/color.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody } from '../../../src/geometry/body.ts';
import { shadeBody, renderScene } from '../../../src/shading/render.ts';
import { defaults } from '../../../src/formats/params.ts';
import { schema, lightingOf, type Params } from '../../../src/labs/shading/params.ts';

const BG = rgba(1, 2, 3);

async function defaultPicture(mode: 'gouraud' | 'phong' | 'flat') {
  const p = defaults(schema) as Params;
  const sb = shadeBody(normalizeBody(await loadBundledBody('icosphere')));
  const W = 256;
  const fb = new Framebuffer(W, W, { depth: true });
  const st = renderScene(fb, sb, {
    eye: p.eye,
    gaze: p.gaze,
    mode,
    lighting: lightingOf(p),
    backFaces: 'angle',
    zBuffer: true,
    perspectiveCorrect: true,
    halfExtent: p.extent,
    background: BG,
    wireColor: 0,
  });
  if (!st.ok) throw new Error(st.error);
  const levels: number[] = [];
  for (let y = 0; y < W; y++)
    for (let x = 0; x < W; x++) {
      const c = fb.getPixel(x, y);
      if (c !== BG) levels.push(red(c));
    }
  levels.sort((a, b) => a - b);
  return { levels, q: (t: number) => levels[Math.floor(t * (levels.length - 1))] };
}

describe("lab 7's default parameters", () => {
  for (const mode of ['gouraud', 'phong'] as const) {
    it(`${mode}: a wide range of intensities, little of it white, and a highlight`, async () => {
      const { levels, q } = await defaultPicture(mode);
      expect(levels.length).toBeGreaterThan(5000); // the sphere fills a good part of the image
      const white = levels.filter((v) => v >= 250).length / levels.length;
      expect(white, 'share of the body at 250..255').toBeLessThan(0.03);
      expect(q(0.9) - q(0.1), 'spread between the 10th and 90th percentile').toBeGreaterThan(90);
      expect(q(0.999), 'the brightest pixels (a highlight)').toBeGreaterThan(q(0.9) + 20);
    });
  }
  it('the default light is not beside the eye: it makes an angle of 20° to 80° with the eye seen from the centre', () => {
    const p = defaults(schema) as Params;
    const dot = p.light[0] * p.eye[0] + p.light[1] * p.eye[1] + p.light[2] * p.eye[2];
    const angle = (Math.acos(dot / Math.hypot(...p.light) / Math.hypot(...p.eye)) * 180) / Math.PI;
    expect(angle).toBeGreaterThan(20);
    expect(angle).toBeLessThan(80);
  });
});
