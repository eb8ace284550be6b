// What #/line draws: our line into a framebuffer, WebGL's gl.LINES beside it (20 px higher, step 3
// of 2.5) or at the same place with the differing pixels marked, and the overlay of end-point
// handles, the ideal line at high zoom and rings around differing pixels.
import { bresenham } from '../../raster/line.ts';
import { bresenhamFloat } from '../../raster/line-float.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba, WHITE } from '../../raster/color.ts';
import type { LineComparison } from '../../raster/diff.ts';
import type { CanvasView, CanvasViewOptions } from '../../ui/canvas-view.ts';
import { ComparisonView } from '../../ui/comparison.ts';
import type { GlLine } from '../../gl/window.ts';
import type { GlResult } from '../../gl/program.ts';
import { WIDTH, HEIGHT, GL_OFFSET } from './params.ts';

export const INK = rgba(20, 24, 30),
  GL_INK = rgba(36, 110, 235),
  BOTH = rgba(70, 70, 70),
  OURS_ONLY = rgba(215, 30, 30);

export interface LineParams {
  x1: number;
  y1: number;
  x2: number;
  y2: number;
  algo: string;
  view: string;
}

/** Which end point the keys move, and whether the canvas has keyboard focus (for the overlay). */
export interface Selection {
  end: 'v1' | 'v2';
  keyboard: boolean;
}

/** Our pixels in drawing order, by the chosen procedure. */
function plotOurs(p: LineParams): [number, number][] {
  const px: [number, number][] = [];
  (p.algo === 'float' ? bresenhamFloat : bresenham)(p.x1, p.y1, p.x2, p.y2, (x, y) => px.push([x, y]));
  return px;
}

export class LinePicture {
  readonly display = new Framebuffer(WIDTH, HEIGHT);
  private readonly ours = new Framebuffer(WIDTH, HEIGHT); // white where our line is, for the comparison
  /** Ours (the working canvas), WebGL's read-back and the difference. */
  readonly comparison: ComparisonView<GlLine>;
  /** Our pixels of the last drawing, in drawing order. */
  px: [number, number][] = [];
  private p: LineParams | null = null;

  /** `rested`: a comparison made once a drag's pointer rested (the readout shows it). */
  constructor(gl: GlResult<GlLine>, view: CanvasViewOptions, signal: AbortSignal, rested: () => void) {
    this.comparison = new ComparisonView({
      display: this.display,
      view,
      renderer: gl,
      policy: { kind: 'coverage' },
      compare: (g) => this.compareWith(g),
      rested,
      captions: { gl: 'gl.LINES from centre to centre, read back' },
      ids: { ours: 'line-canvas', gl: 'line-gl-canvas', diff: 'line-diff-canvas' },
      signal,
    });
  }

  /** The working canvas (our line; WebGL's beside it or over it once compared). */
  get view(): CanvasView {
    return this.comparison.ours;
  }

  /** The last comparison with WebGL: null without WebGL, 'waiting' while a drag goes on. */
  get cmp(): LineComparison | 'waiting' | null {
    const r = this.comparison.result;
    return r.state === 'done' ? r.diff : r.state === 'waiting' ? 'waiting' : null;
  }

  /** Draws the line of `p` into `display` and compares it with WebGL's (now or once a drag rests); returns our pixels. */
  draw(p: LineParams): [number, number][] {
    this.p = p;
    const px = (this.px = plotOurs(p));
    const { ours, display } = this;
    ours.clear(0);
    for (const [x, y] of px) ours.setPixel(x, y, WHITE);
    display.clear(WHITE);
    const dc = display.color,
      oc = ours.color;
    for (let i = 0; i < dc.length; i++) if (oc[i] >>> 24 > 127) dc[i] = INK;
    this.comparison.setCaption(
      'ours',
      p.view === 'overlay' ? 'our line and WebGL’s at one place, differences marked' : `our line, WebGL’s ${GL_OFFSET} px higher (blue)`,
    );
    this.comparison.update();
    return px;
  }

  /** WebGL's line into `display` (20 px higher, or overlaid), and its read-back at our line's place. */
  private compareWith(gl: GlLine): { ours: Framebuffer; gl: Framebuffer } {
    const p = this.p!;
    const dc = this.display.color,
      oc = this.ours.color;
    if (p.view !== 'overlay') {
      const up = gl.draw(p.x1, p.y1 + GL_OFFSET, p.x2, p.y2 + GL_OFFSET).color;
      for (let i = 0; i < dc.length; i++) if (up[i] >>> 24 > 127 && !(oc[i] >>> 24 > 127)) dc[i] = GL_INK;
    }
    const g = gl.draw(p.x1, p.y1, p.x2, p.y2); // last, so WebGL's canvas shows the line compared
    if (p.view === 'overlay')
      for (let i = 0; i < dc.length; i++) {
        const o = oc[i] >>> 24 > 127,
          w = g.color[i] >>> 24 > 127;
        if (o || w) dc[i] = o && w ? BOTH : o ? OURS_ONLY : GL_INK;
      }
    return { ours: this.ours, gl: g };
  }

  /** The overlay: the ideal line from 4×, rings around differing pixels, the end-point handles. */
  overlay(o: CanvasRenderingContext2D, v: CanvasView, p: LineParams, sel: Selection): void {
    const z = v.zoom;
    if (z >= 4) {
      const [ax, ay] = v.pixelCentre(p.x1, p.y1),
        [bx, by] = v.pixelCentre(p.x2, p.y2);
      o.strokeStyle = 'rgba(0,150,80,0.8)';
      o.lineWidth = 1;
      o.beginPath();
      o.moveTo(ax, ay);
      o.lineTo(bx, by);
      o.stroke();
    }
    const cmp = this.cmp;
    if (cmp && cmp !== 'waiting') {
      const dy = p.view === 'offset' ? GL_OFFSET : 0;
      o.strokeStyle = '#d0009a';
      o.lineWidth = 2;
      const ring = (x: number, y: number) => {
        const [cx, cy] = v.pixelCentre(x, y);
        o.beginPath();
        o.arc(cx, cy, Math.max(6, z * 1.2), 0, Math.PI * 2);
        o.stroke();
      };
      for (const [x, y] of cmp.oursOnly) ring(x, y);
      for (const [x, y] of cmp.glOnly) ring(x, y + dy);
    }
    o.font = '12px system-ui, sans-serif';
    for (const [name, x, y] of [
      ['V1', p.x1, p.y1],
      ['V2', p.x2, p.y2],
    ] as const) {
      const [cx, cy] = v.pixelCentre(x, y);
      o.fillStyle = 'rgba(255,255,255,0.6)';
      o.strokeStyle = '#0b6b3a';
      o.lineWidth = 1.5;
      o.beginPath();
      o.arc(cx, cy, Math.max(4, z * 0.8), 0, Math.PI * 2);
      o.stroke();
      o.fillStyle = '#0b6b3a';
      o.fillText(name, cx + 7, cy + 14);
      if (sel.keyboard && name === (sel.end === 'v1' ? 'V1' : 'V2')) {
        // the end point the arrow keys move
        const r = Math.max(8, z * 1.6);
        o.strokeStyle = '#e06a00';
        o.lineWidth = 2;
        o.strokeRect(cx - r, cy - r, 2 * r, 2 * r);
        o.fillStyle = '#e06a00';
        o.fillText(`arrow keys move ${name}`, Math.max(2, cx - r), cy - r - 5 < 12 ? cy + r + 26 : cy - r - 5);
      }
    }
  }
}
