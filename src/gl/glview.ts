// WebGL2 helpers for the comparison views: a canvas of the framebuffer's size whose window
// coordinates map pixel-exactly (pixel (x, y) has its centre at (x + 0.5, y + 0.5)), shader
// compilation with readable errors, and a read-back into a Framebuffer for diffs.
import { Framebuffer } from '../raster/framebuffer.ts';

export interface GlView {
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  width: number;
  height: number;
}

/** A WebGL2 canvas, or an error message when WebGL2 is not available (the page says so). */
export function createGlView(width: number, height: number, label = 'WebGL view'): GlView | { error: string } {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.className = 'fb gl';
  canvas.setAttribute('aria-label', label);
  canvas.setAttribute('role', 'img');
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: true });
  if (!gl) return { error: 'WebGL2 is not available in this browser, so the comparison view is off.' };
  gl.viewport(0, 0, width, height);
  return { canvas, gl, width, height };
}

/** Sets the CSS size of a GL canvas to match a CanvasView zoom. */
export function setGlZoom(view: GlView, zoom: number): void {
  view.canvas.style.width = `${view.width * zoom}px`;
  view.canvas.style.height = `${view.height * zoom}px`;
}

export function compileProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): WebGLProgram {
  const compile = (type: number, src: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(s);
      gl.deleteShader(s);
      throw new Error(`shader does not compile: ${log}`);
    }
    return s;
  };
  const p = gl.createProgram()!;
  const vs = compile(gl.VERTEX_SHADER, vertexSource);
  const fs = compile(gl.FRAGMENT_SHADER, fragmentSource);
  gl.attachShader(p, vs);
  gl.attachShader(p, fs);
  gl.linkProgram(p);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`program does not link: ${gl.getProgramInfoLog(p)}`);
  return p;
}

/**
 * Vertex shader for 2D drawing in window coordinates: a_pos is in pixels (y up), u_size the
 * canvas size; clip = pos / size · 2 − 1, so (x + 0.5, y + 0.5) is the centre of pixel (x, y).
 */
export const WINDOW_VERTEX_SHADER = `#version 300 es
in vec2 a_pos;
uniform vec2 u_size;
void main() {
  gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);
}`;

export const SOLID_FRAGMENT_SHADER = `#version 300 es
precision highp float;
uniform vec4 u_color;
out vec4 outColor;
void main() { outColor = u_color; }`;

/** Draws 2D primitives (gl.LINES, gl.TRIANGLE_FAN, …) given in window coordinates, in one colour. */
export class WindowPainter {
  private program: WebGLProgram;
  private buffer: WebGLBuffer;
  private vao: WebGLVertexArrayObject;
  private uSize: WebGLUniformLocation;
  private uColor: WebGLUniformLocation;
  constructor(private view: GlView) {
    const gl = view.gl;
    this.program = compileProgram(gl, WINDOW_VERTEX_SHADER, SOLID_FRAGMENT_SHADER);
    this.buffer = gl.createBuffer()!;
    this.vao = gl.createVertexArray()!;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const loc = gl.getAttribLocation(this.program, 'a_pos');
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    this.uSize = gl.getUniformLocation(this.program, 'u_size')!;
    this.uColor = gl.getUniformLocation(this.program, 'u_color')!;
  }
  clear(r = 0, g = 0, b = 0, a = 0): void {
    const gl = this.view.gl;
    gl.clearColor(r, g, b, a);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }
  /** points: x0, y0, x1, y1, … in window coordinates; color: r, g, b, a in 0..1. */
  draw(mode: number, points: ArrayLike<number>, color: [number, number, number, number]): void {
    const gl = this.view.gl;
    gl.useProgram(this.program);
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array.from(points), gl.DYNAMIC_DRAW);
    gl.uniform2f(this.uSize, this.view.width, this.view.height);
    gl.uniform4f(this.uColor, color[0], color[1], color[2], color[3]);
    gl.drawArrays(mode, 0, points.length / 2);
    gl.bindVertexArray(null);
  }
  dispose(): void {
    const gl = this.view.gl;
    gl.deleteProgram(this.program);
    gl.deleteBuffer(this.buffer);
    gl.deleteVertexArray(this.vao);
  }
}

/** Reads the GL canvas back into a Framebuffer (GL rows are bottom-up; ours top-down). */
export function readFramebuffer(view: GlView, out = new Framebuffer(view.width, view.height)): Framebuffer {
  const { gl, width, height } = view;
  const tmp = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, tmp);
  for (let glRow = 0; glRow < height; glRow++) {
    // GL row glRow is window row y = glRow, which is stored at out.rowStart(glRow).
    out.bytes.set(tmp.subarray(glRow * width * 4, (glRow + 1) * width * 4), out.rowStart(glRow) * 4);
  }
  return out;
}

/** Frees the context of a GL view when a page is left. */
export function disposeGlView(view: GlView): void {
  view.gl.getExtension('WEBGL_lose_context')?.loseContext();
}
