// The baseline of the lab 7 frame benchmark: a lean flat-shaded pipeline, written as plainly and
// as fast as it goes. The same view transformation T and perspective (5.9) and the same viewport as
// renderScene; back faces culled by the winding of the projected triangle; edge functions
// evaluated at pixel centres over the triangle's bounding box; a z-buffer (screen-linear 1/z);
// one Lambert colour per face. No clipping (a face with a vertex at or behind the near plane is
// skipped), no statistics, no fill rule for shared edges: only what a frame cannot do without.
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { rgba } from '../src/raster/color.ts';
import { viewTransform } from '../src/view/transform.ts';
import { nearPlane } from '../src/view/project.ts';
import { makeViewport } from '../src/view/viewport.ts';

export interface LeanBody {
  vertices: Float64Array;
  faces: Uint32Array;
  /** Unit face normals, 3 per face. */
  faceNormals: Float64Array;
}

let sx = new Float64Array(0),
  sy = new Float64Array(0),
  siz = new Float64Array(0);

/** One frame; returns the number of faces drawn. */
export function leanFlatFrame(
  fb: Framebuffer,
  body: LeanBody,
  eye: ArrayLike<number>,
  gaze: ArrayLike<number>,
  light: ArrayLike<number>,
  halfExtent: number,
): number {
  const view = viewTransform(eye, gaze);
  if (!view.ok) return 0;
  const T = view.T,
    H = view.H;
  const W = fb.width,
    Hp = fb.height;
  const vp = makeViewport(W, Hp, halfExtent);
  const k = H * vp.scale,
    cx = W / 2,
    cy = Hp / 2,
    near = nearPlane(H);
  const v = body.vertices,
    n = v.length / 3;
  if (sx.length < n) {
    sx = new Float64Array(n);
    sy = new Float64Array(n);
    siz = new Float64Array(n);
  }
  for (let i = 0; i < n; i++) {
    const x = v[3 * i],
      y = v[3 * i + 1],
      z = v[3 * i + 2];
    const xo = x * T[0] + y * T[4] + z * T[8] + T[12];
    const yo = x * T[1] + y * T[5] + z * T[9] + T[13];
    const zo = x * T[2] + y * T[6] + z * T[10] + T[14];
    sx[i] = cx + (k * xo) / zo;
    sy[i] = cy + (k * yo) / zo;
    siz[i] = zo > near ? 1 / zo : -1;
  }
  // light direction, for one Lambert colour per face
  let lx = light[0],
    ly = light[1],
    lz = light[2];
  const ll = Math.sqrt(lx * lx + ly * ly + lz * lz) || 1;
  lx /= ll;
  ly /= ll;
  lz /= ll;
  fb.color.fill(0);
  const depth = fb.depth!;
  depth.fill(0); // 1/z: larger is nearer, 0 is infinitely far
  const color = fb.color,
    f = body.faces,
    fn = body.faceNormals;
  const m = f.length / 3;
  let drawn = 0;
  for (let t = 0; t < m; t++) {
    const a = f[3 * t],
      b = f[3 * t + 1],
      c = f[3 * t + 2];
    const wa = siz[a],
      wb = siz[b],
      wc = siz[c];
    if (wa < 0 || wb < 0 || wc < 0) continue;
    const x0 = sx[a],
      y0 = sy[a],
      x1 = sx[b],
      y1 = sy[b],
      x2 = sx[c],
      y2 = sy[c];
    const area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (!(area > 0)) continue; // clockwise in the y-up window: a back face
    let xmin = Math.ceil(Math.min(x0, x1, x2) - 0.5),
      xmax = Math.floor(Math.max(x0, x1, x2) - 0.5);
    let ymin = Math.ceil(Math.min(y0, y1, y2) - 0.5),
      ymax = Math.floor(Math.max(y0, y1, y2) - 0.5);
    if (xmin < 0) xmin = 0;
    if (ymin < 0) ymin = 0;
    if (xmax > W - 1) xmax = W - 1;
    if (ymax > Hp - 1) ymax = Hp - 1;
    drawn++;
    if (xmin > xmax || ymin > ymax) continue;
    const d = Math.max(0, fn[3 * t] * lx + fn[3 * t + 1] * ly + fn[3 * t + 2] * lz);
    const g = Math.round(51 + 204 * d);
    const col = rgba(g, g, g);
    const inv = 1 / area;
    for (let y = ymin; y <= ymax; y++) {
      const py = y + 0.5;
      let px = xmin + 0.5;
      let row = (Hp - 1 - y) * W + xmin;
      for (let x = xmin; x <= xmax; x++, px++, row++) {
        const e0 = (x2 - x1) * (py - y1) - (y2 - y1) * (px - x1);
        const e1 = (x0 - x2) * (py - y2) - (y0 - y2) * (px - x2);
        const e2 = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0);
        if (e0 < 0 || e1 < 0 || e2 < 0) continue;
        const iz = (e0 * wa + e1 * wb + e2 * wc) * inv;
        if (iz <= depth[row]) continue;
        depth[row] = iz;
        color[row] = col;
      }
    }
  }
  return drawn;
}

// As renderScene (src/shading/render.ts) does for its loops: thirty frames of a small made-up
// body first, so that V8 compiles the frame with type feedback for every part of it; otherwise
// the loops compiled in the middle of the first big frame deoptimise after the loop at every
// frame, and the baseline would be slower than it needs to be.
{
  const body: LeanBody = {
    vertices: Float64Array.of(0, 0, 0.5, 0.5, 0, 0, 0, 0.5, 0, -0.3, -0.3, -0.3),
    faces: Uint32Array.of(0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2),
    faceNormals: Float64Array.of(0, 0, 1, -1, 0, 0, 0, -1, 0, 0.6, 0.6, 0.5),
  };
  const fb = new Framebuffer(16, 16, { depth: true });
  for (let i = 0; i < 30; i++) leanFlatFrame(fb, body, [0.4 + i / 10, 0.3, 2.5], [0, 0, 0], [1, 1.5, 3], 1);
}
