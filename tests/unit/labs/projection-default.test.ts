// Lab 5: at the page's defaults (the assignment's eye O = (1 1 3), G = origin, the default plane
// half-width) the assignment's example is seen whole: the scene polygon, the cube of 4.6 as it is
// (kocka.obj, [0, 1]³) and every bundled body normalised into [−1, 1] (7.2) project inside the view.
import { describe, it, expect } from 'vitest';
import { schema, VIEW_WIDTH, VIEW_HEIGHT } from '../../../src/labs/projection/page.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { projectScenePoints } from '../../../src/view/project.ts';
import { makeViewport, toPixel } from '../../../src/view/viewport.ts';
import { BODY_NAMES } from '../../../src/geometry/bodies.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody } from '../../../src/geometry/body.ts';

const pointsOf = (flat: ArrayLike<number>) =>
  Array.from({ length: flat.length / 3 }, (_, i) => [flat[i * 3], flat[i * 3 + 1], flat[i * 3 + 2]]);

describe('#/projection defaults', () => {
  it("the assignment's eye and gaze", () => {
    expect(schema.eye.default).toEqual([1, 1, 3]);
    expect(schema.gaze.default).toEqual([0, 0, 0]);
  });
  it('the polygon, kocka.obj and every normalised body are inside the view, a few pixels from its edge', async () => {
    const v = viewTransform(schema.eye.default, schema.gaze.default);
    if (!v.ok) throw new Error(v.error);
    const vp = makeViewport(VIEW_WIDTH, VIEW_HEIGHT, schema.extent.default);
    const shapes: [string, number[][]][] = [
      ['the scene polygon', pointsOf(schema.poly.default)],
      ['kocka.obj as it is', pointsOf((await loadBundledBody('cube')).vertices)],
    ];
    for (const n of BODY_NAMES) shapes.push([`${n}, normalised`, pointsOf(normalizeBody(await loadBundledBody(n)).vertices)]);
    const axes = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ];
    for (const [name, pts] of shapes) {
      for (const q of projectScenePoints([...pts, ...axes], v.T, v.H, schema.eye.default)) {
        expect(q, name).not.toBeNull();
        const [x, y] = toPixel(vp, q![0], q![1]);
        expect(x, name).toBeGreaterThanOrEqual(4);
        expect(x, name).toBeLessThanOrEqual(VIEW_WIDTH - 5);
        expect(y, name).toBeGreaterThanOrEqual(4);
        expect(y, name).toBeLessThanOrEqual(VIEW_HEIGHT - 5);
      }
    }
  });
});
