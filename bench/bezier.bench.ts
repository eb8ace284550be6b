// Lab 6: Bezier curve evaluation (points per second, each method, by degree) and one frame of the
// camera flight (the wireframe with rear faces removed) for the cube and the bunny, in Node.
import { bench } from './harness.ts';
import { BezierCurve, BEZIER_METHODS, tValues } from '../src/geometry/bezier.ts';
import { loadBundledBody } from '../src/formats/obj-build.ts';
import { normalizeBody } from '../src/geometry/body.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { rgba } from '../src/raster/color.ts';
import { flightCamera, renderFlight, type Camera } from '../src/view/flight.ts';
import { DEFAULT_POINTS } from '../src/labs/bezier/params.ts';

const params = tValues(0.001); // 1001 points a run
for (const degree of [3, 8, 40]) {
  const pts = Array.from({ length: degree + 1 }, (_, i) => [Math.cos(i * 0.9) * 4, Math.sin(i * 1.3) * 4, (i % 5) - 2]);
  const curve = new BezierCurve(pts);
  const out = new Float64Array(params.length * 3);
  for (const m of BEZIER_METHODS)
    bench(`curve degree ${degree}, ${m}`, () => curve.sample(params, m, out), { units: params.length, unitName: 'points' });
}

const COLORS = { background: rgba(16, 21, 28), body: rgba(125, 224, 160), path: rgba(70, 92, 128) };
const path = new BezierCurve(DEFAULT_POINTS);
const samples = path.sample(tValues(0.01), 'bernstein');
for (const name of ['cube', 'bunny'] as const) {
  const body = normalizeBody(await loadBundledBody(name));
  const fb = new Framebuffer(480, 480);
  const cam: Camera = { eye: new Float64Array(3), gaze: new Float64Array(3) };
  let k = 0;
  bench(
    `flight frame 480x480, ${name} (${body.faceCount} faces)`,
    () => {
      for (let i = 0; i < 10; i++) {
        flightCamera(path, (k++ % 100) / 100, 'bernstein', 'eye', [0, 0, 0], cam);
        renderFlight(fb, body, cam, 2.6, COLORS, samples);
      }
    },
    { units: 10, unitName: 'frames' },
  );
}
