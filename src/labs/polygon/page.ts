// Lab 3, #/polygon: a convex polygon by clicks or fields; its edge equations (3.1), orientation
// (3.2, reversed when counter-clockwise), the point test (3.3) and the scanline fill (3.4) with a
// step mode showing L and D, beside WebGL filling the same polygon as a triangle fan.
import { analysePolygon, testPoint, pointMessage, orientationMessage, type Point, type PolygonAnalysis } from '../../raster/polygon.ts';
import { fillConvexPolygon, walkScanlines, scanlineRange } from '../../raster/polygon-fill.ts';
import { drawLine } from '../../raster/line.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { diffFramebuffers } from '../../raster/diff.ts';
import { rgba, WHITE } from '../../raster/color.ts';
import { formatNumber } from '../../math/common.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select, checkbox, button } from '../../ui/dom.ts';
import { readParams, writeParams, type Schema, type Values } from '../../formats/params.ts';
import { parseNumberList } from '../../formats/numlist.ts';
import type { PageContext } from '../types.ts';
import { createGlFill } from '../../gl/window.ts';
import { canvasKeys, drawKeyboardCursor } from '../../ui/canvas-keys.ts';
import { attachDrag, nearestHandle } from '../../ui/drag.ts';
import { vertexFileControls } from './file-ui.ts';
import './polygon.css';
import { edgeTable } from './table.ts';

export const WIDTH = 360,
  HEIGHT = 380;
/**
 * The most vertices the page takes (clicks, keys, the field, a link, a file). Set by what stays
 * readable (a table row per edge, every vertex in the link, ≤ 64 × 8 characters), far below what
 * would slow a redraw (bench/polygon-limits.bench.ts: 0.03 ms at 64, 32 ms at 2000 vertices).
 */
export const MAX_VERTICES = 64;
export const EXAMPLE: Point[] = [
  [50, 200],
  [150, 350],
  [300, 150],
  [100, 50],
];

/** "x,y x,y …" or a flat comma list; whole numbers inside the canvas; null when not that. */
export function parseVertexList(text: string): Point[] | null {
  const v = parseNumberList(text);
  if (!v || v.length % 2 || v.length / 2 > MAX_VERTICES) return null;
  const out: Point[] = [];
  for (let i = 0; i < v.length; i += 2) {
    const x = v[i],
      y = v[i + 1];
    if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= WIDTH || y >= HEIGHT) return null;
    out.push([x, y]);
  }
  return out;
}
const formatVertices = (pts: readonly Point[], sep = ',') => pts.map(([x, y]) => `${x},${y}`).join(sep);

