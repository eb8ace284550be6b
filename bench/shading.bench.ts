// Lab 7 in Node: frame time of our software pipeline (transform, the three back-face tests,
// minimax, clipping, rasterizer with z-buffer and a shading program) at 1024×768, for the bunny
// (3 674 triangles) and the bunny subdivided twice (58 784 triangles), per mode.
//   npx tsx bench/run.ts shading
import { bench } from './harness.ts';
import { loadBundledBody } from '../src/geometry/bodies.ts';
import { normalizeBody } from '../src/geometry/body.ts';
import { subdivide } from './subdivide.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { rgba } from '../src/raster/color.ts';
import { shadeBody, renderScene, defaultLight, type ShadingMode, type SceneOptions } from '../src/shading/render.ts';
import { defaultLighting } from '../src/shading/illumination.ts';

const bunny = normalizeBody(await loadBundledBody('bunny'));
const big = normalizeBody(subdivide(subdivide(bunny)));
big.name = 'bunny subdivided twice';
const eye = [1, 1, 3],
  gaze = [0, 0, 0];
const fb = new Framebuffer(1024, 768, { depth: true });
for (const body of [bunny, big]) {
  const scene = shadeBody(body);
  for (const mode of ['wire', 'flat', 'gouraud', 'phong'] as ShadingMode[]) {
    const o: SceneOptions = {
      eye,
      gaze,
      mode,
      lighting: defaultLighting(defaultLight(eye, gaze), eye),
      backFaces: 'angle',
      zBuffer: true,
      perspectiveCorrect: true,
      halfExtent: 1.6,
      background: rgba(0, 0, 0),
      wireColor: rgba(255, 255, 255),
    };
    let pixels = 0;
    bench(
      `${body.name} (${body.faceCount} triangles) ${mode} 1024×768 z-buffer`,
      () => {
        const s = renderScene(fb, scene, o);
        if (s.ok) pixels = s.pixels;
      },
      { minMs: 1000 },
    );
    if (mode !== 'wire') console.log(`    (${pixels} pixels painted per frame)`);
  }
}
{
  // what the page does per frame for the bunny at its default size
  const small = new Framebuffer(400, 400, { depth: true });
  const scene = shadeBody(bunny);
  for (const mode of ['gouraud', 'phong'] as ShadingMode[]) {
    const o: SceneOptions = {
      eye,
      gaze,
      mode,
      lighting: defaultLighting(defaultLight(eye, gaze), eye),
      backFaces: 'angle',
      zBuffer: true,
      perspectiveCorrect: true,
      halfExtent: 2,
      background: rgba(0, 0, 0),
      wireColor: rgba(255, 255, 255),
    };
    bench(`bunny ${mode} 400×400 (the page's default size)`, () => renderScene(small, scene, o), { minMs: 1000 });
  }
}
