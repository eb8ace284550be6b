// Lab 7's face limit (MAX_SHADING_FACES in src/labs/shading/page.ts): the page's frame (400×400,
// Gouraud, z-buffer) and the one-off preparation (vertex normals, shadeBody) for the bunny
// subdivided 3 times (235 136 triangles, under the limit) and 4 times (940 544, over it).
//   npx tsx bench/run.ts shading-limit
import { bench } from './harness.ts';
import { loadBundledBody } from '../src/formats/obj-build.ts';
import { normalizeBody } from '../src/geometry/body.ts';
import { subdivide } from './subdivide.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { shadeBody, renderScene } from '../src/shading/render.ts';
import { sceneOptions } from './cases.ts';

const bunny = normalizeBody(await loadBundledBody('bunny'));
const eye = [2.2, 1.4, 2.6],
  gaze = [0, 0, 0];
const fb = new Framebuffer(400, 400, { depth: true });
let body = subdivide(subdivide(bunny));
for (const times of [3, 4]) {
  body = normalizeBody(subdivide(body));
  const b = body;
  bench(
    `bunny subdivided ${times}× (${b.faceCount} triangles): shadeBody (once per file)`,
    () => {
      shadeBody(b);
    },
    { minMs: 500 },
  );
  const scene = shadeBody(b);
  const o = sceneOptions('gouraud', 1.6, eye, gaze);
  bench(
    `bunny subdivided ${times}× (${b.faceCount} triangles): page frame 400×400 Gouraud`,
    () => {
      renderScene(fb, scene, o);
    },
    { minMs: 1000 },
  );
}
