// In-browser part of bench/shading-browser.ts: the frames of bench/shading.bench.ts (Gouraud and
// Phong with the z-buffer at 1024×768, the bunny and the bunny subdivided twice) in Chromium, by
// our rasterizer and by the WebGL path (drawn and read back, so the time includes finishing).
import { loadBundledBody } from '../src/geometry/bodies.ts';
import { normalizeBody } from '../src/geometry/body.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { rgba } from '../src/raster/color.ts';
import { shadeBody, renderScene, defaultLight, type SceneOptions, type ShadingMode } from '../src/shading/render.ts';
import { defaultLighting } from '../src/shading/illumination.ts';
import { readFramebuffer } from '../src/gl/glview.ts';
import { createMeshRenderer } from '../src/gl/mesh-renderer.ts';
import { subdivide } from './subdivide.ts';

const out = document.getElementById('out')!;
const lines: string[] = [];
const log = (s: string) => {
  lines.push(s);
  out.textContent = lines.join('\n');
};
const median = (t: number[]) => t.sort((a, b) => a - b)[Math.floor(t.length / 2)];
const pause = () => new Promise((r) => setTimeout(r, 0));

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

try {
  const bunny = normalizeBody(await loadBundledBody('bunny'));
  const big = normalizeBody(subdivide(subdivide(bunny)));
  big.name = 'bunny subdivided twice';
  const W = 1024,
    H = 768;
  const fb = new Framebuffer(W, H, { depth: true });
  const glFb = new Framebuffer(W, H);
  const eye = [1, 1, 3],
    gaze = [0, 0, 0];
  for (const body of [bunny, big]) {
    const scene = shadeBody(body);
    const r = createMeshRenderer(W, H);
    const mesh = r.ok ? r.value : null;
    mesh?.setBody(scene);
    for (const mode of ['gouraud', 'phong'] as ShadingMode[]) {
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
  (window as unknown as { __bench: unknown }).__bench = { lines };
} catch (e) {
  (window as unknown as { __bench: unknown }).__bench = { error: String(e) };
}
