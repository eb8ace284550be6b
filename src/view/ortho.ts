// Step 3 of 4.10: the body drawn with one coordinate set to 0 (z = 0 by default), scaled to fit,
// as a wireframe of our Bresenham lines through the shared viewport; the test point marked.
import type { Body } from '../geometry/body.ts';
import type { Verdict } from '../geometry/inside.ts';
import type { Framebuffer } from '../raster/framebuffer.ts';
import { drawLine } from '../raster/line.ts';
import { rgba } from '../raster/color.ts';
import { makeViewport, pixelX, pixelY, type Viewport } from './viewport.ts';

export type DropAxis = 'x' | 'y' | 'z';

export const BACKGROUND = rgba(255, 255, 255);
export const EDGE = rgba(36, 88, 198);
export const MARK: Record<Verdict, number> = { inside: rgba(27, 127, 59), outside: rgba(179, 38, 30), surface: rgba(214, 120, 0) };

/** The two kept coordinates for a dropped axis: z → (x, y), y → (x, z), x → (y, z). */
const kept = (axis: DropAxis): [number, number] => (axis === 'z' ? [0, 1] : axis === 'y' ? [0, 2] : [1, 2]);

/** Plane units = scene units about the body's centre; the body's larger kept side fills 90 %. */
export function orthoViewport(body: Body, axis: DropAxis, width: number, height: number): Viewport {
  const [a, b] = kept(axis);
  const half = Math.max(body.size[a], body.size[b]) / 2 / 0.9;
  return makeViewport(width, height, half > 0 ? half : 1);
}

export function drawOrthographic(
  fb: Framebuffer,
  body: Body,
  axis: DropAxis,
  vp: Viewport,
  point: readonly number[],
  verdict: Verdict,
): void {
  fb.clear(BACKGROUND);
  const [a, b] = kept(axis);
  const ca = body.centre[a],
    cb = body.centre[b];
  const v = body.vertices,
    E = body.edges;
  for (let e = 0; e < E.length; e += 2) {
    const i = E[e] * 3,
      j = E[e + 1] * 3;
    drawLine(fb, pixelX(vp, v[i + a] - ca), pixelY(vp, v[i + b] - cb), pixelX(vp, v[j + a] - ca), pixelY(vp, v[j + b] - cb), EDGE);
  }
  // the test point: a cross of 2 × 11 pixels and a ring around it
  const px = Math.round(pixelX(vp, point[a] - ca)),
    py = Math.round(pixelY(vp, point[b] - cb));
  const c = MARK[verdict];
  for (let d = -5; d <= 5; d++) {
    fb.setPixel(px + d, py, c);
    fb.setPixel(px, py + d, c);
    fb.setPixel(px + d, py + 1, c);
    fb.setPixel(px + 1, py + d, c);
  }
  for (let t = 0; t < 64; t++) {
    const ang = (t / 64) * 2 * Math.PI;
    fb.setPixel(Math.round(px + 8 * Math.cos(ang)), Math.round(py + 8 * Math.sin(ang)), c);
  }
}
