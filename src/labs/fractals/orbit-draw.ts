// Lab 8's orbit on a panel's overlay canvas (orbit.ts): z_0 … z_i as dots joined by lines, z_i
// highlighted (an arrow at the border when it lies outside the view), the eps circle |z| = eps, and
// the pixel under the cursor. The mapping is formula (1) backwards: point u0 of pixel x0 is drawn at
// the pixel's centre, as the marker of c is (verdict.ts). The geometry helpers are pure (tested).
import { windowPoint, epsCircleWhere, type FractalView } from '../../fractal/view.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import type { OrbitTrace } from '../../fractal/orbit-trace.ts';

/** At most this many points (the last ones up to the current step) are drawn. */
export const DRAWN_POINTS = 2000;

/** Whether window point (fx, fy) is on the view (w × h). */
export const onView = (fx: number, fy: number, w: number, h: number): boolean => fx >= 0 && fy >= 0 && fx <= w && fy <= h;

/**
 * A window point pulled in along the ray from the view's centre so that it lies within `reach`
 * view sizes of the centre (far points keep their direction; the canvas then draws sane numbers).
 */
export function pullIn(fx: number, fy: number, w: number, h: number, reach: number): [number, number] {
  const cx = w / 2,
    cy = h / 2;
  const dx = fx - cx,
    dy = fy - cy;
  const lim = reach * Math.max(w, h);
  const s = Math.max(Math.abs(dx), Math.abs(dy));
  if (!Number.isFinite(s)) return [cx + (Number.isNaN(dx) ? 0 : Math.sign(dx) * lim), cy + (Number.isNaN(dy) ? 0 : Math.sign(dy) * lim)];
  return s <= lim ? [fx, fy] : [cx + (dx / s) * lim, cy + (dy / s) * lim];
}

/** The point on the view's border (inset by `inset`) in the direction of (fx, fy) from the centre. */
export function borderPoint(fx: number, fy: number, w: number, h: number, inset: number): [number, number] {
  const cx = w / 2,
    cy = h / 2;
  const [px, py] = pullIn(fx, fy, w, h, 1e6);
  const dx = px - cx,
    dy = py - cy;
  const t = Math.min(Math.abs(dx) > 0 ? (cx - inset) / Math.abs(dx) : Infinity, Math.abs(dy) > 0 ? (cy - inset) / Math.abs(dy) : Infinity);
  return Number.isFinite(t) ? [cx + dx * t, cy + dy * t] : [cx, cy];
}

/** Strokes the path `trace` makes twice: a wide dark line under a narrow light one (visible on every palette). */
function haloStroke(o: CanvasRenderingContext2D, under: [number, string], over: [number, string], trace: () => void): void {
  for (const [lw, col] of [under, over]) {
    o.lineWidth = lw;
    o.strokeStyle = col;
    o.beginPath();
    trace();
    o.stroke();
  }
}

export interface OrbitDrawing {
  trace: OrbitTrace;
  /** The last point drawn (the current step; n − 1 for the whole orbit). */
  upto: number;
  /** Highlight z_upto (stepping). */
  current: boolean;
}

/** Draws the orbit (and the eps circle) on the overlay of the panel showing `v`. */
export function drawOrbit(o: CanvasRenderingContext2D, cv: CanvasView, v: FractalView, d: OrbitDrawing): void {
  const { trace: t, upto } = d;
  const W = v.width,
    H = v.height;
  const css = (i: number): [number, number] => {
    const [fx, fy] = windowPoint(v, t.re[i], t.im[i]);
    const [px, py] = pullIn(fx, fy, W, H, 50);
    return cv.toCss(px, py);
  };
  o.save();
  // the eps circle: dashed, white on a dark line, only where it crosses the view
  if (epsCircleWhere(v, t.eps) === 'crosses') {
    const [cx, cy] = cv.toCss(...windowPoint(v, 0, 0));
    const [ex] = cv.toCss(...windowPoint(v, t.eps, 0));
    const r = Math.abs(ex - cx);
    if (Number.isFinite(r) && r < 1e7) {
      o.setLineDash([6, 5]);
      haloStroke(o, [3, 'rgba(0,0,0,0.6)'], [1.5, '#ffffff'], () => o.arc(cx, cy, r, 0, 2 * Math.PI));
      o.setLineDash([]);
    }
  }
  const from = Math.max(0, upto - DRAWN_POINTS + 1);
  // the lines z_j → z_{j+1}, dark under light so they show on every palette
  haloStroke(o, [3.5, 'rgba(0,0,0,0.65)'], [1.5, '#00e5ff'], () => {
    for (let i = from; i <= upto; i++) {
      const [x, y] = css(i);
      if (i === from) o.moveTo(x, y);
      else o.lineTo(x, y);
    }
  });
  for (let i = from; i <= upto; i++) {
    const [fx, fy] = windowPoint(v, t.re[i], t.im[i]);
    if (!onView(fx, fy, W, H)) continue;
    const [x, y] = cv.toCss(fx, fy);
    o.fillStyle = 'rgba(0,0,0,0.75)';
    o.fillRect(x - 3, y - 3, 6, 6);
    o.fillStyle = i === 0 ? '#ffffff' : '#00e5ff';
    o.fillRect(x - 2, y - 2, 4, 4);
  }
  if (d.current) drawCurrent(o, cv, v, t, upto);
  o.restore();
}

