// One orthographic editor view of the control polygon and the curve: the top view (x, y) or the
// side view (x, z). Lines go into a Framebuffer with our Bresenham; the handles, labels and the eye
// marker are drawn on the CanvasView overlay. Handles are dragged through src/ui/drag.ts, with a
// hit radius larger than the visible dot.
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { drawLine } from '../../raster/line.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { attachDrag, nearestHandle, type Drag } from '../../ui/drag.ts';
import { dashedLine } from '../../ui/overlay-marks.ts';

export interface EditorCallbacks {
  /** A click on empty space: (u, v) in world units of the view's two axes. */
  onAdd?(u: number, v: number): void;
  onSelect(i: number | null): void;
  onDrag(i: number, u: number, v: number): void;
  onDragEnd(i: number): void;
}

export interface EditorScene {
  /** Control points, flat xyz. */
  points: Float64Array;
  /** Curve samples, flat xyz. */
  curve: Float64Array;
  selected: number | null;
  /** Where the camera is (eye) and what it looks at (gaze); null hides the marker. */
  eye: ArrayLike<number> | null;
  gaze: ArrayLike<number> | null;
  /** Which of the two moves along the curve (that one is drawn on the curve). */
  moving: 'eye' | 'gaze';
  /** Edges of the body as flat xyz pairs (drawn faintly for orientation). */
  bodyEdges: Float64Array | null;
  /** The keyboard cursor in world units of this view's axes; drawn only while it is set. */
  cursor?: [number, number] | null;
}

const DOT = 5; // visible radius of a handle, CSS px
const HIT = 12; // hit radius, CSS px: easier to grab than to see
const C_BG = rgba(255, 255, 255);
const C_GRID = rgba(236, 239, 244);
const C_AXIS = rgba(196, 203, 214);
const C_BODY = rgba(170, 176, 186);
const C_POLY = rgba(150, 165, 190);
const C_CURVE = rgba(36, 88, 198);

export class EditorView {
  readonly view: CanvasView;
  readonly element: HTMLElement;
  /** More drawing on the overlay under the handles (steps.ts: de Casteljau's levels); `css` maps a world point to CSS pixels. */
  extraOverlay: ((ctx: CanvasRenderingContext2D, css: (p: ArrayLike<number>) => [number, number]) => void) | null = null;
  private fb: Framebuffer;
  private scene: EditorScene | null = null;
  private readonly drag: Drag<number>;
  private readonly sx: number;
  private readonly sy: number;

  constructor(
    /** Indices of the world axes shown horizontally and vertically: [0, 1] top, [0, 2] side. */
    readonly axes: [number, number],
    /** World range shown: [uMin, uMax, vMin, vMax]. */
    readonly range: [number, number, number, number],
    width: number,
    height: number,
    label: string,
    private cb: EditorCallbacks,
    signal: AbortSignal,
  ) {
    this.fb = new Framebuffer(width, height);
    this.sx = width / (range[1] - range[0]);
    this.sy = height / (range[3] - range[2]);
    this.view = new CanvasView(this.fb, { label, toolbar: false });
    this.element = this.view.element;
    this.view.addOverlay((ctx) => this.drawOverlay(ctx));
    const c = this.view.canvas;
    c.style.cursor = 'crosshair';
    c.style.touchAction = 'none';
    c.addEventListener('pointermove', (e) => this.showCoords(e), { signal });
    this.drag = attachDrag<number>(c, {
      signal,
      cursor: { idle: cb.onAdd ? 'crosshair' : 'default' },
      over: (x, y) => this.hit(x, y) !== null,
      grab: ({ x, y, event }) => this.down(x, y, event),
      move: (i, { event }) => this.move(i, event),
      end: (i) => this.cb.onDragEnd(i),
    });
  }

