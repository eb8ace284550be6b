// Lab 7 with a course-sized model (issue 14): a Gouraud frame of renderScene at the page's
// 400 × 400 for a 50 000-face closed body (the course's dragon, skull and temple are not in the
// repo: a bumpy torus of the same size, bench/shading-mesh.ts), beside the lean flat-shaded
// pipeline of bench/shading-lean.ts, and their ratio. Frames orbit the body (eight eyes on a
// circle), as the page does when it is dragged.
//   npx tsx bench/run.ts shading-frame
import { bench } from './harness.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { shadeBody, renderScene, defaultLight } from '../src/shading/render.ts';
import { sceneOptions } from './cases.ts';
import { noisyTorus } from './shading-mesh.ts';
import { leanFlatFrame } from './shading-lean.ts';

const body = noisyTorus();
const scene = shadeBody(body);
const fb = new Framebuffer(400, 400, { depth: true });
const eyes: number[][] = [];
for (let i = 0; i < 8; i++) {
  const a = (2 * Math.PI * i) / 8;
  eyes.push([3 * Math.cos(a), 3 * Math.sin(a), 1.8]);
}
const gaze = [0, 0, 0];
const options = eyes.map((eye) => sceneOptions('gouraud', 1.6, eye, gaze));
const lights = eyes.map((eye) => defaultLight(eye, gaze));
let pixels = 0,
  drawn = 0;
const reps = 5;
const ratios: number[] = [];
for (let rep = 0; rep < reps; rep++) {
  // interleaved, so that a busy moment of the shared machine hits both
  const lean = bench(
    `lean flat pipeline, ${body.faceCount} faces 400×400 (8 eyes)`,
    () => {
      for (let i = 0; i < eyes.length; i++) leanFlatFrame(fb, scene, eyes[i], gaze, lights[i], 1.6);
    },
    { minMs: 600 },
  );
  const ours = bench(
    `renderScene Gouraud, ${body.faceCount} faces 400×400 (8 eyes)`,
    () => {
      for (let i = 0; i < eyes.length; i++) {
        const s = renderScene(fb, scene, options[i]);
        if (s.ok) {
          pixels = s.pixels;
          drawn = s.drawn;
        }
      }
    },
    { minMs: 600 },
  );
  ratios.push(ours.medianMs / lean.medianMs);
}
ratios.sort((a, b) => a - b);
console.log(`    (last eye: ${drawn} faces drawn, ${pixels} pixels painted)`);
console.log(
  `    Gouraud frame / lean flat frame: ${ratios.map((r) => r.toFixed(2)).join(', ')}; median ${ratios[Math.floor(reps / 2)].toFixed(2)}`,
);
