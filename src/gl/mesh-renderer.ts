// The WebGL path of lab 7 ("the code which uses OpenGL functions", assignment 7.6 step 1): the same
// body, eye, light and viewport drawn with gl-matrix lookAt + perspective, GL's own clipping,
// back-face culling (the projected orientation test) and depth test, and shaders that compute the
// same illumination (src/gl/mesh-shaders.ts). Its image is read back and compared with ours.
import { mat4 } from 'gl-matrix';
import { compileProgram, type GlView } from './glview.ts';
import { MESH_VERTEX_SHADER, MESH_FRAGMENT_SHADER, withIlluminate } from './mesh-shaders.ts';
import type { SceneBody, SceneOptions } from '../shading/render.ts';
import { nearPlane } from '../view/project.ts';
import { makeViewport, glFrustum } from '../view/viewport.ts';
import { eyeDistance, viewTransform, viewUp } from '../view/transform.ts';
import { NO_EDGE } from '../geometry/body.ts';
import { red, green, blue } from '../raster/color.ts';

const MODE = { wire: 0, flat: 1, gouraud: 2, phong: 3 } as const;

export class MeshRenderer {
  private program: WebGLProgram;
  private vao: WebGLVertexArrayObject;
  private buffers: WebGLBuffer[] = [];
  private lineIndex: WebGLBuffer;
  private count = 0;
  private body: SceneBody | null = null;
  private u: Record<string, WebGLUniformLocation | null> = {};
  private view = mat4.create();
  private proj = mat4.create();
  private lines = new Uint32Array(0);

  constructor(private glv: GlView) {
    const gl = glv.gl;
    this.program = compileProgram(gl, withIlluminate(MESH_VERTEX_SHADER), withIlluminate(MESH_FRAGMENT_SHADER));
    this.vao = gl.createVertexArray()!;
    this.lineIndex = gl.createBuffer()!;
    for (const name of [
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
    ])
      this.u[name] = gl.getUniformLocation(this.program, name);
  }

  /** Uploads the body as unindexed triangles (face order kept): position, vertex normal, face normal and centre per corner. */
  setBody(body: SceneBody): void {
    const gl = this.glv.gl;
    for (const b of this.buffers) gl.deleteBuffer(b);
    this.buffers = [];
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
    gl.bindVertexArray(this.vao);
    const attrs: [string, Float32Array][] = [
      ['a_pos', pos],
      ['a_vn', vn],
      ['a_fn', fn],
      ['a_fc', fc],
    ];
    for (const [name, data] of attrs) {
      const b = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      const loc = gl.getAttribLocation(this.program, name);
      if (loc >= 0) {
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
      }
      this.buffers.push(b);
    }
    gl.bindVertexArray(null);
    this.count = 3 * m;
    this.body = body;
    if (this.lines.length < body.body.edges.length) this.lines = new Uint32Array(body.body.edges.length);
  }

  /**
   * Draws the scene of `o`. `visible` (1 per face) is needed in wireframe mode only, where GL has
   * no culling of lines: the edges of the visible faces are drawn once each, as src/view/wireframe.ts does.
   */
  render(o: SceneOptions, visible?: Uint8Array): { ok: true } | { ok: false; error: string } {
    const gl = this.glv.gl,
      body = this.body;
    if (!body) return { ok: false, error: 'no body' };
    const H = eyeDistance(o.eye, o.gaze);
    // lookAt gets the up vector of our T (viewUp): (0 0 1) made perpendicular to the view, and with
    // the eye straight above or below the gaze, where (0 0 1) is parallel to it, the axis of α = 0
    const vt = viewTransform(o.eye, o.gaze);
    if (!(H > 0) || !vt.ok) return { ok: false, error: vt.ok ? 'the eye is at the gaze' : vt.error };
    const vp = makeViewport(this.glv.width, this.glv.height, o.halfExtent);
    const { fovy, aspect } = glFrustum(vp, H);
    const near = nearPlane(H);
    mat4.lookAt(this.view, o.eye as [number, number, number], o.gaze as [number, number, number], viewUp(vt.T));
    mat4.perspective(this.proj, fovy, aspect, near, H + 100);
    gl.viewport(0, 0, this.glv.width, this.glv.height);
    const bg = o.background;
    gl.clearColor(red(bg) / 255, green(bg) / 255, blue(bg) / 255, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.useProgram(this.program);
    const u = this.u,
      L = o.lighting;
    gl.uniformMatrix4fv(u.u_view, false, this.view);
    gl.uniformMatrix4fv(u.u_proj, false, this.proj);
    gl.uniform1i(u.u_mode, MODE[o.mode]);
    gl.uniform2f(u.u_size, this.glv.width, this.glv.height);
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
    gl.bindVertexArray(this.vao);
    if (o.mode === 'wire') {
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.CULL_FACE);
      const n = this.edgeIndices(visible);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.lineIndex);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, this.lines.subarray(0, n), gl.DYNAMIC_DRAW);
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
    const gl = this.glv.gl;
    for (const b of this.buffers) gl.deleteBuffer(b);
    gl.deleteBuffer(this.lineIndex);
    gl.deleteVertexArray(this.vao);
    gl.deleteProgram(this.program);
  }
}
