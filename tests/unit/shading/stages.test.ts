import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba } from '../../../src/raster/color.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody } from '../../../src/geometry/body.ts';
import { shadeBody, renderScene, type SceneOptions } from '../../../src/shading/render.ts';
import { defaultLighting } from '../../../src/shading/illumination.ts';
import { backFaces } from '../../../src/view/backface.ts';
import {
  prefixScene,
  drawOrder,
  chunkSize,
  drawRearStage,
  depthImage,
  faceInfo,
  pickFace,
  REAR_COLOUR,
} from '../../../src/shading/stages.ts';

const BG = rgba(10, 20, 30),
  WHITE = rgba(255, 255, 255);
const options = (eye: number[], mode: SceneOptions['mode'] = 'gouraud'): SceneOptions => ({
  eye,
  gaze: [0, 0, 0],
  mode,
  lighting: defaultLighting([3, 4, 5], eye),
  backFaces: 'angle',
  zBuffer: true,
  perspectiveCorrect: true,
  halfExtent: 1.8,
  background: BG,
  wireColor: WHITE,
});
const EYE = [2.2, 1.4, 2.6];
const frame = async (name: 'bunny' | 'cube' | 'icosphere') => {
  const scene = shadeBody(normalizeBody(await loadBundledBody(name)));
  const fb = new Framebuffer(96, 96, { depth: true });
  const st = renderScene(fb, scene, options(EYE));
  if (!st.ok) throw new Error(st.error);
  return { scene, fb, st, visible: st.visible.slice() };
};

describe('the stages of a lab 7 frame', () => {
  it('drawing the first k faces: all of them is the frame itself, none is the background, the count grows pixel by pixel', async () => {
    const { scene, fb, visible } = await frame('bunny');
    const order = drawOrder(visible);
    expect(order.length).toBe(visible.reduce((a, v) => a + v, 0));
    const part = new Framebuffer(96, 96, { depth: true });
    renderScene(part, prefixScene(scene, order[order.length - 1] + 1), options(EYE));
    expect(Buffer.compare(Buffer.from(part.bytes), Buffer.from(fb.bytes))).toBe(0);
    const none = renderScene(part, prefixScene(scene, 0), options(EYE));
    expect(none.ok && none.pixels).toBe(0);
    const bg = new Framebuffer(96, 96);
    bg.clear(BG);
    expect(Buffer.compare(Buffer.from(part.bytes), Buffer.from(bg.bytes))).toBe(0);
    let last = -1;
    for (const j of [1, 100, 500, order.length]) {
      const s = renderScene(part, prefixScene(scene, order[j - 1] + 1), options(EYE));
      if (!s.ok) throw new Error();
      expect(s.drawn).toBe(j); // exactly the first j visible triangles
      expect(s.pixels).toBeGreaterThanOrEqual(last);
      last = s.pixels;
    }
  });
  it('chunks keep the steps at most 200', () => {
    expect(chunkSize(10)).toBe(1);
    expect(chunkSize(200)).toBe(1);
    expect(chunkSize(201)).toBe(2);
    for (const n of [1837, 3674, 235136]) expect(Math.ceil(n / chunkSize(n))).toBeLessThanOrEqual(200);
  });
  it('faceInfo: each test value agrees with the three back-face tests, and the intensity is (7.7)', async () => {
    const { scene, st } = await frame('bunny');
    if (!st.ok) throw new Error();
    const o = options(EYE);
    const m = scene.faces.length / 3;
    for (const test of ['angle', 'plane', 'projection'] as const) {
      const out = new Uint8Array(m);
      backFaces(scene.vertices, scene.faces, scene.planes, EYE, st.T, st.H, test, out);
      let agree = 0;
      for (let f = 0; f < m; f++) if (faceInfo(scene, o, st.T, st.H, f).visible[test] === (out[f] === 1)) agree++;
      expect([test, agree]).toEqual([test, m]);
    }
    const f = faceInfo(scene, o, st.T, st.H, 7);
    expect(Math.hypot(...f.normal)).toBeCloseTo(1, 12);
    expect(Math.hypot(...f.L)).toBeCloseTo(1, 12);
    const L = o.lighting;
    expect(f.intensity).toBeCloseTo(Math.min(255, L.Ia * L.ka + L.Ii * L.kd * Math.max(0, f.LN)), 9);
  });
  it('the rear stage draws rear faces in their colour under the front ones; the depth image is white nearest, black where no face is', async () => {
    const { scene, fb, st, visible } = await frame('icosphere');
    if (!st.ok) throw new Error();
    const img = new Framebuffer(96, 96);
    const range = depthImage(fb, img)!;
    expect(range[0]).toBeLessThan(range[1]);
    const greys = new Set<number>();
    for (let y = 0; y < 96; y++) for (let x = 0; x < 96; x++) greys.add(img.getPixel(x, y));
    expect(greys.has(rgba(0, 0, 0))).toBe(true); // the corners: no face
    expect(greys.has(rgba(255, 255, 255))).toBe(true); // the nearest depth
    expect(img.getPixel(0, 0)).toBe(rgba(0, 0, 0));
    const wire = new Framebuffer(96, 96);
    drawRearStage(wire, scene, st.T, st.H, st.viewport, visible, BG, WHITE);
    const colours = new Map<number, number>();
    for (let y = 0; y < 96; y++) for (let x = 0; x < 96; x++) colours.set(wire.getPixel(x, y), (colours.get(wire.getPixel(x, y)) ?? 0) + 1);
    expect(colours.get(REAR_COLOUR) ?? 0).toBeGreaterThan(20);
    expect(colours.get(WHITE) ?? 0).toBeGreaterThan(20);
    // with no rear faces there is no rear colour
    drawRearStage(wire, scene, st.T, st.H, st.viewport, new Uint8Array(visible.length).fill(1), BG, WHITE);
    let rear = 0;
    for (let y = 0; y < 96; y++) for (let x = 0; x < 96; x++) if (wire.getPixel(x, y) === REAR_COLOUR) rear++;
    expect(rear).toBe(0);
  });
  it('pickFace: the face at the image centre is a visible one that contains it; a corner has none', async () => {
    const { scene, st, visible } = await frame('icosphere');
    if (!st.ok) throw new Error();
    const order = drawOrder(visible);
    const f = pickFace(scene, st.T, st.H, st.viewport, order, 47.5, 47.5);
    expect(f).toBeGreaterThanOrEqual(0);
    expect(visible[f]).toBe(1);
    expect(faceInfo(scene, options(EYE), st.T, st.H, f).cos).toBeGreaterThan(0);
    expect(pickFace(scene, st.T, st.H, st.viewport, order, 0, 0)).toBe(-1);
    // among all faces the nearest wins: the same face as among the visible ones
    const all = Uint32Array.from({ length: visible.length }, (_, i) => i);
    expect(pickFace(scene, st.T, st.H, st.viewport, all, 47.5, 47.5)).toBe(f);
  });
});
