// Lab 7 with a course-sized model: a Gouraud frame of renderScene at the page's
// 400 × 400 for a 50 000-face closed body (the course's dragon, skull and temple are not in the
// repo: a bumpy torus of the same size, bench/shading-mesh.ts), beside the lean flat-shaded
// pipeline of bench/shading-lean.ts, and their ratio. Frames orbit the body (eight eyes on a
// circle), as the page does when it is dragged. The two are interleaved round by round (eight
// frames of each), so that a busy moment of the shared machine hits both; each round is timed in
// wall time and in the process's CPU time (less disturbed by other processes), and the medians
// and ratios of both are printed.
//   npx tsx bench/run.ts shading-frame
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
const cpuMs = (): number => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
let drawn = 0,
  pixels = 0;
const lean = (): void => {
  for (let i = 0; i < eyes.length; i++) leanFlatFrame(fb, scene, eyes[i], gaze, lights[i], 1.6);
};
const ours = (): void => {
  for (let i = 0; i < eyes.length; i++) {
    const s = renderScene(fb, scene, options[i]);
    if (s.ok) {
      drawn += s.drawn;
      pixels += s.pixels;
    }
  }
};
for (let i = 0; i < 10; i++) {
  lean();
  ours();
}
const rounds = 40;
const t = { leanWall: [] as number[], leanCpu: [] as number[], oursWall: [] as number[], oursCpu: [] as number[] };
drawn = pixels = 0;
for (let r = 0; r < rounds; r++) {
  let c0 = cpuMs(),
    w0 = performance.now();
  lean();
  t.leanWall.push((performance.now() - w0) / eyes.length);
  t.leanCpu.push((cpuMs() - c0) / eyes.length);
  c0 = cpuMs();
  w0 = performance.now();
  ours();
  t.oursWall.push((performance.now() - w0) / eyes.length);
  t.oursCpu.push((cpuMs() - c0) / eyes.length);
}
const median = (x: number[]): number => {
  const s = [...x].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const f = (x: number): string => x.toFixed(2).padStart(7);
console.log(`${body.faceCount} faces at 400×400, ${rounds} rounds of 8 orbit frames each; ms per frame (medians)`);
console.log(`  lean flat pipeline (bench/shading-lean.ts)   wall ${f(median(t.leanWall))}   CPU ${f(median(t.leanCpu))}`);
console.log(`  renderScene Gouraud                          wall ${f(median(t.oursWall))}   CPU ${f(median(t.oursCpu))}`);
const ratioW = median(t.oursWall.map((x, i) => x / t.leanWall[i])),
  ratioC = median(t.oursCpu.map((x, i) => x / t.leanCpu[i]));
console.log(`  Gouraud / lean, median of the rounds' ratios: wall ${ratioW.toFixed(2)}, CPU ${ratioC.toFixed(2)}`);
console.log(
  `  (per Gouraud frame: ${Math.round(drawn / rounds / eyes.length)} faces drawn, ${Math.round(pixels / rounds / eyes.length)} pixels painted)`,
);
