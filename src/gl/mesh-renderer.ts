// The WebGL path of lab 7 ("the code which uses OpenGL functions", assignment 7.6 step 1): the same
// body, eye, light and viewport drawn with gl-matrix lookAt + perspective, GL's own clipping,
// back-face culling (the projected orientation test) and depth test, and shaders that compute the
// same illumination (src/gl/mesh-shaders.ts). Its image is read back and compared with ours.
import { disposeGlView, type GlView } from './glview.ts';
import { MESH_VERTEX_SHADER, MESH_FRAGMENT_SHADER, withIlluminate } from './mesh-shaders.ts';
import { createRenderer, linkProgram, type GlProgram, type GlResult, type Renderer, type VertexArray } from './program.ts';
import type { SceneBody, SceneOptions } from '../shading/render.ts';
import { glMatrices } from '../view/gl-matrices.ts';
import { makeViewport } from '../view/viewport.ts';
import { eyeDistance, viewTransform } from '../view/transform.ts';
import { NO_EDGE } from '../geometry/body-shape.ts';
import { red, green, blue } from '../raster/color.ts';

const MODE = { wire: 0, flat: 1, gouraud: 2, phong: 3 } as const;
const UNIFORMS = [
  'u_view',
  'u_proj',
  'u_mode',
  'u_size',
  'u_wire',
  'u_light',
  'u_eye',
  'u_Ia',
  'u_ka',
  'u_Ii',
  'u_kd',
  'u_ks',
  'u_n',
  'u_k',
  'u_specular',
  'u_distance',
  'u_body',
  'u_lightColor',
] as const;
type Attribute = 'a_pos' | 'a_vn' | 'a_fn' | 'a_fc';

export class MeshRenderer implements Renderer {
  private program: GlProgram<Attribute, (typeof UNIFORMS)[number]>;
  private mesh: VertexArray<Attribute>;
  private count = 0;
  private body: SceneBody | null = null;
  private lines = new Uint32Array(0);

  constructor(readonly view: GlView) {
    this.program = linkProgram(view.gl, {
      vertex: withIlluminate(MESH_VERTEX_SHADER),
      fragment: withIlluminate(MESH_FRAGMENT_SHADER),
      attributes: ['a_pos', 'a_vn', 'a_fn', 'a_fc'],
      uniforms: UNIFORMS,
    });
    this.mesh = this.program.vertexArray();
  }

  /** Uploads the body as unindexed triangles (face order kept): position, vertex normal, face normal and centre per corner. */
  setBody(body: SceneBody): void {
    const m = body.faces.length / 3;
    const pos = new Float32Array(9 * m),
      vn = new Float32Array(9 * m),
      fn = new Float32Array(9 * m),
      fc = new Float32Array(9 * m);
    for (let f = 0; f < m; f++)
      for (let k = 0; k < 3; k++) {
        const v = body.faces[3 * f + k],
          o = 9 * f + 3 * k;
        for (let c = 0; c < 3; c++) {
          pos[o + c] = body.vertices[3 * v + c];
          vn[o + c] = body.vertexNormals[3 * v + c];
          fn[o + c] = body.faceNormals[3 * f + c];
          fc[o + c] = body.faceCentres[3 * f + c];
        }
      }
    this.mesh.attribute('a_pos', 3, pos);
    this.mesh.attribute('a_vn', 3, vn);
    this.mesh.attribute('a_fn', 3, fn);
    this.mesh.attribute('a_fc', 3, fc);
    this.count = 3 * m;
    this.body = body;
    if (this.lines.length < body.body.edges.length) this.lines = new Uint32Array(body.body.edges.length);
  }