  /** Window coordinates (y up, pixel units) of a world point. */
  private toWindow(p: ArrayLike<number>, o: number): [number, number] {
    return [(p[o + this.axes[0]] - this.range[0]) * this.sx, (p[o + this.axes[1]] - this.range[2]) * this.sy];
  }
  private toWorld(fx: number, fy: number): [number, number] {
    return [this.range[0] + fx / this.sx, this.range[2] + fy / this.sy];
  }

  /** The control point at (x, y) CSS pixels (nearest within the hit radius; the one drawn on top), or null. */
  private hit(x: number, y: number): number | null {
    if (!this.scene) return null;
    const pts = this.scene.points;
    const css = Array.from({ length: pts.length / 3 }, (_, i) => this.view.toCss(...this.toWindow(pts, i * 3)));
    const i = nearestHandle(css, x, y, HIT, true);
    return i < 0 ? null : i;
  }

  /** A press: grabs the control point under it, or adds a point / clears the selection. */
  private down(x: number, y: number, e: PointerEvent): number | null {
    const i = this.hit(x, y);
    this.view.canvas.focus();
    if (i !== null) {
      this.cb.onSelect(i);
      e.preventDefault();
      return i;
    }
    const p = this.view.toPixel(e);
    if (this.cb.onAdd && p.inside) {
      const [u, v] = this.toWorld(p.fx, p.fy);
      this.cb.onAdd(round2(u), round2(v));
    } else this.cb.onSelect(null);
    return null;
  }

  private showCoords(e: PointerEvent): void {
    const q = this.view.toPixel(e);
    const [wu, wv] = this.toWorld(q.fx, q.fy);
    this.view.coords.textContent = q.inside
      ? `${'xyz'[this.axes[0]]} = ${wu.toFixed(2)}, ${'xyz'[this.axes[1]]} = ${wv.toFixed(2)}`
      : '\u00a0';
  }

  private move(i: number, e: PointerEvent): void {
    const p = this.view.toPixel(e);
    const fx = Math.min(Math.max(p.fx, 0), this.fb.width),
      fy = Math.min(Math.max(p.fy, 0), this.fb.height);
    const [u, v] = this.toWorld(fx, fy);
    this.cb.onDrag(i, round2(u), round2(v));
  }

  get isDragging(): boolean {
    return this.drag.held !== null;
  }

