// The polygon's pixels: our scanline fill (3.4) up to the walk's scanline, or the overlay with
// WebGL's triangle fan and the differing pixels marked, and the outline by Bresenham.
import type { PolygonAnalysis } from '../../raster/polygon.ts';
import { fillConvexPolygon } from '../../raster/polygon-fill.ts';
import { drawLine } from '../../raster/line.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { diffFramebuffers } from '../../raster/diff.ts';
import { rgba, WHITE } from '../../raster/color.ts';
import type { GlFill } from '../../gl/window.ts';
import { WIDTH, type Params } from './params.ts';
import type { StepInfo } from './model.ts';

const FILL = rgba(150, 190, 245),
  OUTLINE = rgba(20, 30, 60),
  OURS_ONLY = rgba(215, 30, 30),
  GL_ONLY = rgba(36, 110, 235),
  STEP_ROW = rgba(255, 200, 60);

/** How WebGL's fill compares with ours: undefined when nothing is filled, null without WebGL. */
export interface Comparison {
  count: number | null | undefined;
  pixels: [number, number][];
}

/** Draws the picture into `display`; `ours` is scratch space of the same size. */
export function drawPicture(
  display: Framebuffer,
  ours: Framebuffer,
  gl: GlFill | null,
  p: Params,
  a: PolygonAnalysis | null,
  s: StepInfo | null,
): Comparison {
  display.clear(WHITE);
  const cmp: Comparison = { count: undefined, pixels: [] };
  if (a?.convex) {
    ours.clear(0);
    fillConvexPolygon(ours, a.vertices, WHITE);
    const glFb = gl ? gl.draw(a.vertices) : null;
    if (glFb) {
      const d = diffFramebuffers(ours, glFb, { alpha: true, tolerance: 127, listLimit: 200 });
      cmp.count = d.count;
      cmp.pixels = d.pixels;
    } else cmp.count = null;
    if (p.view === 'overlay' && glFb) overlayFills(display, ours, glFb);
    else if (p.fill) fillConvexPolygon(display, a.vertices, FILL, p.step >= 0 ? p.step : Infinity);
    if (s && p.view !== 'overlay')
      for (let x = Math.max(0, s.from); x <= Math.min(WIDTH - 1, s.to); x++) display.setPixel(x, s.y, STEP_ROW);
  }
  // Outline (Bresenham), closed or not.
  const n = p.pts.length;
  for (let i = 0; i + 1 < n || (p.closed && i < n && n > 1); i++) {
    const [x0, y0] = p.pts[i],
      [x1, y1] = p.pts[(i + 1) % n];
    drawLine(display, x0, y0, x1, y1, OUTLINE);
  }
  return cmp;
}

/** Both fills in one picture: pixels of both in the fill colour, of one only in red (ours) or blue (WebGL). */
function overlayFills(display: Framebuffer, ours: Framebuffer, gl: Framebuffer): void {
  const dc = display.color,
    oc = ours.color,
    gc = gl.color;
  for (let i = 0; i < dc.length; i++) {
    const o = oc[i] >>> 24 > 127,
      w = gc[i] >>> 24 > 127;
    if (o || w) dc[i] = o && w ? FILL : o ? OURS_ONLY : GL_ONLY;
  }
}
