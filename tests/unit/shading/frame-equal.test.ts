// The optimised lab 7 frame (src/shading/render.ts: vertices projected once and shared
// by their faces, a quick exit for triangles that cover no pixel centre, the back-face statistics
// from shared values) draws exactly the picture of the straightforward pipeline in
// reference-pipeline.ts: every pixel, every depth and every statistic, for several bodies, eyes
// (far, near with vertices behind the near plane, beside the image), modes and options.
import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import { type BodyName } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { createBody, normalizeBody, type Body } from '../../../src/geometry/body.ts';
import { shadeBody, renderScene, defaultLight, type SceneOptions, type ShadingMode, type SceneBody } from '../../../src/shading/render.ts';
import { defaultLighting } from '../../../src/shading/illumination.ts';
import { referenceRenderScene } from './reference-pipeline.ts';

/** A closed bumpy torus of 2·nu·nv triangles: faces facing every way, many below a pixel when small. */
function bumpyTorus(nu: number, nv: number): Body {
  const vertices: number[] = [],
    faces: number[] = [];
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const u = (2 * Math.PI * i) / nu,
        v = (2 * Math.PI * j) / nv;
      const r = 0.4 * (1 + 0.15 * Math.sin(7 * u + 3 * v) + 0.05 * Math.sin(23 * u - 11 * v));
      vertices.push((1 + r * Math.cos(v)) * Math.cos(u), (1 + r * Math.cos(v)) * Math.sin(u), r * Math.sin(v));
    }
  const at = (i: number, j: number) => (i % nu) * nv + (j % nv);
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) faces.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  return normalizeBody(createBody({ vertices: Float64Array.from(vertices), faces: Uint32Array.from(faces) }, 'bumpy torus'));
}

const options = (eye: number[], mode: ShadingMode, extra: Partial<SceneOptions> = {}): SceneOptions => ({
  eye,
  gaze: [0, 0, 0],
  mode,
  lighting: defaultLighting(defaultLight(eye, [0, 0, 0]), eye),
  backFaces: 'angle',
  zBuffer: true,
  perspectiveCorrect: true,
  halfExtent: 1.6,
  background: rgba(10, 20, 30),
  wireColor: rgba(255, 255, 255),
  ...extra,
});

function expectSameFrame(sb: SceneBody, o: SceneOptions, w: number, h: number, what: string): void {
  const a = new Framebuffer(w, h, { depth: true }),
    b = new Framebuffer(w, h, { depth: true });
  const sa = referenceRenderScene(a, sb, o);
  // copied before the next render reuses the visibility array
  const va = sa.ok ? Uint8Array.from(sa.visible) : null;
  const sbStats = renderScene(b, sb, o);
  expect(sbStats.ok, what).toBe(sa.ok);
  if (!sa.ok || !sbStats.ok) return;
  let diff = 0,
    first = -1;
  for (let i = 0; i < a.color.length; i++)
    if (a.color[i] !== b.color[i]) {
      diff++;
      if (first < 0) first = i;
    }
  expect(diff, `${what}: pixels that differ (first at index ${first})`).toBe(0);
  let ddiff = 0;
  for (let i = 0; i < a.depth!.length; i++) if (!Object.is(a.depth![i], b.depth![i])) ddiff++;
  expect(ddiff, `${what}: depths that differ`).toBe(0);
  expect(
    { drawn: sbStats.drawn, pixels: sbStats.pixels, rear: sbStats.rear, minimax: sbStats.minimax, bounded: sbStats.bounded },
    what,
  ).toEqual({ drawn: sa.drawn, pixels: sa.pixels, rear: sa.rear, minimax: sa.minimax, bounded: sa.bounded });
  expect(Array.from(sbStats.visible), `${what}: visible faces`).toEqual(Array.from(va!));
}

const EYES: [string, number[], Partial<SceneOptions>][] = [
  ['the assignment eye', [1, 1, 3], {}],
  ['an orbit eye', [2.2, -1.4, 1.6], {}],
  ['from below', [-0.8, 0.6, -2.5], {}],
  ['near, vertices behind the near plane', [0.3, 0.2, 1.05], { halfExtent: 0.6 }],
  ['gaze beside the body', [2, 2, 2], { gaze: [1.5, -0.5, 0.2] }],
  ['far and small: faces below a pixel', [6, 5, 4], { halfExtent: 3 }],
];

describe('the optimised frame equals the previous implementation pixel for pixel', () => {
  const bodies: (BodyName | 'bumpy')[] = ['cube', 'icosphere', 'torus', 'bunny', 'bumpy'];
  for (const name of bodies)
    it(`${name}: every mode, six eyes, 400×400 and 97×61`, async () => {
      const body = name === 'bumpy' ? bumpyTorus(90, 40) : normalizeBody(await loadBundledBody(name));
      const sb = shadeBody(body);
      for (const [label, eye, extra] of EYES)
        for (const mode of ['wire', 'flat', 'gouraud', 'phong'] as ShadingMode[]) {
          expectSameFrame(sb, options(eye, mode, extra), 400, 400, `${name}, ${label}, ${mode}, 400×400`);
          expectSameFrame(sb, options(eye, mode, extra), 97, 61, `${name}, ${label}, ${mode}, 97×61`);
        }
    });

  it('the options: each back-face test and off, no z-buffer, linear interpolation, specular and distance', async () => {
    const sb = shadeBody(normalizeBody(await loadBundledBody('bunny')));
    const torus = shadeBody(bumpyTorus(60, 24));
    for (const s of [sb, torus])
      for (const eye of [
        [1, 1, 3],
        [0.2, 0.1, 1.1],
      ]) {
        for (const backFaces of ['angle', 'plane', 'projection', 'off'] as const)
          for (const mode of ['flat', 'gouraud', 'phong'] as ShadingMode[])
            expectSameFrame(s, options(eye, mode, { backFaces }), 200, 150, `back faces ${backFaces}, ${mode}, eye ${eye}`);
        for (const mode of ['flat', 'gouraud', 'phong'] as ShadingMode[]) {
          expectSameFrame(s, options(eye, mode, { zBuffer: false }), 200, 150, `no z-buffer, ${mode}`);
          expectSameFrame(s, options(eye, mode, { perspectiveCorrect: false }), 200, 150, `linear, ${mode}`);
          expectSameFrame(s, options(eye, mode, { zBuffer: false, perspectiveCorrect: false }), 120, 90, `neither, ${mode}`);
        }
        const o = options(eye, 'gouraud');
        o.lighting.specular = true;
        o.lighting.distance = true;
        o.lighting.body = [1, 0.6, 0.2];
        expectSameFrame(s, o, 200, 150, 'specular and distance, coloured');
        const p = { ...o, mode: 'phong' as const };
        expectSameFrame(s, p, 200, 150, 'phong, specular and distance, coloured');
      }
  });

  it('the cube seen edge-on (the assignment eye lies in two side planes) and an eye on a face plane', async () => {
    const sb = shadeBody(normalizeBody(await loadBundledBody('cube')));
    for (const eye of [
      [1, 1, 3],
      [1, 0.5, 0.5],
      [3, 0, 0],
    ])
      for (const mode of ['wire', 'flat', 'gouraud'] as ShadingMode[])
        for (const backFaces of ['angle', 'plane', 'projection'] as const)
          expectSameFrame(sb, options(eye, mode, { backFaces }), 64, 64, `cube, eye ${eye}, ${mode}, ${backFaces}`);
  });
});
