// The WebGL side of lab 3: the same polygon filled as a triangle fan (vertices at pixel centres),
// read back into a Framebuffer for the comparison with our scanline fill.
import { createGlView, WindowPainter, readFramebuffer, disposeGlView, type GlView } from '../../gl/glview.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import type { Point } from '../../raster/polygon.ts';

export class GlFill {
  private view: GlView;
  private painter: WindowPainter;
  readonly fb: Framebuffer;

  static create(width: number, height: number): GlFill | { error: string } {
    const v = createGlView(width, height, 'WebGL triangle fan');
    return 'error' in v ? v : new GlFill(v);
  }
  private constructor(view: GlView) {
    this.view = view;
    this.painter = new WindowPainter(view);
    this.fb = new Framebuffer(view.width, view.height);
  }

  /** gl.TRIANGLE_FAN over the vertices (a convex polygon), white on transparent, read back. */
  draw(vertices: readonly Point[]): Framebuffer {
    this.painter.clear(0, 0, 0, 0);
    const pts: number[] = [];
    for (const [x, y] of vertices) pts.push(x + 0.5, y + 0.5);
    if (vertices.length >= 3) this.painter.draw(this.view.gl.TRIANGLE_FAN, pts, [1, 1, 1, 1]);
    return readFramebuffer(this.view, this.fb);
  }

  dispose(): void {
    this.painter.dispose();
    disposeGlView(this.view);
  }
}