function drawCurrent(o: CanvasRenderingContext2D, cv: CanvasView, v: FractalView, t: OrbitTrace, i: number): void {
  const W = v.width,
    H = v.height;
  const [fx, fy] = windowPoint(v, t.re[i], t.im[i]);
  const label = `z${subscript(i)}`;
  o.font = '13px system-ui, sans-serif';
  o.lineWidth = 3;
  if (onView(fx, fy, W, H)) {
    const [x, y] = cv.toCss(fx, fy);
    ring(o, x, y, 7);
    o.strokeStyle = 'rgba(0,0,0,0.8)';
    o.strokeText(label, x + 10, y - 8);
    o.fillStyle = '#ffb000';
    o.fillText(label, x + 10, y - 8);
    return;
  }
  // outside: an arrow at the border pointing to it
  const [bx, by] = borderPoint(fx, fy, W, H, 10 / Math.max(1, cv.toCss(1, 0)[0] - cv.toCss(0, 0)[0]));
  const [x, y] = cv.toCss(bx, by);
  const [cx, cy] = cv.toCss(W / 2, H / 2);
  const a = Math.atan2(y - cy, x - cx);
  for (const [lw, col] of [
    [5, 'rgba(0,0,0,0.8)'],
    [2.5, '#ffb000'],
  ] as const) {
    o.lineWidth = lw;
    o.strokeStyle = col;
    o.beginPath();
    o.moveTo(x - 16 * Math.cos(a), y - 16 * Math.sin(a));
    o.lineTo(x, y);
    o.moveTo(x - 8 * Math.cos(a - 0.5), y - 8 * Math.sin(a - 0.5));
    o.lineTo(x, y);
    o.lineTo(x - 8 * Math.cos(a + 0.5), y - 8 * Math.sin(a + 0.5));
    o.stroke();
  }
  const lx = Math.min(Math.max(x - 24 * Math.cos(a) - 10, 2), cv.toCss(W, 0)[0] - 30);
  const ly = Math.min(Math.max(y - 24 * Math.sin(a) + 4, 14), cv.toCss(0, 0)[1] - 4);
  o.lineWidth = 3;
  o.strokeStyle = 'rgba(0,0,0,0.8)';
  o.strokeText(label, lx, ly);
  o.fillStyle = '#ffb000';
  o.fillText(label, lx, ly);
}

function ring(o: CanvasRenderingContext2D, x: number, y: number, r: number): void {
  o.lineWidth = 4.5;
  o.strokeStyle = 'rgba(0,0,0,0.8)';
  o.beginPath();
  o.arc(x, y, r, 0, 2 * Math.PI);
  o.stroke();
  o.lineWidth = 2.5;
  o.strokeStyle = '#ffb000';
  o.stroke();
}

/** The pixel under the cursor, the one a click would trace: a white ring on a dark one. */
export function drawHover(o: CanvasRenderingContext2D, cv: CanvasView, x0: number, y0: number): void {
  const [x, y] = cv.pixelCentre(x0, y0);
  o.save();
  o.lineWidth = 4;
  o.strokeStyle = 'rgba(0,0,0,0.7)';
  o.beginPath();
  o.arc(x, y, 6, 0, 2 * Math.PI);
  o.stroke();
  o.lineWidth = 1.5;
  o.strokeStyle = '#ffffff';
  o.stroke();
  o.restore();
}

const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** 12 → "₁₂". */
const subscript = (i: number): string =>
  String(i)
    .split('')
    .map((c) => SUB[Number(c)])
    .join('');