  /**
   * Draws the scene of `o`. `visible` (1 per face) is needed in wireframe mode only, where GL has
   * no culling of lines: the edges of the visible faces are drawn once each, as src/view/wireframe.ts does.
   */
  render(o: SceneOptions, visible?: Uint8Array): { ok: true } | { ok: false; error: string } {
    const { gl, width, height } = this.view,
      body = this.body;
    if (!body) return { ok: false, error: 'no body' };
    const H = eyeDistance(o.eye, o.gaze);
    const vt = viewTransform(o.eye, o.gaze);
    if (!(H > 0) || !vt.ok) return { ok: false, error: vt.ok ? 'the eye is at the gaze' : vt.error };
    // lookAt with the up of our T (viewUp, also for an eye straight above or below the gaze);
    // far = H + 100, so the depth buffer's precision is spent near the scene
    const m = glMatrices(o.eye, o.gaze, H, makeViewport(width, height, o.halfExtent), H + 100);
    gl.viewport(0, 0, width, height);
    const bg = o.background;
    gl.clearColor(red(bg) / 255, green(bg) / 255, blue(bg) / 255, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    this.program.use();
    const u = this.program.u,
      L = o.lighting;
    gl.uniformMatrix4fv(u.u_view, false, m.view);
    gl.uniformMatrix4fv(u.u_proj, false, m.proj);
    gl.uniform1i(u.u_mode, MODE[o.mode]);
    gl.uniform2f(u.u_size, width, height);
    gl.uniform3f(u.u_wire, red(o.wireColor), green(o.wireColor), blue(o.wireColor));
    gl.uniform3f(u.u_light, L.light[0], L.light[1], L.light[2]);
    gl.uniform3f(u.u_eye, o.eye[0], o.eye[1], o.eye[2]);
    gl.uniform1f(u.u_Ia, L.Ia);
    gl.uniform1f(u.u_ka, L.ka);
    gl.uniform1f(u.u_Ii, L.Ii);
    gl.uniform1f(u.u_kd, L.kd);
    gl.uniform1f(u.u_ks, L.ks);
    gl.uniform1f(u.u_n, L.n);
    gl.uniform1f(u.u_k, L.k);
    gl.uniform1i(u.u_specular, L.specular ? 1 : 0);
    gl.uniform1i(u.u_distance, L.distance ? 1 : 0);
    gl.uniform3f(u.u_body, L.body[0], L.body[1], L.body[2]);
    gl.uniform3f(u.u_lightColor, L.lightColor[0], L.lightColor[1], L.lightColor[2]);
    this.mesh.bind();
    if (o.mode === 'wire') {
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.CULL_FACE);
      const n = this.edgeIndices(visible);
      this.mesh.indices(this.lines.subarray(0, n), gl.DYNAMIC_DRAW);
      this.mesh.bind();
      gl.drawElements(gl.LINES, n, gl.UNSIGNED_INT, 0);
    } else {
      if (o.zBuffer) {
        gl.enable(gl.DEPTH_TEST);
        gl.depthFunc(gl.LESS);
      } else gl.disable(gl.DEPTH_TEST);
      if (o.backFaces !== 'off') {
        gl.enable(gl.CULL_FACE);
        gl.cullFace(gl.BACK);
        gl.frontFace(gl.CCW);
      } else gl.disable(gl.CULL_FACE);
      gl.drawArrays(gl.TRIANGLES, 0, this.count);
    }
    gl.bindVertexArray(null);
    return { ok: true };
  }

  /** Corner indices (into the unindexed buffer) of each unique edge of a visible face, once. */
  private edgeIndices(visible?: Uint8Array): number {
    const b = this.body!.body;
    const seen = new Uint8Array(b.edges.length / 2);
    let n = 0;
    for (let f = 0; f < b.faceCount; f++) {
      if (visible && !visible[f]) continue;
      for (let k = 0; k < 3; k++) {
        const e = b.faceEdges[3 * f + k];
        if (e === NO_EDGE || seen[e]) continue;
        seen[e] = 1;
        this.lines[n++] = 3 * f + k;
        this.lines[n++] = 3 * f + ((k + 1) % 3);
      }
    }
    return n;
  }

  dispose(): void {
    this.program.dispose();
    disposeGlView(this.view);
  }
}

export const createMeshRenderer = (width: number, height: number): GlResult<MeshRenderer> =>
  createRenderer(width, height, 'WebGL rendering', (v) => new MeshRenderer(v));
