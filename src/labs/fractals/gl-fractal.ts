// The WebGL path: the same procedure in a fragment shader, in float32, for comparison. Each
// fragment is pixel (x0, y0) = gl_FragCoord.xy − 0.5 (window coordinates, y up, as formula (1)
// wants) and looks its colour up in the same palette by k, so a differing pixel is a differing k.
import { compileProgram, createGlView, readFramebuffer, type GlView } from '../../gl/glview.ts';
import type { FractalView } from '../../fractal/index.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';

const VERTEX = `#version 300 es
in vec2 a_pos;
void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }`;

const FRAGMENT = `#version 300 es
precision highp float;
precision highp int;
uniform vec2 u_min;      // (u_min, v_min)
uniform vec2 u_step;     // ((u_max − u_min) / x_max, (v_max − v_min) / y_max)
uniform vec2 u_c;        // Julia's c
uniform int u_julia;
uniform float u_eps;
uniform int u_m;
uniform highp sampler2D u_palette; // colour k at texel (k % 1024, k / 1024)
out vec4 outColor;
void main() {
  vec2 p = floor(gl_FragCoord.xy);          // pixel (x0, y0), y0 from the bottom row
  vec2 w = u_step * p + u_min;              // formula (1), in float32
  vec2 c = u_julia == 1 ? u_c : w;
  vec2 z = u_julia == 1 ? w : vec2(0.0);
  int k = -1;
  float r;
  do {                                      // the procedure of 8.3
    k = k + 1;
    z = vec2(z.x * z.x - z.y * z.y + c.x, 2.0 * z.x * z.y + c.y);
    r = sqrt(z.x * z.x + z.y * z.y);
  } while (r < u_eps && k < u_m);
  outColor = texelFetch(u_palette, ivec2(k % 1024, k / 1024), 0);
}`;

export class GlFractal {
  readonly view: GlView;
  private program: WebGLProgram;
  private texture: WebGLTexture;
  private vao: WebGLVertexArrayObject;
  private buffer: WebGLBuffer;

  static create(width: number, height: number): GlFractal | { error: string } {
    const v = createGlView(width, height, 'WebGL fragment shader rendering');
    if ('error' in v) return v;
    try {
      return new GlFractal(v);
    } catch (e) {
      return { error: `The WebGL comparison is off: ${(e as Error).message}` };
    }
  }

  private constructor(view: GlView) {
    this.view = view;
    const gl = view.gl;
    this.program = compileProgram(gl, VERTEX, FRAGMENT);
    this.vao = gl.createVertexArray()!;
    this.buffer = gl.createBuffer()!;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
    const loc = gl.getAttribLocation(this.program, 'a_pos');
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    this.texture = gl.createTexture()!;
  }

  resize(width: number, height: number): void {
    const { view } = this;
    if (view.width === width && view.height === height) return;
    view.width = width;
    view.height = height;
    view.canvas.width = width;
    view.canvas.height = height;
  }

  /** Draws the view and reads it back (top row first, like our framebuffer). */
  render(v: FractalView, pal: Uint32Array): Framebuffer {
    this.resize(v.width, v.height);
    const gl = this.view.gl;
    gl.viewport(0, 0, v.width, v.height);
    const texW = Math.min(1024, pal.length),
      texH = Math.ceil(pal.length / 1024);
    const texels = new Uint8Array(texW * texH * 4);
    texels.set(new Uint8Array(pal.buffer, pal.byteOffset, pal.length * 4));
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, texW, texH, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.useProgram(this.program);
    const u = (name: string) => gl.getUniformLocation(this.program, name);
    gl.uniform2f(u('u_min'), v.uMin, v.vMin);
    gl.uniform2f(u('u_step'), (v.uMax - v.uMin) / v.width, (v.vMax - v.vMin) / v.height);
    gl.uniform2f(u('u_c'), v.cRe, v.cIm);
    gl.uniform1i(u('u_julia'), v.kind === 'julia' ? 1 : 0);
    gl.uniform1f(u('u_eps'), v.eps);
    gl.uniform1i(u('u_m'), v.m);
    gl.uniform1i(u('u_palette'), 0);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.bindVertexArray(null);
    return readFramebuffer(this.view);
  }

  dispose(): void {
    const gl = this.view.gl;
    gl.deleteProgram(this.program);
    gl.deleteTexture(this.texture);
    gl.deleteBuffer(this.buffer);
    gl.deleteVertexArray(this.vao);
    this.view.gl.getExtension('WEBGL_lose_context')?.loseContext();
  }
}
