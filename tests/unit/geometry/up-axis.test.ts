import { describe, it, expect } from 'vitest';
import { yUpToZUp, withUpAxis } from '../../../src/geometry/up-axis.ts';
import { createBody } from '../../../src/geometry/body.ts';
import { pointInBody } from '../../../src/geometry/inside.ts';
import { parseObj } from '../../../src/formats/obj.ts';
import { TALL_BOX_Y_UP_OBJ } from '../../test-utils.ts';

const box = () => {
  const r = parseObj(TALL_BOX_Y_UP_OBJ);
  if (!r.ok) throw new Error(r.error);
  return createBody(r.mesh, 'tall');
};

describe('the up axis', () => {
  it('turns y-up to z-up by +90° about x: (x, y, z) → (x, −z, y)', () => {
    expect([...yUpToZUp([1, 2, 3, -4, 5, 0])]).toEqual([1, -3, 2, -4, 0, 5]);
    expect(Object.is(yUpToZUp([0, 0, 0])[1], -0)).toBe(false);
  });

  it('is a rotation: right-handed (det +1), so +y goes to +z and +z to −y', () => {
    const [ex, ey, ez] = [yUpToZUp([1, 0, 0]), yUpToZUp([0, 1, 0]), yUpToZUp([0, 0, 1])];
    expect([...ey]).toEqual([0, 0, 1]);
    expect([...ez]).toEqual([0, -1, 0]);
    const det = ex[0] * (ey[1] * ez[2] - ey[2] * ez[1]) - ex[1] * (ey[0] * ez[2] - ey[2] * ez[0]) + ex[2] * (ey[0] * ez[1] - ey[1] * ez[0]);
    expect(det).toBe(1);
  });

  it("'z' keeps the body as it is", () => {
    const b = box();
    expect(withUpAxis(b, 'z')).toBe(b);
  });

  it("'y' stands a y-up box upright: tall along z, with the box, planes and normals of the turned body", () => {
    const b = box();
    expect(b.size).toEqual([0.2, 1, 0.2]);
    const t = withUpAxis(b, 'y');
    expect(t.size).toEqual([0.2, 0.2, 1]);
    expect(t.min).toEqual([0, -0.2, 0]);
    expect(t.max).toEqual([0.2, 0, 1]);
    expect(t.centre).toEqual([0.1, -0.1, 0.5]);
    // the turned body equals the body built from the turned vertices: same planes (outward), winding kept
    const rebuilt = createBody({ vertices: yUpToZUp(b.vertices), faces: b.faces }, 'tall');
    expect(rebuilt.flipped).toBe(b.flipped);
    expect(rebuilt.consistent && rebuilt.closed && rebuilt.convex).toBe(true);
    for (let i = 0; i < t.planes.length; i++) expect(t.planes[i]).toBeCloseTo(rebuilt.planes[i], 12);
    expect([...t.faces]).toEqual([...rebuilt.faces]);
    expect(t.volume).toBeCloseTo(rebuilt.volume, 12);
    expect(t.volume).toBeGreaterThan(0);
    // the input is unchanged
    expect(b.size).toEqual([0.2, 1, 0.2]);
    expect([...b.vertices.subarray(12, 15)]).toEqual([0, 1, 0]);
  });

  it('the point test agrees after the turn', () => {
    const t = withUpAxis(box(), 'y');
    expect(pointInBody(t, [0.1, -0.1, 0.9]).verdict).toBe('inside');
    expect(pointInBody(t, [0.1, 0.9, 0.1]).verdict).toBe('outside');
  });
});
