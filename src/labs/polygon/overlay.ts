// The canvas overlay: the vertices with the names the edge table gives them, the test point V,
// L and D of the walk's scanline (and where the other edges' lines cross it), the keyboard cursor and, in the overlay view, rings around the
// pixels where WebGL differs from our fill.
import type { CanvasView } from '../../ui/canvas-view.ts';
import { drawKeyboardCursor } from '../../ui/canvas-keys.ts';
import type { Params } from './params.ts';
import { vertexName, type StepInfo } from './model.ts';
import { crossings } from './walk.ts';

export interface OverlayState {
  step: StepInfo | null;
  diff: [number, number][];
  /** The keyboard cursor while the canvas is used by keys; `carrying` when it holds a vertex. */
  cursor: { x: number; y: number; carrying: boolean } | null;
}

export function drawOverlay(o: CanvasRenderingContext2D, v: CanvasView, p: Params, st: OverlayState): void {
  const z = v.zoom;
  o.font = '12px system-ui, sans-serif';
  p.pts.forEach(([x, y], i) => {
    const [cx, cy] = v.pixelCentre(x, y);
    o.fillStyle = i === 0 && !p.closed ? '#ffd24a' : '#ffffff';
    o.strokeStyle = '#0b3d91';
    o.lineWidth = 1.5;
    ring(o, cx, cy, Math.max(4, z * 1.2));
    o.fill();
    o.stroke();
    const name = vertexName(p, i);
    if (name) {
      o.fillStyle = '#0b3d91';
      o.fillText(name, cx + 7, cy - 6);
    } // a dropped repeat sits under its twin's label
  });
  testPoint(o, v, p.tx, p.ty);
  if (st.step) {
    otherCrossings(o, v, p, st.step);
    scanlineEnds(o, v, st.step);
  }
  if (st.cursor) drawKeyboardCursor(o, v, st.cursor.x, st.cursor.y, st.cursor.carrying ? '#0b3d91' : undefined);
  if (p.view === 'overlay') {
    o.strokeStyle = '#d0009a';
    o.lineWidth = 2;
    for (const [x, y] of st.diff.slice(0, 200)) {
      const [cx, cy] = v.pixelCentre(x, y);
      ring(o, cx, cy, Math.max(6, z * 1.2));
      o.stroke();
    }
  }
}

function ring(o: CanvasRenderingContext2D, cx: number, cy: number, r: number): void {
  o.beginPath();
  o.arc(cx, cy, r, 0, Math.PI * 2);
}

function testPoint(o: CanvasRenderingContext2D, v: CanvasView, x: number, y: number): void {
  const [cx, cy] = v.pixelCentre(x, y),
    r = Math.max(5, v.zoom * 2);
  o.strokeStyle = '#c01870';
  o.lineWidth = 2;
  o.beginPath();
  o.moveTo(cx - r, cy);
  o.lineTo(cx + r, cy);
  o.moveTo(cx, cy - r);
  o.lineTo(cx, cy + r);
  o.stroke();
  o.fillStyle = '#c01870';
  o.fillText('V', cx + r + 2, cy + 12);
}

function scanlineEnds(o: CanvasRenderingContext2D, v: CanvasView, s: StepInfo): void {
  o.strokeStyle = '#b35c00';
  o.fillStyle = '#b35c00';
  o.lineWidth = 2;
  for (const [name, x] of [
    ['L', s.L],
    ['D', s.D],
  ] as const) {
    const [cx, cy] = v.toCss(x, s.y + 0.5);
    o.beginPath();
    o.moveTo(cx, cy - 10);
    o.lineTo(cx, cy + 10);
    o.stroke();
    o.fillText(name, cx - 4, cy - 13);
  }
}

/** The other edges' lines crossing the walk's scanline (steps 12–14): a hollow ring and the edge's name, L-side ones blue, D-side ones orange. */
function otherCrossings(o: CanvasRenderingContext2D, v: CanvasView, p: Params, s: StepInfo): void {
  o.lineWidth = 1.5;
  o.font = '11px system-ui, sans-serif';
  for (const c of crossings(p, s.y)) {
    if (c.x === null || c.wins || c.x < -1 || c.x > v.framebuffer.width + 1) continue;
    const [cx, cy] = v.toCss(c.x, s.y + 0.5);
    o.strokeStyle = o.fillStyle = c.kind === 'L' ? '#3a6fd8' : '#b35c00';
    o.beginPath();
    o.arc(cx, cy, 4, 0, Math.PI * 2);
    o.stroke();
    o.fillText(`b${c.edge}`, cx - 6, cy + 16);
  }
}