  /** Redraws the lines into the framebuffer and the handles on the overlay. */
  draw(scene: EditorScene): void {
    this.scene = scene;
    const fb = this.fb;
    fb.clear(C_BG);
    const [u0, u1, v0, v1] = this.range;
    for (let u = Math.ceil(u0); u <= u1; u++) {
      const x = (u - u0) * this.sx;
      drawLine(fb, x, 0, x, fb.height - 1, u === 0 ? C_AXIS : C_GRID);
    }
    for (let v = Math.ceil(v0); v <= v1; v++) {
      const y = (v - v0) * this.sy;
      drawLine(fb, 0, y, fb.width - 1, y, v === 0 ? C_AXIS : C_GRID);
    }
    const e = scene.bodyEdges;
    if (e) {
      for (let k = 0; k + 5 < e.length; k += 6) {
        const [xa, ya] = this.toWindow(e, k),
          [xb, yb] = this.toWindow(e, k + 3);
        drawLine(fb, xa, ya, xb, yb, C_BODY);
      }
    }
    this.polyline(scene.points, C_POLY, false);
    this.polyline(scene.curve, C_CURVE, true);
    // With a coarse step the sampled points themselves are marked (6.3 step 4: "plot the points").
    if (scene.curve.length <= 3 * 60) {
      for (let k = 0; k < scene.curve.length; k += 3) {
        const [x, y] = this.toWindow(scene.curve, k);
        const px = Math.round(x),
          py = Math.round(y);
        for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) if (dx * dx + dy * dy < 8) fb.setPixel(px + dx, py + dy, C_CURVE);
      }
    }
    this.view.present();
  }

  private polyline(p: Float64Array, color: number, thick: boolean): void {
    const fb = this.fb;
    for (let k = 3; k < p.length; k += 3) {
      const [xa, ya] = this.toWindow(p, k - 3),
        [xb, yb] = this.toWindow(p, k);
      drawLine(fb, xa, ya, xb, yb, color);
      if (thick) {
        drawLine(fb, xa + 1, ya, xb + 1, yb, color);
        drawLine(fb, xa, ya + 1, xb, yb + 1, color);
      }
    }
  }

  private drawOverlay(ctx: CanvasRenderingContext2D): void {
    const s = this.scene;
    if (!s) return;
    const css = (p: ArrayLike<number>, o = 0) => {
      const [fx, fy] = this.toWindow(p, o);
      return this.view.toCss(fx, fy);
    };
    // The eye and the gaze: the moving one sits on the curve; a line shows the view direction.
    if (s.eye && s.gaze) {
      const [ex, ey] = css(s.eye),
        [gx, gy] = css(s.gaze);
      dashedLine(ctx, [ex, ey], [gx, gy], { color: 'rgba(214,110,0,0.85)', width: 1.5, dash: [5, 4] });
      ctx.fillStyle = '#d66e00';
      ctx.beginPath();
      ctx.arc(ex, ey, 7, 0, Math.PI * 2);
      ctx.fill();
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(ex, ey, 3, 0, Math.PI * 2);
      ctx.stroke();
      ctx.strokeStyle = '#d66e00';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(gx - 6, gy);
      ctx.lineTo(gx + 6, gy);
      ctx.moveTo(gx, gy - 6);
      ctx.lineTo(gx, gy + 6);
      ctx.stroke();
    }
    if (s.cursor && this.cb.onAdd) {
      // the keyboard cursor belongs to the view that adds points (the top view)
      const [fx, fy] = [(s.cursor[0] - this.range[0]) * this.sx, (s.cursor[1] - this.range[2]) * this.sy];
      const [cx, cy] = this.view.toCss(fx, fy);
      ctx.save();
      ctx.lineWidth = 2;
      ctx.strokeStyle = 'rgba(255,255,255,0.9)';
      ctx.strokeRect(cx - 9, cy - 9, 18, 18);
      ctx.strokeStyle = '#e06a00';
      ctx.strokeRect(cx - 8, cy - 8, 16, 16);
      ctx.beginPath();
      ctx.moveTo(cx - 14, cy);
      ctx.lineTo(cx - 4, cy);
      ctx.moveTo(cx + 4, cy);
      ctx.lineTo(cx + 14, cy);
      ctx.moveTo(cx, cy - 14);
      ctx.lineTo(cx, cy - 4);
      ctx.moveTo(cx, cy + 4);
      ctx.lineTo(cx, cy + 14);
      ctx.stroke();
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillStyle = '#b04a00';
      ctx.fillText(
        `${'xyz'[this.axes[0]]} = ${s.cursor[0]}, ${'xyz'[this.axes[1]]} = ${s.cursor[1]} (Enter adds a point)`,
        Math.min(cx + 12, this.view.canvas.clientWidth - 190),
        cy + 22 > this.view.canvas.clientHeight - 4 ? cy - 14 : cy + 22,
      );
      ctx.restore();
    }
    this.extraOverlay?.(ctx, (q) => css(q));
    ctx.font = '11px system-ui, sans-serif';
    for (let i = 0; i < s.points.length / 3; i++) {
      const [x, y] = css(s.points, i * 3);
      const sel = i === s.selected;
      ctx.fillStyle = sel ? '#b3261e' : '#1d232b';
      ctx.beginPath();
      ctx.arc(x, y, sel ? DOT + 1.5 : DOT, 0, Math.PI * 2);
      ctx.fill();
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1.5;
      ctx.stroke();
      ctx.fillStyle = '#5b6675';
      ctx.fillText(String(i), x + 8, y - 7);
    }
  }
}

function round2(v: number): number {
  return Math.round(v * 100) / 100;
}
