// In-browser part of bench/shading-browser.ts: the frames of bench/shading.bench.ts (Gouraud and
// Phong with the z-buffer at 1024×768, the bunny and the bunny subdivided twice) in Chromium, by
// our rasterizer and by the WebGL path (drawn and read back, so the time includes finishing).
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { shadeBody, renderScene, type ShadingMode } from '../src/shading/render.ts';
import { readFramebuffer } from '../src/gl/glview.ts';
import { createMeshRenderer } from '../src/gl/mesh-renderer.ts';
import { shadingBodies, sceneOptions } from './cases.ts';
import { log, median, pause, finish } from './browser-kit.ts';

async function time(fn: () => unknown, runs = 30): Promise<number> {
  for (let i = 0; i < 3; i++) fn();
  const t: number[] = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
    if (i % 5 === 4) await pause();
  }
  return median(t);
}

const W = 1024,
  H = 768;
const fb = new Framebuffer(W, H, { depth: true });
const glFb = new Framebuffer(W, H);
for (const body of await shadingBodies()) {
  const scene = shadeBody(body);
  const r = createMeshRenderer(W, H);
  const mesh = r.ok ? r.value : null;
  mesh?.setBody(scene);
  for (const mode of ['gouraud', 'phong'] as ShadingMode[]) {
    const o = sceneOptions(mode);
    const ours = await time(() => renderScene(fb, scene, o));
    let gl = NaN;
    if (mesh)
      gl = await time(() => {
        mesh.render(o);
        readFramebuffer(mesh.view, glFb);
      }, 15);
    log(
      `${`${body.name} (${body.faceCount} triangles)`.padEnd(34)} ${mode.padEnd(8)} 1024×768 z-buffer: ours ${ours.toFixed(2).padStart(7)} ms   WebGL (SwiftShader, incl. read-back) ${gl.toFixed(2).padStart(7)} ms`,
    );
  }
  mesh?.dispose();
}
finish();
