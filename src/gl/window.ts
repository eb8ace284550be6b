// The WebGL sides of labs 2 and 3: 2D primitives given in window coordinates (pixel centres),
// drawn white on transparent and read back into a Framebuffer for the comparison with ours.
// GlLine: gl.LINES from pixel centre to pixel centre; GlFill: the polygon as a triangle fan.
import { Framebuffer } from '../raster/framebuffer.ts';
import type { Point } from '../raster/polygon.ts';
import { readFramebuffer, disposeGlView, type GlView } from './glview.ts';
import { createRenderer, linkProgram, type GlProgram, type GlResult, type Renderer, type VertexArray } from './program.ts';

/**
 * Vertex shader for 2D drawing in window coordinates: a_pos is in pixels (y up), u_size the
 * canvas size; clip = pos / size · 2 − 1, so (x + 0.5, y + 0.5) is the centre of pixel (x, y).
 */
const WINDOW_VERTEX_SHADER = `#version 300 es
in vec2 a_pos;
uniform vec2 u_size;
void main() {
  gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);
}`;

const SOLID_FRAGMENT_SHADER = `#version 300 es
precision highp float;
uniform vec4 u_color;
out vec4 outColor;
void main() { outColor = u_color; }`;

/** Draws 2D primitives (gl.LINES, gl.TRIANGLE_FAN, …) in window coordinates, white on transparent. */
class WindowPainter implements Renderer {
  /** The drawing read back: white where WebGL drew, transparent elsewhere. */
  readonly fb: Framebuffer;
  private program: GlProgram<'a_pos', 'u_size' | 'u_color'>;
  private points: VertexArray<'a_pos'>;

  constructor(readonly view: GlView) {
    this.fb = new Framebuffer(view.width, view.height);
    this.program = linkProgram(view.gl, {
      vertex: WINDOW_VERTEX_SHADER,
      fragment: SOLID_FRAGMENT_SHADER,
      attributes: ['a_pos'],
      uniforms: ['u_size', 'u_color'],
    });
    this.points = this.program.vertexArray();
  }

  /** Clears, draws `points` (x0, y0, x1, y1, … in window coordinates) as `mode`, reads back. */
  protected paint(mode: number, points: readonly number[]): Framebuffer {
    const { gl, width, height } = this.view;
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    if (points.length > 0) {
      this.points.attribute('a_pos', 2, Float32Array.from(points), gl.DYNAMIC_DRAW);
      this.program.use();
      gl.uniform2f(this.program.u.u_size, width, height);
      gl.uniform4f(this.program.u.u_color, 1, 1, 1, 1);
      this.points.bind();
      gl.drawArrays(mode, 0, points.length / 2);
      gl.bindVertexArray(null);
    }
    return readFramebuffer(this.view, this.fb);
  }

  dispose(): void {
    this.program.dispose();
    disposeGlView(this.view);
  }
}

export class GlLine extends WindowPainter {
  /** Draws gl.LINES from the centre of pixel (x1, y1) to the centre of (x2, y2) and reads it back. */
  draw(x1: number, y1: number, x2: number, y2: number): Framebuffer {
    return this.paint(this.view.gl.LINES, [x1 + 0.5, y1 + 0.5, x2 + 0.5, y2 + 0.5]);
  }
}

export class GlFill extends WindowPainter {
  /** gl.TRIANGLE_FAN over the vertices (a convex polygon) at pixel centres; nothing under 3 vertices. */
  draw(vertices: readonly Point[]): Framebuffer {
    return this.paint(this.view.gl.TRIANGLE_FAN, vertices.length >= 3 ? vertices.flatMap(([x, y]) => [x + 0.5, y + 0.5]) : []);
  }
}

export const createGlLine = (width: number, height: number): GlResult<GlLine> =>
  createRenderer(width, height, 'WebGL gl.LINES', (v) => new GlLine(v));

export const createGlFill = (width: number, height: number): GlResult<GlFill> =>
  createRenderer(width, height, 'WebGL triangle fan', (v) => new GlFill(v));
