// The WebGL comparison path of lab 5: the same segments through gl-matrix lookAt + perspective
// (src/view/gl-matrices.ts, matched to our T, H and viewport), drawn with gl.LINES.
import type { GlMatrices } from '../view/gl-matrices.ts';
import { disposeGlView, type GlView } from './glview.ts';
import { createRenderer, linkProgram, type GlProgram, type GlResult, type Renderer, type VertexArray } from './program.ts';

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

export class GlLines implements Renderer {
  private program: GlProgram<'a_pos', 'u_view' | 'u_proj' | 'u_color'>;
  private segments: VertexArray<'a_pos'>;
  private count = 0;
  constructor(readonly view: GlView) {
    this.program = linkProgram(view.gl, { vertex: VS, fragment: FS, attributes: ['a_pos'], uniforms: ['u_view', 'u_proj', 'u_color'] });
    this.segments = this.program.vertexArray();
  }
  /** Vertices (x y z) and segments (index pairs) to draw; uploaded once per geometry. */
  setGeometry(vertices: ArrayLike<number>, segments: ArrayLike<number>): void {
    this.segments.attribute('a_pos', 3, Float32Array.from(vertices));
    this.segments.indices(Uint32Array.from(segments));
    this.count = segments.length;
  }
  clear(rgb: [number, number, number]): void {
    const { gl, width, height } = this.view;
    gl.viewport(0, 0, width, height);
    gl.clearColor(rgb[0], rgb[1], rgb[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }
  draw(m: GlMatrices, color: [number, number, number, number], first = 0, count = this.count): void {
    const gl = this.view.gl,
      u = this.program.u;
    this.program.use();
    this.segments.bind();
    gl.uniformMatrix4fv(u.u_view, false, m.view);
    gl.uniformMatrix4fv(u.u_proj, false, m.proj);
    gl.uniform4f(u.u_color, color[0], color[1], color[2], color[3]);
    gl.drawElements(gl.LINES, count, gl.UNSIGNED_INT, first * 4);
    gl.bindVertexArray(null);
  }
  dispose(): void {
    this.program.dispose();
    disposeGlView(this.view);
  }
}

export const createGlLines = (width: number, height: number): GlResult<GlLines> =>
  createRenderer(width, height, 'WebGL projection (gl-matrix lookAt + perspective)', (v) => new GlLines(v));
