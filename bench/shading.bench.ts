// Lab 7 in Node: frame time of our software pipeline (transform, the three back-face tests,
// minimax, clipping, rasterizer with z-buffer and a shading program) at 1024×768, for the bunny
// (3 674 triangles) and the bunny subdivided twice (58 784 triangles), per mode.
//   npx tsx bench/run.ts shading
import { bench } from './harness.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { shadeBody, renderScene, type ShadingMode } from '../src/shading/render.ts';
import { shadingBodies, sceneOptions } from './cases.ts';

const [bunny, big] = await shadingBodies();
const fb = new Framebuffer(1024, 768, { depth: true });
for (const body of [bunny, big]) {
  const scene = shadeBody(body);
  for (const mode of ['wire', 'flat', 'gouraud', 'phong'] as ShadingMode[]) {
    const o = sceneOptions(mode);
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
    const o = sceneOptions(mode, 2);
    bench(`bunny ${mode} 400×400 (the page's default size)`, () => renderScene(small, scene, o), { minMs: 1000 });
  }
}