export const schema = {
  pts: {
    type: 'custom',
    default: EXAMPLE.map((p) => [p[0], p[1]] as Point),
    parse: (t: string) => (t.trim() === '' ? [] : parseVertexList(t)),
    format: (v: Point[]) => formatVertices(v),
  },
  closed: { type: 'bool', default: true },
  tx: { type: 'number', default: 150, min: 0, max: WIDTH - 1, int: true },
  ty: { type: 'number', default: 200, min: 0, max: HEIGHT - 1, int: true },
  mode: { type: 'enum', default: 'vertex', options: ['vertex', 'test'] },
  fill: { type: 'bool', default: true },
  view: { type: 'enum', default: 'ours', options: ['ours', 'overlay'] },
  step: { type: 'number', default: -1, min: -1, max: HEIGHT - 1, int: true },
  zoom: { type: 'number', default: 2, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
} satisfies Schema;
type Params = Values<typeof schema>;

const FILL = rgba(150, 190, 245),
  OUTLINE = rgba(20, 30, 60),
  OURS_ONLY = rgba(215, 30, 30),
  GL_ONLY = rgba(36, 110, 235),
  STEP_ROW = rgba(255, 200, 60);

export function mount(root: HTMLElement, ctx: PageContext): void {
  let p!: Params;
  const load = (q: URLSearchParams) => {
    const { values, problems } = readParams(schema, q);
    p = values as Params;
    for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
    if (problems.some((pr) => pr.startsWith('pts:')))
      ctx.notice(`A polygon in a link is at most ${MAX_VERTICES} whole-number vertices x,y with 0 ≤ x < ${WIDTH}, 0 ≤ y < ${HEIGHT}.`);
  };
  load(ctx.query);
  const save = () => ctx.setQuery(writeParams(schema, p));

  const display = new Framebuffer(WIDTH, HEIGHT),
    ours = new Framebuffer(WIDTH, HEIGHT);
  const view = new CanvasView(display, {
    zoom: p.zoom,
    grid: p.grid,
    label: 'polygon canvas',
    exportName: 'polygon.png',
    keepInView: () => {
      // a zoom change keeps the polygon on screen
      if (!p.pts.length) return null;
      const xs = p.pts.map((q) => q[0]),
        ys = p.pts.map((q) => q[1]);
      return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
    },
  });
  view.canvas.id = 'poly-canvas';
  view.canvas.style.cursor = 'crosshair';
  const glr = createGlFill(WIDTH, HEIGHT);
  if (glr.ok) ctx.onCleanup(() => glr.value.dispose());
  else ctx.notice(glr.error, 'warn');
  const gl = glr.ok ? glr.value : null;

  // Controls -----------------------------------------------------------------------------------
  const listInput = h('input', {
    type: 'text',
    id: 'poly-vertices',
    'aria-label': 'vertices x,y x,y …',
    spellcheck: 'false',
    style: 'width:28em',
  });
  const listError = h('span', { class: 'disagree', id: 'poly-vertices-error', style: 'font-size:13px' });
  listInput.addEventListener('input', () => {
    const t = listInput.value.trim();
    const v = t === '' ? [] : parseVertexList(t.replace(/\s+/g, ' '));
    listInput.classList.toggle('invalid', !v);
    listError.textContent = v
      ? ''
      : `Write whole-number pairs x,y separated by spaces, with 0 ≤ x < ${WIDTH}, 0 ≤ y < ${HEIGHT} (at most ${MAX_VERTICES}).`;
    if (v) {
      p.pts = v;
      p.step = -1;
      save();
      render(false);
    }
  });
  const limitMsg = h('p', { id: 'poly-limit', class: 'result bad', role: 'status', style: 'font-size:13px;margin:4px 0;display:none' });
  const tField = (k: 'tx' | 'ty') =>
    numberField(
      k === 'tx' ? 'x' : 'y',
      p[k],
      (v) => {
        p[k] = v;
        save();
        render();
      },
      {
        id: `poly-${k}`,
        int: true,
        min: 0,
        max: k === 'tx' ? WIDTH - 1 : HEIGHT - 1,
        width: '4.5em',
        onInvalid: (why) => {
          limitMsg.textContent = why
            ? `Test point ${k === 'tx' ? 'x' : 'y'}: ${why} (the canvas is ${WIDTH} × ${HEIGHT} pixels); V stays where it was.`
            : '';
          limitMsg.style.display = why ? '' : 'none';
        },
      },
    );
  const tx = tField('tx'),
    ty = tField('ty');
  const modeSel = select(
    'click adds',
    [
      ['vertex', 'vertices'],
      ['test', 'the test point'],
    ],
    p.mode,
    (v) => {
      p.mode = v;
      save();
    },
  );
  const viewSel = select(
    'view',
    [
      ['ours', 'our scanline fill'],
      ['overlay', 'overlay with WebGL, differences marked'],
    ],
    p.view,
    (v) => {
      p.view = v;
      save();
      render();
    },
  );
  modeSel.querySelector('select')!.id = 'poly-mode';
  viewSel.querySelector('select')!.id = 'poly-view';
  const fillBox = checkbox('fill', p.fill, (v) => {
    p.fill = v;
    save();
    render();
  });
  const closeBtn = button('Close polygon', () => closePolygon(), { id: 'poly-close' });
  const hint = h('span', { id: 'poly-hint', class: 'muted', style: 'font-size:13px;margin-left:8px' });
  const stepOut = h('span', { id: 'poly-step', class: 'mono', style: 'font-size:13px' });
  const stepBar = h(
    'div',
    { style: 'margin-top:6px' },
    h('span', { class: 'muted', text: 'scanlines: ' }),
    button('◀', () => stepBy(-1), { class: 'small', id: 'poly-step-prev', title: 'previous scanline' }),
    button('▶', () => stepBy(1), { class: 'small', id: 'poly-step-next', title: 'next scanline (starts at y_min)' }),
    button(
      'all',
      () => {
        p.step = -1;
        save();
        render();
      },
      { class: 'small', id: 'poly-step-all' },
    ),
    ' ',
    stepOut,
    hint,
  );

  const msgOrientation = h('p', { id: 'poly-orientation' }),
    msgShape = h('p', { id: 'poly-shape' });
  const msgTest = h('p', { id: 'poly-test', class: 'result' });
  const diffOut = h('div', { id: 'poly-diff' });
  const tableBox = h('div', {});
  const files = vertexFileControls({
    limits: { width: WIDTH, height: HEIGHT, maxVertices: MAX_VERTICES },
    get: () => ({ pts: p.pts, closed: p.closed, test: [p.tx, p.ty] }),
    set: (f) => {
      if (document.activeElement === tx.input || document.activeElement === ty.input || document.activeElement === listInput)
        (document.activeElement as HTMLElement).blur(); // the file wins over half-typed text
      p.pts = f.pts;
      p.closed = f.closed;
      if (f.test) [p.tx, p.ty] = f.test;
      p.step = -1;
      save();
      render();
    },
    dropTarget: view.element,
    signal: ctx.signal,
  });
  root.classList.add('poly-page');

  root.append(
    h('h1', { text: 'Lab 3: convex polygon — edges, point test, scanline fill' }),
    h('p', {
      class: 'lead',
      text: 'Click to add vertices; close the polygon by clicking the first vertex, double-clicking or pressing Enter. Drag a vertex to move it, Backspace removes the last one. Shift-click (or switch the click mode) to place the test point V. With the keyboard: Tab to the canvas, move the cursor with the arrow keys and press Enter or Space to add a vertex (on V0 it closes); the keys are listed under “About this lab”.',
    }),
    h(
      'section',
      { class: 'panel' },
      h(
        'div',
        {},
        h('label', { class: 'field' }, h('span', { text: 'vertices' }), listInput),
        closeBtn,
        ' ',
        button(
          'Clear',
          () => {
            p.pts = [];
            p.closed = false;
            p.step = -1;
            save();
            render();
          },
          { id: 'poly-clear' },
        ),
        ' ',
        listError,
      ),
      h('div', {}, h('span', { class: 'muted', text: 'test point V ' }), tx.el, ty.el, modeSel, viewSel, fillBox),
      stepBar,
      limitMsg,
      files.el,
      files.message,
    ),
    h(
      'div',
      { class: 'row' },
      view.element,
      h(
        'section',
        { class: 'panel grow', style: 'max-width:520px' },
        msgOrientation,
        msgShape,
        msgTest,
        diffOut,
        tableBox,
        h('p', {
          class: 'muted',
          style: 'font-size:13px',
          text: 'Fill rule: pixel (x, y) is painted when the point (x, y), its centre, is inside the polygon or on a left or bottom edge; a centre on a right or top edge is not. On a scanline that is L ≤ x < D. WebGL fills the same pixels (its rasterizer owns left and bottom edges in these y-up coordinates), and two polygons that share an edge paint each of its pixels exactly once.',
        }),
      ),
    ),
  );
  view.element.querySelector('select.zoom')?.addEventListener('change', () => {
    p.zoom = view.zoom;
    save();
  });
  view.element.querySelector('input[aria-label="pixel grid"]')?.addEventListener('change', (e) => {
    p.grid = (e.target as HTMLInputElement).checked;
    save();
  });

  let analysis: PolygonAnalysis | null = null;
  /** The name of the i-th vertex of the list as typed or clicked: V_k of the edge table once the polygon is analysed (after a reversal V0 is the table's V0), the click order while it is open; '' for a dropped repeat. */
  const vertexName = (i: number): string => {
    if (!analysis || analysis.source.length === 0) return `V${i}`;
    const k = analysis.source.indexOf(i);
    return k < 0 ? '' : `V${k}`;
  };
  let stepInfo: { y: number; L: number; D: number; from: number; to: number } | null = null;
  let diffPixels: [number, number][] = [];

  function closePolygon(): void {
    if (p.closed || p.pts.length < 3) return;
    p.closed = true;
    p.step = -1;
    save();
    render();
  }
  function stepBy(d: number): void {
    if (!analysis?.convex) return;
    const [y0, y1] = scanlineRange(analysis.vertices);
    p.step = p.step < 0 ? y0 : Math.max(y0, Math.min(y1, p.step + d));
    save();
    render();
  }

  function render(updateList = true): void {
    hint.textContent = '';
    if (updateList && document.activeElement !== listInput) {
      listInput.value = formatVertices(p.pts, ' ');
      listInput.classList.remove('invalid');
      listError.textContent = '';
    }
    tx.set(p.tx);
    ty.set(p.ty);
    closeBtn.disabled = p.closed || p.pts.length < 3;
    analysis = p.closed ? analysePolygon(p.pts) : null;
    const a = analysis;
    display.clear(WHITE);
    diffPixels = [];
    stepInfo = null;
    const dc = display.color;
    let fillNote = '';
    if (a?.convex) {
      if (p.step >= 0) {
        const [y0, y1] = scanlineRange(a.vertices);
        if (p.step < y0 || p.step > y1) p.step = -1;
      }
      ours.clear(0);
      fillConvexPolygon(ours, a.vertices, WHITE);
      let glFb: Framebuffer | null = null;
      if (gl) {
        glFb = gl.draw(a.vertices);
        const d = diffFramebuffers(ours, glFb, { alpha: true, tolerance: 127, listLimit: 200 });
        diffPixels = d.pixels;
        renderDiff(d.count);
      } else renderDiff(null);
      if (p.view === 'overlay' && glFb) {
        const oc = ours.color,
          gc = glFb.color;
        for (let i = 0; i < dc.length; i++) {
          const o = oc[i] >>> 24 > 127,
            w = gc[i] >>> 24 > 127;
          if (o || w) dc[i] = o && w ? FILL : o ? OURS_ONLY : GL_ONLY;
        }
      } else if (p.fill) {
        fillConvexPolygon(display, a.vertices, FILL, p.step >= 0 ? p.step : Infinity);
      }
      if (p.step >= 0) {
        walkScanlines(a.vertices, (y, from, to, L, D) => {
          if (y === p.step) stepInfo = { y, L, D, from, to };
        });
        const s = stepInfo as { y: number; from: number; to: number } | null;
        if (s && p.view !== 'overlay')
          for (let x = Math.max(0, s.from); x <= Math.min(WIDTH - 1, s.to); x++) display.setPixel(x, s.y, STEP_ROW);
      }
    } else {
      renderDiff(undefined);
      fillNote = p.closed ? '' : 'The polygon is open: it is filled once it is closed.';
    }
    // Outline (Bresenham), closed or not.
    const n = p.pts.length;
    for (let i = 0; i + 1 < n || (p.closed && i < n && n > 1); i++) {
      const [x0, y0] = p.pts[i],
        [x1, y1] = p.pts[(i + 1) % n];
      drawLine(display, x0, y0, x1, y1, OUTLINE);
    }
    void dc;
    view.setZoom(p.zoom);
    view.setGrid(p.grid);
    view.present();
    describe(fillNote);
  }

  function renderDiff(count: number | null | undefined): void {
    clear(diffOut);
    if (count === undefined) return;
    if (count === null) {
      diffOut.append(h('p', { class: 'muted', text: 'WebGL2 is not available, so there is no comparison.' }));
      return;
    }
    diffOut.append(
      h('p', {}, 'Pixels where WebGL’s triangle fan differs from our fill: ', h('strong', { id: 'poly-diff-count', text: String(count) })),
    );
    if (count > 0)
      diffOut.append(
        h('p', {
          class: 'muted',
          style: 'font-size:13px',
          text: `first: ${diffPixels
            .slice(0, 8)
            .map(([x, y]) => `(${x},${y})`)
            .join(' ')}`,
        }),
      );
  }

  function describe(fillNote: string): void {
    const a = analysis;
    clear(tableBox);
    msgShape.className = '';
    if (!a) {
      msgOrientation.textContent =
        p.pts.length === 0
          ? 'No vertices yet: click in the canvas to add V0.'
          : `${p.pts.length} ${p.pts.length === 1 ? 'vertex' : 'vertices'} so far. ${fillNote}`;
      msgShape.textContent =
        p.pts.length >= 3
          ? 'Close it by clicking V0, double-clicking, pressing Enter or the Close button.'
          : 'A polygon needs at least three vertices.';
      msgTest.textContent = 'The point test runs when the polygon is closed.';
      msgTest.classList.add('bad');
      stepOut.textContent = '';
      return;
    }
    if (a.shape === 'too-few' || a.shape === 'collinear') {
      msgOrientation.textContent = a.dropped ? `${a.dropped} repeated vertex${a.dropped > 1 ? 'es were' : ' was'} ignored.` : '';
      msgShape.textContent = `Degenerate polygon: ${a.reason}. It is drawn in outline only, not filled or tested.`;
      msgShape.className = 'disagree';
    } else {
      msgOrientation.textContent =
        orientationMessage(a) + (a.dropped ? ` ${a.dropped} repeated vertex${a.dropped > 1 ? 'es were' : ' was'} ignored.` : '');
      msgShape.textContent = a.convex
        ? 'The polygon is convex.'
        : `The polygon is ${a.reason}. It is drawn in outline only, not filled or tested as a convex polygon.`;
      msgShape.className = a.convex ? 'agree' : 'disagree';
    }
    tableBox.append(h('div', { style: 'overflow-x:auto;max-width:100%' }, edgeTable(a)));
    if (a.convex) {
      const r = testPoint(a.edges, p.tx, p.ty);
      msgTest.textContent = `V = (${p.tx}, ${p.ty}): ${pointMessage(r)}`;
      msgTest.classList.toggle('bad', r === 'outside');
    } else {
      msgTest.textContent = 'No point test: the polygon is not convex.';
      msgTest.classList.add('bad');
    }
    const s = stepInfo as { y: number; L: number; D: number; from: number; to: number } | null;
    stepOut.textContent = !a.convex
      ? 'the fill needs a convex polygon'
      : !s
        ? 'all scanlines filled; ▶ walks them one by one from y_min'
        : `y = ${s.y}: L = ${formatNumber(s.L, 4)}, D = ${formatNumber(s.D, 4)} → ${s.from <= s.to ? `pixels x = ${s.from} … ${s.to}` : 'no pixel (L ≥ D)'}`;
  }

  // Overlay: vertices with labels, the test point, L and D of the current scanline, diff rings.
  view.addOverlay((o, v) => {
    const z = v.zoom;
    o.font = '12px system-ui, sans-serif';
    p.pts.forEach(([x, y], i) => {
      const [cx, cy] = v.pixelCentre(x, y);
      o.fillStyle = i === 0 && !p.closed ? '#ffd24a' : '#ffffff';
      o.strokeStyle = '#0b3d91';
      o.lineWidth = 1.5;
      o.beginPath();
      o.arc(cx, cy, Math.max(4, z * 1.2), 0, Math.PI * 2);
      o.fill();
      o.stroke();
      const name = vertexName(i);
      if (name) {
        o.fillStyle = '#0b3d91';
        o.fillText(name, cx + 7, cy - 6);
      } // a dropped repeat sits under its twin's label
    });
    {
      const [cx, cy] = v.pixelCentre(p.tx, p.ty),
        r = Math.max(5, z * 2);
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
    const s = stepInfo as { y: number; L: number; D: number } | null;
    if (s) {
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
    if (keys.active) drawKeyboardCursor(o, v, cur[0], cur[1], grab >= 0 ? '#0b3d91' : undefined);
    if (p.view === 'overlay') {
      o.strokeStyle = '#d0009a';
      o.lineWidth = 2;
      for (const [x, y] of diffPixels.slice(0, 200)) {
        const [cx, cy] = v.pixelCentre(x, y);
        o.beginPath();
        o.arc(cx, cy, Math.max(6, z * 1.2), 0, Math.PI * 2);
        o.stroke();
      }
    }
  });

  // Pointer and keys --------------------------------------------------------------------------
  const hit = (x: number, y: number): number =>
    nearestHandle(
      p.pts.map(([px, py]) => view.pixelCentre(px, py)),
      x,
      y,
      Math.max(8, view.zoom * 2),
    );
  attachDrag<number>(view.canvas, {
    signal: ctx.signal,
    cursor: { idle: 'crosshair' },
    grab: ({ x, y, event }) => {
      const q = view.toPixel(event);
      if (!q.inside) return null;
      view.canvas.focus({ preventScroll: true });
      cur[0] = q.x;
      cur[1] = q.y; // the keyboard cursor continues from the last click
      if (event.shiftKey || p.mode === 'test') {
        p.tx = q.x;
        p.ty = q.y;
        save();
        render();
        return null;
      }
      const i = hit(x, y);
      if (i === 0 && !p.closed && p.pts.length >= 3) {
        closePolygon();
        return null;
      }
      if (i >= 0) return i;
      if (p.closed) hint.textContent = 'The polygon is closed: drag a vertex, Shift-click to move V, or Clear to start a new one.';
      else if (p.pts.length >= MAX_VERTICES) hint.textContent = `At most ${MAX_VERTICES} vertices.`;
      else {
        p.pts = [...p.pts, [q.x, q.y]];
        save();
        render();
      }
      return null;
    },
    move: (drag, { event }) => {
      const q = view.toPixel(event);
      const x = Math.max(0, Math.min(WIDTH - 1, q.x)),
        y = Math.max(0, Math.min(HEIGHT - 1, q.y));
      if (p.pts[drag][0] === x && p.pts[drag][1] === y) return;
      p.pts = p.pts.map((pt, k) => (k === drag ? [x, y] : pt));
      p.step = -1;
      render();
    },
    end: () => save(),
  });
  view.canvas.addEventListener('dblclick', () => closePolygon(), { signal: ctx.signal });
  // Keys on the page outside any control (as before): Enter closes, Backspace removes the last vertex.
  window.addEventListener(
    'keydown',
    (e) => {
      const t = e.target as HTMLElement | null;
      if (t && t !== document.body && t !== document.documentElement) return;
      if (e.key === 'Enter') {
        closePolygon();
        e.preventDefault();
      } else if (e.key === 'Backspace' && p.pts.length) {
        undo();
        e.preventDefault();
      }
    },
    { signal: ctx.signal },
  );
  function undo(): void {
    grab = -1;
    p.pts = p.pts.slice(0, -1);
    p.closed = false;
    p.step = -1;
    save();
    render();
  }

  // Keys on the canvas: a keyboard cursor (shown only while the canvas has keyboard focus).
  const cur: [number, number] = p.pts.length
    ? [p.pts[p.pts.length - 1][0], p.pts[p.pts.length - 1][1]]
    : [Math.floor(WIDTH / 2), Math.floor(HEIGHT / 2)];
  const where = () => `cursor x = ${cur[0]}, y = ${cur[1]}`;
  const keys = canvasKeys(view, {
    signal: ctx.signal,
    onActiveChange: (on) => {
      if (!on && grab >= 0) drop();
      view.drawOverlay();
      if (on) keys.announce(where());
    },
    onArrow: (dx, dy) => {
      cur[0] = Math.max(0, Math.min(WIDTH - 1, cur[0] + dx));
      cur[1] = Math.max(0, Math.min(HEIGHT - 1, cur[1] + dy));
      if (grab >= 0 && grab < p.pts.length) {
        // a picked-up vertex goes with the cursor
        p.pts = p.pts.map((pt, k) => (k === grab ? [cur[0], cur[1]] : pt));
        p.step = -1;
        render();
        keys.announce(`${vertexName(grab) || `V${grab}`} = (${cur[0]}, ${cur[1]})`);
        return;
      }
      view.drawOverlay();
      keys.announce(where());
    },
    onKey: (e, wasActive) => {
      const k = e.key;
      if (k === 'Enter' && !wasActive) {
        closePolygon();
        return 'handled';
      } // focused by the mouse: as before
      if (k === 'Enter' || k === ' ') {
        keyClick();
        return true;
      }
      if (k === 'Escape' && grab >= 0) {
        drop();
        return true;
      }
      if (k === 't' || k === 'T') {
        p.tx = cur[0];
        p.ty = cur[1];
        save();
        render();
        keys.announce(`test point V = (${p.tx}, ${p.ty})`);
        return true;
      }
      if (k === 'c' || k === 'C') {
        closePolygon();
        keys.announce(p.closed ? 'polygon closed' : 'a polygon needs three vertices');
        return 'handled';
      }
      if (k === 'Home') {
        if (p.pts.length) {
          cur[0] = p.pts[0][0];
          cur[1] = p.pts[0][1];
          view.drawOverlay();
          keys.announce(`${where()} (on V0)`);
        }
        return true;
      }
      if (k === 'Backspace') {
        if (p.pts.length) {
          undo();
          keys.announce(`${p.pts.length} vertices`);
        }
        return 'handled';
      }
      if (k === 'Delete') {
        grab = -1;
        p.pts = [];
        p.closed = false;
        p.step = -1;
        save();
        render();
        keys.announce('cleared');
        return 'handled';
      }
      if (k === ']' || k === '[') {
        stepBy(k === ']' ? 1 : -1);
        keys.announce(stepOut.textContent ?? '');
        return 'handled';
      }
      if (k === '\\') {
        p.step = -1;
        save();
        render();
        keys.announce('all scanlines');
        return 'handled';
      }
      return false;
    },
  });
  /** Enter / Space on the canvas: what a click at the cursor does. */
  let grab = -1; // the vertex the arrow keys carry (picked up by Enter / Space on it), or -1
  function drop(): void {
    const i = grab;
    grab = -1;
    save();
    render();
    keys.announce(`${vertexName(i) || `V${i}`} put down at (${cur[0]}, ${cur[1]})`);
  }
  function keyClick(): void {
    if (grab >= 0) {
      drop();
      return;
    }
    const [x, y] = cur;
    if (p.mode === 'test') {
      p.tx = x;
      p.ty = y;
      save();
      render();
      keys.announce(`test point V = (${x}, ${y})`);
      return;
    }
    const onFirst = p.pts.length > 0 && p.pts[0][0] === x && p.pts[0][1] === y;
    if (onFirst && !p.closed && p.pts.length >= 3) {
      closePolygon();
      keys.announce('polygon closed');
      return;
    }
    const on = p.pts.findIndex(([vx, vy]) => vx === x && vy === y);
    if (on >= 0) {
      grab = on;
      view.drawOverlay();
      keys.announce(`${vertexName(on) || `V${on}`} picked up: the arrow keys move it, Enter, Space or Escape puts it down`);
      return;
    }
    if (p.closed) {
      hint.textContent = 'The polygon is closed: Enter on a vertex picks it up, Delete clears, T moves V, Backspace reopens.';
      keys.announce(hint.textContent);
      return;
    }
    if (p.pts.length >= MAX_VERTICES) {
      hint.textContent = `At most ${MAX_VERTICES} vertices.`;
      keys.announce(hint.textContent);
      return;
    }
    p.pts = [...p.pts, [x, y]];
    save();
    render();
    keys.announce(`V${p.pts.length - 1} = (${x}, ${y})`);
  }

  ctx.onQueryChange((q) => {
    ctx.clearNotices();
    load(q);
    (modeSel.querySelector('select') as HTMLSelectElement).value = p.mode;
    (viewSel.querySelector('select') as HTMLSelectElement).value = p.view;
    (fillBox.querySelector('input') as HTMLInputElement).checked = p.fill;
    render();
  });
  render();
}
