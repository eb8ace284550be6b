import { describe, it, expect } from 'vitest';
import { Framebuffer } from '../../../src/raster/framebuffer.ts';
import { rgba, red, green, blue } from '../../../src/raster/color.ts';
import { loadBundledBody } from '../../../src/formats/obj-build.ts';
import { normalizeBody } from '../../../src/geometry/body.ts';
import { viewTransform } from '../../../src/view/transform.ts';
import { makeViewport } from '../../../src/view/viewport.ts';
import { shadeBody, renderScene, type SceneOptions } from '../../../src/shading/render.ts';
import { defaultLighting, illuminate } from '../../../src/shading/illumination.ts';
import { GouraudShader } from '../../../src/shading/shaders.ts';

const BG = rgba(10, 20, 30);
const options = (eye: number[], light: number[], mode: SceneOptions['mode']): SceneOptions => ({
  eye,
  gaze: [0, 0, 0],
  mode,
  lighting: defaultLighting(light, eye),
  backFaces: 'angle',
  zBuffer: true,
  perspectiveCorrect: true,
  halfExtent: 1.8,
  background: BG,
  wireColor: rgba(255, 255, 255),
});

/** Window position (continuous, pixel centres at +0.5) of a scene point, written out by hand: 5.1, 5.9, viewport. */
function project(T: Float64Array, H: number, W: number, scale: number, p: ArrayLike<number>): [number, number] {
  const x = p[0] * T[0] + p[1] * T[4] + p[2] * T[8] + T[12];
  const y = p[0] * T[1] + p[1] * T[5] + p[2] * T[9] + T[13];
  const z = p[0] * T[2] + p[1] * T[6] + p[2] * T[10] + T[14];
  return [W / 2 + (x * H * scale) / z, W / 2 + (y * H * scale) / z];
}
function inTriangle(a: number[], b: number[], c: number[], x: number, y: number, eps: number): boolean {
  const e = (p: number[], q: number[]) => (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
  const area = e(a, b) === 0 ? 0 : (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const s = Math.sign(area);
  return s !== 0 && s * e(a, b) > eps && s * e(b, c) > eps && s * e(c, a) > eps;
}

describe('constant shading (steps 5, 6)', () => {
  it('the cube from a known eye and light: exactly the visible faces, each of the one intensity of (7.7)', async () => {
    const body = normalizeBody(await loadBundledBody('cube'));
    const sb = shadeBody(body);
    const eye = [3, 2, 4],
      light = [4, -1, 5];
    const W = 200;
    const fb = new Framebuffer(W, W, { depth: true });
    const st = renderScene(fb, sb, options(eye, light, 'flat'));
    if (!st.ok) throw new Error(st.error);
    expect(st.drawn).toBe(6); // three sides of two triangles each
    const view = viewTransform(eye, [0, 0, 0]);
    if (!view.ok) throw new Error(view.error);
    const vp = makeViewport(W, W, 1.8);
    // by hand: which faces face the eye, and their intensity 255·0.2 + 255·0.8·(L·N), L from the centre
    const V = body.vertices,
      F = body.faces;
    const expected: { tri: number[][]; I: number }[] = [];
    for (let f = 0; f < 12; f++) {
      const P = [0, 1, 2].map((k) => [V[F[3 * f + k] * 3], V[F[3 * f + k] * 3 + 1], V[F[3 * f + k] * 3 + 2]]);
      const u = P[1].map((c, i) => c - P[0][i]),
        w = P[2].map((c, i) => c - P[0][i]);
      let N = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      N = N.map((c) => c / Math.hypot(...N));
      const C = [0, 1, 2].map((i) => (P[0][i] + P[1][i] + P[2][i]) / 3);
      const toEye = eye.map((c, i) => c - C[i]);
      if (N[0] * toEye[0] + N[1] * toEye[1] + N[2] * toEye[2] <= 0) continue;
      let L = light.map((c, i) => c - C[i]);
      L = L.map((c) => c / Math.hypot(...L));
      const LN = Math.max(0, L[0] * N[0] + L[1] * N[1] + L[2] * N[2]);
      expected.push({ tri: P.map((p) => project(view.T, view.H, W, vp.scale, p)), I: Math.round(255 * 0.2 + 255 * 0.8 * LN) });
    }
    expect(expected.length).toBe(6);
    expect(new Set(expected.map((e) => e.I)).size).toBeGreaterThan(2);
    let checked = 0;
    for (let y = 0; y < W; y++)
      for (let x = 0; x < W; x++) {
        const c = fb.getPixel(x, y);
        const hit = expected.filter((e) => inTriangle(e.tri[0], e.tri[1], e.tri[2], x + 0.5, y + 0.5, 1e-3 * W));
        const onAnyEdge = expected.some((e) => inTriangle(e.tri[0], e.tri[1], e.tri[2], x + 0.5, y + 0.5, -1e-3 * W)) && hit.length === 0;
        if (onAnyEdge) continue; // within a hair of an edge: either side is right
        if (hit.length === 0) expect(c, `background at ${x},${y}`).toBe(BG);
        else {
          expect(hit.length).toBe(1); // a convex body: visible faces do not overlap
          expect([red(c), green(c), blue(c)], `${x},${y}`).toEqual([hit[0].I, hit[0].I, hit[0].I]);
          checked++;
        }
      }
    expect(checked).toBeGreaterThan(W * W * 0.2);
  });
});

describe('Gouraud shading (steps 7–9)', () => {
  it('on the icosphere the intensity at the vertices is (7.7) with the (7.4) normals', async () => {
    const body = normalizeBody(await loadBundledBody('icosphere'));
    const sb = shadeBody(body);
    const eye = [2.5, -1.5, 2],
      light = [3, 1, 4];
    const L = defaultLighting(light, eye);
    const g = new GouraudShader();
    g.begin(sb, L);
    // (7.4) by hand: the mean of the unit normals of the faces around each vertex, normalised
    const n = body.vertexCount,
      sum = new Float64Array(3 * n),
      cnt = new Uint32Array(n);
    for (let f = 0; f < body.faceCount; f++) {
      const [A, B, C] = [body.planes[4 * f], body.planes[4 * f + 1], body.planes[4 * f + 2]];
      const l = Math.hypot(A, B, C);
      for (let k = 0; k < 3; k++) {
        const v = body.faces[3 * f + k];
        sum[3 * v] += A / l;
        sum[3 * v + 1] += B / l;
        sum[3 * v + 2] += C / l;
        cnt[v]++;
      }
    }
    for (let v = 0; v < n; v++) {
      const N = [sum[3 * v] / cnt[v], sum[3 * v + 1] / cnt[v], sum[3 * v + 2] / cnt[v]];
      const ln = Math.hypot(...N);
      const P = [body.vertices[3 * v], body.vertices[3 * v + 1], body.vertices[3 * v + 2]];
      let Lv = light.map((c, i) => c - P[i]);
      Lv = Lv.map((c) => c / Math.hypot(...Lv));
      const I = 255 * 0.2 + 255 * 0.8 * Math.max(0, (Lv[0] * N[0] + Lv[1] * N[1] + Lv[2] * N[2]) / ln);
      for (let ch = 0; ch < 3; ch++) expect(Math.abs(g.intensities[3 * v + ch] - I)).toBeLessThan(1e-9);
    }
    // and the image shows them: the pixel under a visible vertex has about that intensity
    const W = 256,
      fb = new Framebuffer(W, W, { depth: true });
    const st = renderScene(fb, sb, options(eye, light, 'gouraud'));
    if (!st.ok) throw new Error(st.error);
    const view = viewTransform(eye, [0, 0, 0]);
    if (!view.ok) throw new Error(view.error);
    let seen = 0;
    for (let v = 0; v < n; v++) {
      const P = [body.vertices[3 * v], body.vertices[3 * v + 1], body.vertices[3 * v + 2]];
      const N = [sb.vertexNormals[3 * v], sb.vertexNormals[3 * v + 1], sb.vertexNormals[3 * v + 2]];
      const toEye = eye.map((c, i) => c - P[i]);
      if (N[0] * toEye[0] + N[1] * toEye[1] + N[2] * toEye[2] < 0.3 * Math.hypot(...toEye)) continue; // clearly facing the eye
      const [wx, wy] = project(view.T, view.H, W, st.viewport.scale, P);
      const c = fb.getPixel(Math.floor(wx), Math.floor(wy));
      expect(Math.abs(red(c) - g.intensities[3 * v])).toBeLessThan(4);
      seen++;
    }
    expect(seen).toBeGreaterThan(20);
  });
});

describe('the illumination model (7.4)', () => {
  it('ambient + diffuse (7.7), specular (7.9), distance (7.10) and clamping, by hand', () => {
    const out = [0, 0, 0];
    const m = defaultLighting([0, 0, 2], [0, 2, 2]);
    // P at the origin, N = z: L = (0 0 1), L·N = 1
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBeCloseTo(255 * 0.2 + 255 * 0.8, 9);
    // light below the surface: ambient only
    m.light = [0, 0, -2];
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBeCloseTo(51, 9);
    // at 60°: L·N = 1/2
    m.light = [Math.sqrt(3), 0, 1];
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBeCloseTo(51 + 204 * 0.5, 9);
    // specular: L = (0 0 1) so R = (0 0 1); V = (0 1 1)/√2 → R·V = 1/√2
    m.light = [0, 0, 2];
    m.specular = true;
    m.ks = 0.5;
    m.n = 4;
    m.kd = 0.3;
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBeCloseTo(51 + 255 * (0.3 + 0.5 * Math.pow(1 / Math.SQRT2, 4)), 9);
    // distance (7.10): r = 2, k = 1 → I_i / 3
    m.distance = true;
    m.k = 1;
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBeCloseTo(51 + (255 / 3) * (0.3 + 0.5 * 0.25), 9);
    // clamping: a result over 255 is 255
    m.distance = false;
    m.kd = 1;
    m.ks = 1;
    m.ka = 0.5;
    illuminate(out, m, 0, 0, 0, 0, 0, 1);
    expect(out[0]).toBe(255);
    // RGB: the body colour scales k_a and k_d per channel
    const c = defaultLighting([0, 0, 2], [0, 2, 2]);
    c.body = [1, 0.5, 0];
    illuminate(out, c, 0, 0, 0, 0, 0, 1);
    expect(out).toEqual([255, 127.5, 0]);
  });
});

describe('the pipeline: minimax, z-buffer off, perspective switch', () => {
  it('every painted pixel lies in the minimax rectangle; a body outside the image is skipped whole', async () => {
    const sb = shadeBody(normalizeBody(await loadBundledBody('torus')));
    const fb = new Framebuffer(160, 120, { depth: true });
    const st = renderScene(fb, sb, options([2, -2.5, 1.5], [3, 0, 4], 'gouraud'));
    if (!st.ok || !st.minimax) throw new Error('expected a drawn body');
    const r = st.minimax;
    let painted = 0;
    for (let y = 0; y < 120; y++)
      for (let x = 0; x < 160; x++) {
        if (fb.getPixel(x, y) === BG) continue;
        painted++;
        expect(x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1, `${x},${y} outside the rectangle`).toBe(true);
      }
    expect(painted).toBeGreaterThan(500);
    // touches the body on all four sides (it is the body's rectangle, not a loose bound)
    const rowHas = (y: number) => [...Array(160).keys()].some((x) => fb.getPixel(x, y) !== BG);
    const colHas = (x: number) => [...Array(120).keys()].some((y) => fb.getPixel(x, y) !== BG);
    expect(rowHas(r.y0) || rowHas(r.y0 + 1)).toBe(true);
    expect(rowHas(r.y1) || rowHas(r.y1 - 1)).toBe(true);
    expect(colHas(r.x0) || colHas(r.x0 + 1)).toBe(true);
    expect(colHas(r.x1) || colHas(r.x1 - 1)).toBe(true);
    // look 73° away from the body through a narrow view: the rectangle misses the image and
    // nothing is rasterized
    const away = renderScene(fb, sb, { ...options([4, -5, 3], [3, 0, 4], 'gouraud'), gaze: [0, 0, 10], halfExtent: 0.5 });
    if (!away.ok) throw new Error(away.error);
    expect(away.minimax).toBeNull();
    expect(away.pixels).toBe(0);
    expect(fb.countNot(BG)).toBe(0);
    // behind the eye altogether: nothing either
    const behind = renderScene(fb, sb, { ...options([0, -4, 0], [3, 0, 4], 'gouraud'), gaze: [0, -8, 0] });
    if (!behind.ok) throw new Error(behind.error);
    expect(behind.minimax).toBeNull();
    expect(behind.pixels).toBe(0);
  });

  it('without the z-buffer (and without back-face removal) faces are painted in order, so far ones cover near ones', async () => {
    const sb = shadeBody(normalizeBody(await loadBundledBody('torus')));
    const a = new Framebuffer(120, 120, { depth: true }),
      b = new Framebuffer(120, 120, { depth: true });
    const o = { ...options([0.5, -3, 2], [2, -2, 4], 'flat'), backFaces: 'off' as const };
    const withZ = renderScene(a, sb, o),
      noZ = renderScene(b, sb, { ...o, zBuffer: false });
    if (!withZ.ok || !noZ.ok) throw new Error('render failed');
    expect(noZ.drawn).toBe(sb.faces.length / 3);
    let differ = 0;
    for (let i = 0; i < a.color.length; i++) if (a.color[i] !== b.color[i]) differ++;
    expect(differ).toBeGreaterThan(200);
    // with the z-buffer, the depth kept is the smallest: no pixel changes when drawn a second time
    const again = new Framebuffer(120, 120, { depth: true });
    renderScene(again, sb, o);
    expect(Array.from(again.color)).toEqual(Array.from(a.color));
  });

  it('perspective-correct and linear interpolation give (slightly) different Gouraud images', async () => {
    const sb = shadeBody(normalizeBody(await loadBundledBody('cube')));
    const a = new Framebuffer(200, 200, { depth: true }),
      b = new Framebuffer(200, 200, { depth: true });
    const o = options([1.6, 1.1, 1.4], [3, -1, 3], 'gouraud');
    renderScene(a, sb, o);
    renderScene(b, sb, { ...o, perspectiveCorrect: false });
    let differ = 0;
    for (let i = 0; i < a.color.length; i++) if (a.color[i] !== b.color[i]) differ++;
    expect(differ).toBeGreaterThan(100);
    expect(a.countNot(BG)).toBe(b.countNot(BG)); // the same pixels are covered
  });
});
