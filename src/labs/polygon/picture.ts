// The polygon's pixels: our scanline fill (3.4) up to the walk's scanline, or the overlay with
// WebGL's triangle fan and the differing pixels marked, and the outline by Bresenham.
import type { PolygonAnalysis } from '../../raster/polygon.ts';
import { fillConvexPolygon } from '../../raster/polygon-fill.ts';
import { drawLine } from '../../raster/line.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import type { Compared } from '../../ui/comparison.ts';
import { rgba, WHITE } from '../../raster/color.ts';
import type { GlFill } from '../../gl/window.ts';
import { WIDTH, type Params } from './params.ts';
import type { StepInfo } from './model.ts';

const FILL = rgba(150, 190, 245),
  OUTLINE = rgba(20, 30, 60),
  OURS_ONLY = rgba(215, 30, 30),
  GL_ONLY = rgba(36, 110, 235),
  STEP_ROW = rgba(255, 200, 60);

/** How WebGL's fill compares with ours: undefined when nothing is filled, null without WebGL, 'waiting' during a drag. */
export interface Comparison {
  count: number | null | undefined | 'waiting';
  pixels: [number, number][];
}

/** The comparison view's state as the readouts and the overlay show it. */
export function comparisonOf(r: Compared): Comparison {
  if (r.state === 'done') return { count: r.diff.count, pixels: r.diff.pixels };
  return { count: r.state === 'off' ? null : r.state === 'waiting' ? 'waiting' : undefined, pixels: [] };
}

/** Draws our picture into `display` (the fill up to the walk's scanline, the outline); `ours` gets our fill alone, white on transparent. */
export function drawPicture(display: Framebuffer, ours: Framebuffer, p: Params, a: PolygonAnalysis | null, s: StepInfo | null): void {
  display.clear(WHITE);
  ours.clear(0);
  if (a?.convex) {
    fillConvexPolygon(ours, a.vertices, WHITE);
    if (p.fill || p.view === 'overlay')
      fillConvexPolygon(display, a.vertices, FILL, p.step >= 0 && p.view !== 'overlay' ? p.step : Infinity);
    if (s && p.view !== 'overlay')
      for (let x = Math.max(0, s.from); x <= Math.min(WIDTH - 1, s.to); x++) display.setPixel(x, s.y, STEP_ROW);
  }
  drawOutline(display, p);
}

/** WebGL's triangle fan of the convex polygon, read back; in the overlay view both fills in `display`. */
export function glCompare(display: Framebuffer, ours: Framebuffer, gl: GlFill, p: Params, a: PolygonAnalysis | null) {
  if (!a?.convex) return null;
  const glFb = gl.draw(a.vertices);
  if (p.view === 'overlay') {
    overlayFills(display, ours, glFb);
    drawOutline(display, p);
  }
  return { ours, gl: glFb };
}

/** The outline (Bresenham), closed or not. */
function drawOutline(display: Framebuffer, p: Params): void {
  const n = p.pts.length;
  for (let i = 0; i + 1 < n || (p.closed && i < n && n > 1); i++) {
    const [x0, y0] = p.pts[i],
      [x1, y1] = p.pts[(i + 1) % n];
    drawLine(display, x0, y0, x1, y1, OUTLINE);
  }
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
