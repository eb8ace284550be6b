// #/body's drawing (src/view/ortho.ts): the assignment's z = 0 drawing (x right, y up, seen from
// above), and the view from a direction with the scene's z up, in which a body opened y-up and
// turned z-up stands on its up axis; the scale stays while the view turns.
import { describe, it, expect } from 'vitest';
import { createBody } from '../../../src/geometry/body.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { withUpAxis } from '../../../src/geometry/up-axis.ts';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { drawOrthographic, orthoProjection, orthoPixel, orthoViewport, eyeBasis, EDGE } from '../../../src/view/ortho.ts';
import { pixelX, pixelY } from '../../../src/view/viewport.ts';
import { schema } from '../../../src/labs/body/params.ts';
import { AXIS_EYE, keyTurn } from '../../../src/labs/body/view-control.ts';
import { orbitEye } from '../../../src/view/orbit.ts';

// a tall box 0.2 × 1 × 0.2 along y, as an OBJ file's y-up model is written
const TALL_Y_UP = createBody(
  {
    vertices: Float64Array.from([0, 0, 0, 0.2, 0, 0, 0.2, 0, 0.2, 0, 0, 0.2, 0, 1, 0, 0.2, 1, 0, 0.2, 1, 0.2, 0, 1, 0.2]),
    faces: Uint32Array.from([0, 1, 2, 0, 2, 3, 4, 7, 6, 4, 6, 5, 0, 4, 5, 0, 5, 1, 1, 5, 6, 1, 6, 2, 2, 6, 7, 2, 7, 3, 3, 7, 4, 3, 4, 0]),
  },
  'tall',
);

/** Width and height of the drawn edges' pixels. */
function extent(fb: Framebuffer): { w: number; h: number } {
  let x0 = Infinity,
    x1 = -1,
    y0 = Infinity,
    y1 = -1;
  for (let y = 0; y < fb.height; y++)
    for (let x = 0; x < fb.width; x++)
      if (fb.getPixel(x, y) === EDGE) {
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y);
      }
  return { w: x1 - x0 + 1, h: y1 - y0 + 1 };
}

const draw = (b: ReturnType<typeof withUpAxis>, view: Parameters<typeof orthoProjection>[1]) => {
  const fb = new Framebuffer(200, 200);
  drawOrthographic(fb, b, orthoProjection(b, view, 200, 200), [...b.centre], 'inside');
  return extent(fb);
};

describe('#/body: the drawing', () => {
  it('with z = 0 maps a point to (x, y) about the centre exactly as the assignment’s drawing', async () => {
    const cube = await loadBundledBody('cube');
    const m = orthoProjection(cube, 'z', 420, 420);
    const vp = orthoViewport(cube, 'z', 420, 420);
    for (const q of [
      [0, 0, 0],
      [1, 0.25, 0.75],
    ])
      expect(orthoPixel(m, q)).toEqual([pixelX(vp, q[0] - 0.5), pixelY(vp, q[1] - 0.5)]);
  });

  it('by default (the eye view) shows a y-up file standing: taller than wide; with z = 0 it is seen from above', () => {
    expect(schema.drop.default).toBe('eye');
    const turned = withUpAxis(TALL_Y_UP, 'y'); // what the body source hands over for an opened file
    const standing = draw(turned, schema.eye.default);
    expect(standing.h).toBeGreaterThan(2.5 * standing.w);
    const above = draw(turned, 'z');
    expect(Math.abs(above.h - above.w)).toBeLessThanOrEqual(1); // the 0.2 × 0.2 foot print
  });

  it('keeps z up on screen from every direction, and right and up perpendicular unit vectors', () => {
    for (const e of [[1, -2, 1], [-3, 0.5, -2], [0, 0, 1], AXIS_EYE.z, AXIS_EYE.x, AXIS_EYE.y]) {
      const b = eyeBasis(e)!;
      expect(Math.hypot(...b.right)).toBeCloseTo(1, 12);
      expect(Math.hypot(...b.up)).toBeCloseTo(1, 12);
      expect(b.right[0] * b.up[0] + b.right[1] * b.up[1] + b.right[2] * b.up[2]).toBeCloseTo(0, 12);
      expect(b.right[2]).toBe(0);
      expect(b.up[2]).toBeGreaterThanOrEqual(0);
    }
    expect(eyeBasis([0, 0, 0])).toBeNull();
    // the axis drawings' own directions give their drawings: right and up as (x, y), (x, z), (y, z)
    expect(eyeBasis(AXIS_EYE.z)!.right).toEqual([1, 0, 0]);
    expect(eyeBasis(AXIS_EYE.y)!.right).toEqual([1, 0, 0]);
    expect(eyeBasis(AXIS_EYE.x)!.right.map((x) => x + 0)).toEqual([0, 1, 0]);
  });

  it('turns without changing the scale (the bounding sphere fills the view), and the keys turn as #/projection’s', async () => {
    const bunny = await loadBundledBody('bunny');
    const a = orthoProjection(bunny, [1, -2, 1], 420, 420).vp.scale;
    expect(orthoProjection(bunny, [-5, 1, 0.3], 420, 420).vp.scale).toBe(a);
    expect(keyTurn([1, -2, 1], 1, 0)).toEqual(orbitEye([1, -2, 1], [0, 0, 0], (5 * Math.PI) / 180, 0).map((x) => Number(x.toPrecision(6))));
    expect(keyTurn([1, -2, 1], 0, -10)).toEqual(
      orbitEye([1, -2, 1], [0, 0, 0], 0, (-15 * Math.PI) / 180).map((x) => Number(x.toPrecision(6))),
    );
  });
});
