// The WebGL side of lab 2: gl.LINES from pixel centre to pixel centre, read back into a Framebuffer,
// and the comparison with our line (which pixels only we draw, which only WebGL draws).
import { createGlView, WindowPainter, readFramebuffer, disposeGlView, type GlView } from '../../gl/glview.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { diffFramebuffers } from '../../raster/diff.ts';

export interface LineComparison {
  /** Pixels where our line and WebGL's differ. */
  count: number;
  oursOnly: [number, number][];
  glOnly: [number, number][];
}

export class GlLine {
  private view: GlView;
  private painter: WindowPainter;
  /** WebGL's line read back: white where it drew, transparent elsewhere. */
  readonly fb: Framebuffer;

  static create(width: number, height: number): GlLine | { error: string } {
    const v = createGlView(width, height, 'WebGL gl.LINES');
    if ('error' in v) return v;
    return new GlLine(v);
  }

  private constructor(view: GlView) {
    this.view = view;
    this.painter = new WindowPainter(view);
    this.fb = new Framebuffer(view.width, view.height);
  }

  /** Draws gl.LINES from the centre of pixel (x1, y1) to the centre of (x2, y2) and reads it back. */
  draw(x1: number, y1: number, x2: number, y2: number): Framebuffer {
    const gl = this.view.gl;
    this.painter.clear(0, 0, 0, 0);
    this.painter.draw(gl.LINES, [x1 + 0.5, y1 + 0.5, x2 + 0.5, y2 + 0.5], [1, 1, 1, 1]);
    return readFramebuffer(this.view, this.fb);
  }

  dispose(): void {
    this.painter.dispose();
    disposeGlView(this.view);
  }
}

/** Compares two buffers drawn white-on-transparent: `ours` and WebGL's `gl`. */
export function compareLines(ours: Framebuffer, gl: Framebuffer): LineComparison {
  const d = diffFramebuffers(ours, gl, { alpha: true, tolerance: 127 });
  const oursOnly: [number, number][] = [],
    glOnly: [number, number][] = [];
  for (const [x, y] of d.pixels) (ours.getPixel(x, y) >>> 24 > 127 ? oursOnly : glOnly).push([x, y]);
  return { count: d.count, oursOnly, glOnly };
}
