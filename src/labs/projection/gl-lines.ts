// The WebGL comparison path of lab 5: the same segments through gl-matrix lookAt(O, G, up) with
// up = viewUp(T) (the scene's (0 0 1) made perpendicular to the view; with the eye straight above
// or below the gaze, where (0 0 1) is parallel to the view, the up our α = 0 gives) and perspective(fovy, aspect, near, far) chosen so the GL frustum matches our H and viewport
// (viewport.ts glFrustum), drawn with gl.LINES. Also computes where WebGL puts each vertex on the
// CPU with the same Float32 matrices, to measure the distance to our projection in pixels.
import { mat4, vec4 } from 'gl-matrix';
import { compileProgram, type GlView } from '../../gl/glview.ts';
import { glFrustum, type Viewport } from '../../view/viewport.ts';
import { nearPlane } from '../../view/project.ts';
import { viewTransform, viewUp } from '../../view/transform.ts';

const VS = `#version 300 es
in vec3 a_pos;
uniform mat4 u_view;
uniform mat4 u_proj;
void main() { gl_Position = u_proj * u_view * vec4(a_pos, 1.0); }`;
const FS = `#version 300 es
precision highp float;
uniform vec4 u_color;
out vec4 outColor;
void main() { outColor = u_color; }`;

export interface GlMatrices {
  view: mat4;
  proj: mat4;
}

/**
 * lookAt + perspective matched to formula 5.9 with plane distance H and the shared viewport; the
 * up vector is the one of our T (viewUp), so the two agree for every eye. Eye = gaze: identity view.
 */
export function glMatrices(eye: readonly number[], gaze: readonly number[], H: number, vp: Viewport): GlMatrices {
  const v = viewTransform(eye, gaze);
  const up = v.ok ? viewUp(v.T) : [0, 0, 1];
  const view = mat4.lookAt(
    mat4.create(),
    eye as [number, number, number],
    gaze as [number, number, number],
    up as [number, number, number],
  );
  const { fovy, aspect } = glFrustum(vp, H);
  const proj = mat4.perspective(mat4.create(), fovy, aspect, nearPlane(H), H * 1e4);
  return { view, proj };
}

const tmp = vec4.create();
/** Pixel coordinates (integer = pixel centre, y up) where WebGL puts scene point p, or null behind the near plane. */
export function glPixel(m: GlMatrices, vp: Viewport, x: number, y: number, z: number): [number, number] | null {
  vec4.set(tmp, Math.fround(x), Math.fround(y), Math.fround(z), 1);
  vec4.transformMat4(tmp, tmp, m.view);
  vec4.transformMat4(tmp, tmp, m.proj);
  if (!(tmp[3] > 0)) return null;
  const nx = tmp[0] / tmp[3],
    ny = tmp[1] / tmp[3];
  return [((nx + 1) / 2) * vp.width - 0.5, ((ny + 1) / 2) * vp.height - 0.5]; // window coordinates − 0.5
}

export class GlLines {
  private program: WebGLProgram;
  private vao: WebGLVertexArrayObject;
  private vbo: WebGLBuffer;
  private ibo: WebGLBuffer;
  private count = 0;
  private u: { view: WebGLUniformLocation; proj: WebGLUniformLocation; color: WebGLUniformLocation };
  constructor(private v: GlView) {
    const gl = v.gl;
    this.program = compileProgram(gl, VS, FS);
    this.vao = gl.createVertexArray()!;
    this.vbo = gl.createBuffer()!;
    this.ibo = gl.createBuffer()!;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vbo);
    const loc = gl.getAttribLocation(this.program, 'a_pos');
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.ibo);
    gl.bindVertexArray(null);
    this.u = {
      view: gl.getUniformLocation(this.program, 'u_view')!,
      proj: gl.getUniformLocation(this.program, 'u_proj')!,
      color: gl.getUniformLocation(this.program, 'u_color')!,
    };
  }
  /** Vertices (x y z) and segments (index pairs) to draw; uploaded once per geometry. */
  setGeometry(vertices: ArrayLike<number>, segments: ArrayLike<number>): void {
    const gl = this.v.gl;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vbo);
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array.from(vertices), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.ibo);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint32Array.from(segments), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    this.count = segments.length;
  }
  clear(rgb: [number, number, number]): void {
    const gl = this.v.gl;
    gl.viewport(0, 0, this.v.width, this.v.height);
    gl.clearColor(rgb[0], rgb[1], rgb[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }
  draw(m: GlMatrices, color: [number, number, number, number], first = 0, count = this.count): void {
    const gl = this.v.gl;
    gl.useProgram(this.program);
    gl.bindVertexArray(this.vao);
    gl.uniformMatrix4fv(this.u.view, false, m.view);
    gl.uniformMatrix4fv(this.u.proj, false, m.proj);
    gl.uniform4f(this.u.color, color[0], color[1], color[2], color[3]);
    gl.drawElements(gl.LINES, count, gl.UNSIGNED_INT, first * 4);
    gl.bindVertexArray(null);
  }
  dispose(): void {
    const gl = this.v.gl;
    gl.deleteProgram(this.program);
    gl.deleteBuffer(this.vbo);
    gl.deleteBuffer(this.ibo);
    gl.deleteVertexArray(this.vao);
  }
}
