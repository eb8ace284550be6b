// The up axis of a body. The assignment's eye system is z-up (lab 5: the view-up vector is
// (0, 0, 1)); most OBJ files, the course's own models among them, are y-up. A y-up body is
// turned to z-up by a rotation of +90° about x, (x, y, z) → (x, −z, y): a proper rotation, so
// handedness, winding and outward normals are kept. Every number is moved, none is computed
// (a negation and a swap), so the turned body's planes and box are exact.
import type { Body } from './body.ts';

export type UpAxis = 'z' | 'y';
/** The choices, the assignment's first. */
export const UP_AXES: readonly UpAxis[] = ['z', 'y'];

/** (x, y, z) → (x, −z, y) for every point of a flat xyz array, into a new array. */
export function yUpToZUp(xyz: ArrayLike<number>): Float64Array {
  const out = new Float64Array(xyz.length);
  for (let i = 0; i + 2 < xyz.length; i += 3) {
    out[i] = xyz[i];
    out[i + 1] = -xyz[i + 2] + 0;
    out[i + 2] = xyz[i + 1];
  }
  return out;
}

/**
 * The body with `up` as its up axis, in the z-up eye system: the body itself for 'z', a new body
 * turned by +90° about x for 'y' (faces and edges shared with the input, which is unchanged).
 */
export function withUpAxis(body: Body, up: UpAxis): Body {
  if (up === 'z') return body;
  const turn = (v: readonly number[]): [number, number, number] => [v[0], -v[2] + 0, v[1]];
  const planes = new Float64Array(body.planes.length);
  for (let f = 0; f < planes.length; f += 4) {
    // n · v is unchanged by a rotation of both: (A, B, C) turns as a point does, D stays
    planes[f] = body.planes[f];
    planes[f + 1] = -body.planes[f + 2] + 0;
    planes[f + 2] = body.planes[f + 1];
    planes[f + 3] = body.planes[f + 3];
  }
  return {
    ...body,
    vertices: yUpToZUp(body.vertices),
    planes,
    // the box turns too: y' = −z spans [−max z, −min z]
    min: [body.min[0], -body.max[2] + 0, body.min[1]],
    max: [body.max[0], -body.min[2] + 0, body.max[1]],
    centre: turn(body.centre),
    size: [body.size[0], body.size[2], body.size[1]],
  };
}

/** 'y' or 'z' (also '+y', '+z', any case), else null. */
export function parseUpAxis(text: string): UpAxis | null {
  const t = text.trim().toLowerCase().replace(/^\+/, '');
  return t === 'y' || t === 'z' ? t : null;
}
