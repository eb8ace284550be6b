// The cases that run both in Node (bench/*.bench.ts) and in Chromium (bench/*-browser-entry.ts),
// written once so the two measure the same frames: lab 8's fractal view and the timing of whole
// tiled frames, lab 7's bodies, eye and scene options. Neither Node nor the DOM is used here.
import { loadBundledBody } from '../src/formats/obj-build.ts';
import { normalizeBody, type Body } from '../src/geometry/body.ts';
import { rgba } from '../src/raster/color.ts';
import { defaultLight, type SceneOptions, type ShadingMode } from '../src/shading/render.ts';
import { defaultLighting } from '../src/shading/illumination.ts';
import { TileScheduler, defaultTileShape, type FractalView, type TileWorker } from '../src/fractal/index.ts';
import { subdivide } from './subdivide.ts';

/** Lab 8: 1920×1080, m = 256 over u ∈ (−2.5, 1), v ∈ (−1, 1). */
export const FRACTAL_VIEW: FractalView = {
  kind: 'mandelbrot',
  eps: 100,
  m: 256,
  uMin: -2.5,
  uMax: 1,
  vMin: -1,
  vMax: 1,
  width: 1920,
  height: 1080,
  cRe: 0,
  cIm: 0,
};

/**
 * The median wall time of `runs` whole frames of v drawn in tiles by `threads` workers (after four
 * warm-up frames: worker start and JIT), and the tile shape they used.
 */
export async function timeTiledFrames(
  worker: () => TileWorker,
  threads: number,
  v: FractalView,
  runs: number,
  tileW?: number,
  tileH?: number,
): Promise<{ ms: number; tileW: number; tileH: number }> {
  const s = new TileScheduler(worker, threads);
  const frame = (): Promise<number> =>
    new Promise((resolve) => {
      const t0 = performance.now();
      s.render(v, { coarseStep: 1, tileW, tileH, onTile: () => {}, onDone: () => resolve(performance.now() - t0) });
    });
  for (let i = 0; i < 4; i++) await frame();
  const times: number[] = [];
  for (let i = 0; i < runs; i++) times.push(await frame());
  s.dispose();
  times.sort((a, b) => a - b);
  const [tw, th] = defaultTileShape(v, tileW, tileH);
  return { ms: times[Math.floor(times.length / 2)], tileW: tw, tileH: th };
}

/** Lab 7: the bunny (3 674 triangles) and the bunny subdivided twice (58 784), both normalized. */
export async function shadingBodies(): Promise<[bunny: Body, big: Body]> {
  const bunny = normalizeBody(await loadBundledBody('bunny'));
  const big = normalizeBody(subdivide(subdivide(bunny)));
  big.name = 'bunny subdivided twice';
  return [bunny, big];
}

/** The eye and gaze of lab 7's frames. */
export const SHADING_EYE = [1, 1, 3],
  SHADING_GAZE = [0, 0, 0];

/** A lab 7 frame: the default light and lighting for the eye, angle back-face test, z-buffer, perspective-correct. */
export function sceneOptions(mode: ShadingMode, halfExtent = 1.6, eye = SHADING_EYE, gaze = SHADING_GAZE): SceneOptions {
  return {
    eye,
    gaze,
    mode,
    lighting: defaultLighting(defaultLight(eye, gaze), eye),
    backFaces: 'angle',
    zBuffer: true,
    perspectiveCorrect: true,
    halfExtent,
    background: rgba(0, 0, 0),
    wireColor: rgba(255, 255, 255),
  };
}
