// The course's big models (dragon 50 000 faces, skull 51 411, temple 58 931) are not in the repo,
// so the lab 7 frame benchmark uses a body like them made here: a closed, consistently wound torus
// of 50 000 triangles (250 × 100 quads) whose surface is made bumpy by a fixed sum of sines, so
// that faces face every way and most cover a pixel or less at the page's 400 × 400.
import { createBody, normalizeBody, type Body } from '../src/geometry/body.ts';

export function noisyTorus(nu = 250, nv = 100, R = 1, r = 0.4): Body {
  const vertices = new Float64Array(3 * nu * nv);
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const u = (2 * Math.PI * i) / nu,
        v = (2 * Math.PI * j) / nv;
      const bump = 1 + 0.12 * Math.sin(7 * u + 3 * v) + 0.06 * Math.sin(23 * u - 11 * v) + 0.03 * Math.sin(61 * u + 29 * v);
      const rr = r * bump;
      const o = 3 * (i * nv + j);
      vertices[o] = (R + rr * Math.cos(v)) * Math.cos(u);
      vertices[o + 1] = (R + rr * Math.cos(v)) * Math.sin(u);
      vertices[o + 2] = rr * Math.sin(v);
    }
  const faces = new Uint32Array(6 * nu * nv);
  let k = 0;
  const at = (i: number, j: number) => (i % nu) * nv + (j % nv);
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const a = at(i, j),
        b = at(i + 1, j),
        c = at(i + 1, j + 1),
        d = at(i, j + 1);
      // counter-clockwise seen from outside (∂/∂u × ∂/∂v points out of the tube)
      faces.set([a, b, c, a, c, d], k);
      k += 6;
    }
  const body = normalizeBody(createBody({ vertices, faces }, `noisy torus`));
  return body;
}
