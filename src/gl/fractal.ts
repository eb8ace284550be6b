// The WebGL path of lab 8: the same procedure in a fragment shader, in float32, for comparison. Each
// fragment is pixel (x0, y0) = gl_FragCoord.xy − 0.5 (window coordinates, y up, as formula (1)
// wants) and looks its colour up in the same palette by k, so a differing pixel is a differing k.
import type { FractalView } from '../fractal/index.ts';
import type { Framebuffer } from '../raster/framebuffer.ts';
import { readFramebuffer, disposeGlView, type GlView } from './glview.ts';
import { createRenderer, linkProgram, type GlProgram, type GlResult, type Renderer, type VertexArray } from './program.ts';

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

type Uniform = 'u_min' | 'u_step' | 'u_c' | 'u_julia' | 'u_eps' | 'u_m' | 'u_palette';

export class GlFractal implements Renderer {
  private program: GlProgram<'a_pos', Uniform>;
  private texture: WebGLTexture;
  private quad: VertexArray<'a_pos'>;

  constructor(readonly view: GlView) {
    const gl = view.gl;
    this.program = linkProgram(gl, {
      vertex: VERTEX,
      fragment: FRAGMENT,
      attributes: ['a_pos'],
      uniforms: ['u_min', 'u_step', 'u_c', 'u_julia', 'u_eps', 'u_m', 'u_palette'],
    });
    this.quad = this.program.vertexArray();
    this.quad.attribute('a_pos', 2, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]));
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
    const gl = this.view.gl,
      u = this.program.u;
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
    this.program.use();
    gl.uniform2f(u.u_min, v.uMin, v.vMin);
    gl.uniform2f(u.u_step, (v.uMax - v.uMin) / v.width, (v.vMax - v.vMin) / v.height);
    gl.uniform2f(u.u_c, v.cRe, v.cIm);
    gl.uniform1i(u.u_julia, v.kind === 'julia' ? 1 : 0);
    gl.uniform1f(u.u_eps, v.eps);
    gl.uniform1i(u.u_m, v.m);
    gl.uniform1i(u.u_palette, 0);
    this.quad.bind();
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.bindVertexArray(null);
    return readFramebuffer(this.view);
  }

  dispose(): void {
    this.program.dispose();
    this.view.gl.deleteTexture(this.texture);
    disposeGlView(this.view);
  }
}

export const createGlFractal = (width: number, height: number): GlResult<GlFractal> =>
  createRenderer(width, height, 'WebGL fragment shader rendering', (v) => new GlFractal(v));
