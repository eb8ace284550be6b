// Lab 2, #/line: Bresenham's line (integer, every octant; or the float procedure of 2.6.1) beside
// WebGL gl.LINES drawn 20 pixels higher (step 3 of 2.5), or both at one place with the differing
// pixels marked and counted.
import { bresenham } from '../../raster/line.ts';
import { bresenhamFloat, floatProcedureLimit } from '../../raster/line-float.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba, WHITE } from '../../raster/color.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select } from '../../ui/dom.ts';
import { readParams, writeParams, type Schema, type Values } from '../../formats/params.ts';
import type { PageContext } from '../types.ts';
import { createGlLine } from '../../gl/window.ts';
import { compareLines, type LineComparison } from '../../raster/diff.ts';
import { canvasKeys } from '../../ui/canvas-keys.ts';
import { attachDrag } from '../../ui/drag.ts';

export const WIDTH = 400,
  HEIGHT = 250;
/** Step 3 of 2.5: WebGL draws from (x1, y1 + 20) to (x2, y2 + 20). */
export const GL_OFFSET = 20;

export const schema = {
  x1: { type: 'number', default: 10, min: 0, max: WIDTH - 1, int: true },
  y1: { type: 'number', default: 10, min: 0, max: HEIGHT - 1, int: true },
  x2: { type: 'number', default: 200, min: 0, max: WIDTH - 1, int: true },
  y2: { type: 'number', default: 100, min: 0, max: HEIGHT - 1, int: true },
  algo: { type: 'enum', default: 'integer', options: ['integer', 'float'] },
  view: { type: 'enum', default: 'offset', options: ['offset', 'overlay'] },
  zoom: { type: 'number', default: 2, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
} satisfies Schema;
type Params = Values<typeof schema>;

const INK = rgba(20, 24, 30),
  GL_INK = rgba(36, 110, 235),
  BOTH = rgba(70, 70, 70),
  OURS_ONLY = rgba(215, 30, 30);
const css = (c: number) => `rgb(${c & 255},${(c >>> 8) & 255},${(c >>> 16) & 255})`;
const swatch = (c: number, text: string) =>
  h(
    'span',
    { class: 'legend-item', style: 'margin-right:14px;white-space:nowrap' },
    h('span', { style: `display:inline-block;width:12px;height:12px;margin-right:5px;vertical-align:-1px;background:${css(c)}` }),
    text,
  );

export function mount(root: HTMLElement, ctx: PageContext): void {
  let p!: Params;
  const load = (q: URLSearchParams) => {
    const { values, problems } = readParams(schema, q);
    p = values as Params;
    for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  };
  load(ctx.query);
  const save = () => ctx.setQuery(writeParams(schema, p));

  const ours = new Framebuffer(WIDTH, HEIGHT); // white where our line is, for the comparison
  const display = new Framebuffer(WIDTH, HEIGHT);
  const view = new CanvasView(display, {
    zoom: p.zoom,
    grid: p.grid,
    label: 'line canvas: our line and the WebGL line',
    exportName: 'line.png',
    // a zoom change keeps our line (and WebGL's copy 20 pixels higher) on screen
    keepInView: () => [
      Math.min(p.x1, p.x2),
      Math.min(p.y1, p.y2),
      Math.max(p.x1, p.x2),
      Math.min(HEIGHT - 1, Math.max(p.y1, p.y2) + (p.view === 'offset' ? GL_OFFSET : 0)),
    ],
  });
  view.canvas.id = 'line-canvas';
  view.canvas.style.cursor = 'crosshair';
  const glr = createGlLine(WIDTH, HEIGHT);
  if (glr.ok) ctx.onCleanup(() => glr.value.dispose());
  else ctx.notice(glr.error, 'warn');
  const gl = glr.ok ? glr.value : null;

  // Fields ------------------------------------------------------------------------------------
  // Limit: the end points lie on the 400 × 250 canvas (a line of at most 400 pixels, drawn at once).
  const limitMsg = h('p', { id: 'line-limit', class: 'result bad', role: 'status', style: 'font-size:13px;margin:4px 0;display:none' });
  const bad = new Map<string, string>();
  const field = (k: 'x1' | 'y1' | 'x2' | 'y2', label: string) =>
    numberField(
      label,
      p[k],
      (v) => {
        p[k] = v;
        save();
        render();
      },
      {
        id: `line-${k}`,
        int: true,
        min: 0,
        max: k[0] === 'x' ? WIDTH - 1 : HEIGHT - 1,
        width: '4.5em',
        onInvalid: (why) => {
          if (why) bad.set(k, why);
          else bad.delete(k);
          limitMsg.textContent =
            [...bad].map(([f, w]) => `${f}: ${w}`).join('; ') +
            (bad.size ? ` (the canvas is ${WIDTH} × ${HEIGHT} pixels); the line keeps its last valid end points.` : '');
          limitMsg.style.display = bad.size ? '' : 'none';
        },
      },
    );
  const fields = { x1: field('x1', 'x1'), y1: field('y1', 'y1'), x2: field('x2', 'x2'), y2: field('y2', 'y2') };
  const algoSel = select(
    'algorithm',
    [
      ['integer', 'Bresenham, integers only (2.7)'],
      ['float', 'floating point, 0–45° only (2.6.1)'],
    ],
    p.algo,
    (v) => {
      p.algo = v;
      save();
      render();
    },
  );
  const viewSel = select(
    'view',
    [
      ['offset', 'WebGL 20 px higher (2.5, step 3)'],
      ['overlay', 'overlay: same place, differences marked'],
    ],
    p.view,
    (v) => {
      p.view = v;
      save();
      render();
    },
  );
  algoSel.querySelector('select')!.id = 'line-algo';
  viewSel.querySelector('select')!.id = 'line-view';
  const legend = h('div', { class: 'legend muted', style: 'margin-top:6px;font-size:13px' });
  const countOut = h('p', { id: 'line-count', class: 'result' });
  const diffOut = h('div', { id: 'line-diff' });
  const warnOut = h('p', { id: 'line-warning', class: 'result bad', style: 'display:none' });
  const pixelList = h('p', { class: 'mono', style: 'font-size:12px;max-width:70em;word-break:break-word' });

  root.append(
    h('h1', { text: 'Lab 2: Bresenham line and WebGL gl.LINES' }),
    h('p', {
      class: 'lead',
      text: 'Press at V1, drag and release at V2 (or type the end points, or Tab to the canvas: 1 / 2 pick V1 / V2, the arrow keys move it by a pixel, Shift+arrows by ten). Our line is drawn pixel by pixel into a framebuffer; WebGL draws the same line with gl.LINES, and its pixels are read back and compared with ours.',
    }),
    h(
      'section',
      { class: 'panel' },
      h(
        'div',
        {},
        h('span', { class: 'muted', text: 'V1 ' }),
        fields.x1.el,
        fields.y1.el,
        h('span', { class: 'muted', text: '  V2 ' }),
        fields.x2.el,
        fields.y2.el,
      ),
      limitMsg,
      h('div', {}, algoSel, viewSel),
      legend,
    ),
    h(
      'div',
      { class: 'row' },
      view.element,
      h(
        'section',
        { class: 'panel grow', style: 'max-width:430px' },
        countOut,
        warnOut,
        diffOut,
        h('details', {}, h('summary', { text: 'our pixels in drawing order' }), pixelList),
      ),
    ),
  );

  // Zoom and grid belong to the parameters too.
  view.element.querySelector('select.zoom')?.addEventListener('change', () => {
    p.zoom = view.zoom;
    save();
  });
  view.element.querySelector('input[aria-label="pixel grid"]')?.addEventListener('change', (e) => {
    p.grid = (e.target as HTMLInputElement).checked;
    save();
  });

  let cmp: LineComparison | null = null;

  function plotOurs(): [number, number][] {
    const px: [number, number][] = [];
    (p.algo === 'float' ? bresenhamFloat : bresenham)(p.x1, p.y1, p.x2, p.y2, (x, y) => px.push([x, y]));
    return px;
  }

  function render(): void {
    const px = plotOurs();
    ours.clear(0);
    for (const [x, y] of px) ours.setPixel(x, y, WHITE);
    display.clear(WHITE);
    const dc = display.color,
      oc = ours.color;
    cmp = null;
    if (gl) {
      const g = gl.draw(p.x1, p.y1, p.x2, p.y2);
      cmp = compareLines(ours, g);
      if (p.view === 'overlay') {
        const gc = g.color;
        for (let i = 0; i < dc.length; i++) {
          const o = oc[i] >>> 24 > 127,
            w = gc[i] >>> 24 > 127;
          if (o || w) dc[i] = o && w ? BOTH : o ? OURS_ONLY : GL_INK;
        }
      } else {
        const g2 = gl.draw(p.x1, p.y1 + GL_OFFSET, p.x2, p.y2 + GL_OFFSET);
        const gc = g2.color;
        for (let i = 0; i < dc.length; i++) if (gc[i] >>> 24 > 127) dc[i] = GL_INK;
      }
    }
    if (p.view === 'offset' || !cmp) for (let i = 0; i < dc.length; i++) if (oc[i] >>> 24 > 127) dc[i] = INK;
    view.setZoom(p.zoom);
    view.setGrid(p.grid);
    view.present();
    describe(px);
  }

  function describe(px: [number, number][]): void {
    clear(legend);
    if (p.view === 'offset')
      legend.append(swatch(INK, `our line V1 → V2`), swatch(GL_INK, `WebGL gl.LINES (x1, y1 + ${GL_OFFSET}) → (x2, y2 + ${GL_OFFSET})`));
    else
      legend.append(
        swatch(BOTH, 'both'),
        swatch(OURS_ONLY, 'only ours'),
        swatch(GL_INK, 'only WebGL'),
        h('span', { text: '○ differing pixel' }),
      );
    const major = Math.max(Math.abs(p.x2 - p.x1), Math.abs(p.y2 - p.y1));
    countOut.textContent = `Our line: ${px.length} pixels (max(|dx|, |dy|) + 1 = ${major + 1})`;
    const limit = p.algo === 'float' ? floatProcedureLimit(p.x1, p.y1, p.x2, p.y2) : null;
    warnOut.style.display = limit ? '' : 'none';
    warnOut.textContent = limit ? `The procedure of 2.6.1 does not apply: ${limit}.` : '';
    clear(diffOut);
    if (!cmp) {
      diffOut.append(h('p', { class: 'muted', text: 'WebGL2 is not available, so there is no comparison.' }));
    } else {
      diffOut.append(h('p', {}, 'Pixels where WebGL differs: ', h('strong', { id: 'line-diff-count', text: String(cmp.count) })));
      const item = (xy: [number, number], ourSide: boolean) =>
        h('li', { text: `(${xy[0]}, ${xy[1]}) ${ourSide ? 'only ours' : 'only WebGL'}: ${explain(xy, ourSide)}` });
      const items = [...cmp.oursOnly.map((xy) => item(xy, true)), ...cmp.glOnly.map((xy) => item(xy, false))];
      if (items.length) diffOut.append(h('ul', { style: 'margin:4px 0;padding-left:18px;font-size:14px' }, ...items.slice(0, 12)));
      if (items.length > 12) diffOut.append(h('p', { class: 'muted', text: `… and ${items.length - 12} more` }));
      diffOut.append(
        h('p', {
          class: 'muted',
          style: 'font-size:13px',
          text: 'WebGL rasterizes a 1-pixel line from centre to centre as a thin parallelogram that owns the pixel centres on its left edges (and its bottom edge) only, so it leaves out the end with the larger x (a flat line) or the larger y (a steep one). Our line keeps both end points, as 2.4 asks ("correctness of the end of line"), and breaks ties like WebGL: where the ideal line passes half-way between two pixels it takes the one on the left of the line.',
        }),
      );
    }
    pixelList.textContent = px.map(([x, y]) => `(${x},${y})`).join(' ');
  }

  function explain([x, y]: [number, number], ourSide: boolean): string {
    const isEnd = (x === p.x1 && y === p.y1) || (x === p.x2 && y === p.y2);
    if (ourSide && isEnd) return `the end pixel ${x === p.x1 && y === p.y1 ? 'V1' : 'V2'}, which WebGL's line rule leaves out`;
    if (p.algo === 'float') return 'the floating-point procedure chose another pixel';
    return 'a different choice where the ideal line passes half-way between two pixels';
  }

  // Overlay: end-point handles, the ideal line at high zoom, rings around differing pixels.
  view.addOverlay((o, v) => {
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
    if (cmp) {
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
      if (keys.active && name === (sel === 'v1' ? 'V1' : 'V2')) {
        // the end point the arrow keys move
        const r = Math.max(8, z * 1.6);
        o.strokeStyle = '#e06a00';
        o.lineWidth = 2;
        o.strokeRect(cx - r, cy - r, 2 * r, 2 * r);
        o.fillStyle = '#e06a00';
        o.fillText(`arrow keys move ${name}`, Math.max(2, cx - r), cy - r - 5 < 12 ? cy + r + 26 : cy - r - 5);
      }
    }
  });

  // Pointer: press at V1, drag, release at V2; pressing on an end point drags that end point.
  const clampX = (x: number) => Math.max(0, Math.min(WIDTH - 1, x)),
    clampY = (y: number) => Math.max(0, Math.min(HEIGHT - 1, y));
  const syncFields = () => {
    fields.x1.set(p.x1);
    fields.y1.set(p.y1);
    fields.x2.set(p.x2);
    fields.y2.set(p.y2);
  };
  attachDrag<'v1' | 'v2'>(view.canvas, {
    signal: ctx.signal,
    cursor: { idle: 'crosshair' },
    grab: ({ x, y, event }) => {
      const q = view.toPixel(event);
      if (!q.inside) return null;
      const ends = [view.pixelCentre(p.x2, p.y2), view.pixelCentre(p.x1, p.y1)];
      const r = Math.max(8, view.zoom * 1.5);
      const i = ends.findIndex(([cx, cy]) => Math.hypot(cx - x, cy - y) <= r); // V2 first, as before
      const drag = i === 1 ? 'v1' : 'v2';
      if (i < 0) {
        p.x1 = p.x2 = q.x;
        p.y1 = p.y2 = q.y;
      }
      sel = drag; // the arrow keys go on with the end point last dragged
      syncFields();
      render();
      event.preventDefault();
      return drag;
    },
    move: (drag, { event }) => {
      const q = view.toPixel(event);
      const x = clampX(q.x),
        y = clampY(q.y);
      if (x === p[drag === 'v1' ? 'x1' : 'x2'] && y === p[drag === 'v1' ? 'y1' : 'y2']) return;
      if (drag === 'v1') [p.x1, p.y1] = [x, y];
      else [p.x2, p.y2] = [x, y];
      syncFields();
      render();
    },
    end: () => save(),
  });

  // Keys on the canvas: 1 / 2 (or Space, which toggles) pick the end point, arrows move it.
  let sel: 'v1' | 'v2' = 'v2';
  const say = () => keys.announce(`${sel === 'v1' ? 'V1' : 'V2'} = (${sel === 'v1' ? p.x1 : p.x2}, ${sel === 'v1' ? p.y1 : p.y2})`);
  const keys = canvasKeys(view, {
    signal: ctx.signal,
    onActiveChange: (on) => {
      view.drawOverlay();
      if (on) say();
    },
    onArrow: (dx, dy) => {
      if (sel === 'v1') {
        p.x1 = clampX(p.x1 + dx);
        p.y1 = clampY(p.y1 + dy);
      } else {
        p.x2 = clampX(p.x2 + dx);
        p.y2 = clampY(p.y2 + dy);
      }
      syncFields();
      save();
      render();
      say();
    },
    onKey: (e) => {
      if (e.key === '1' || e.key === '2' || e.key === ' ') {
        sel = e.key === '1' ? 'v1' : e.key === '2' ? 'v2' : sel === 'v1' ? 'v2' : 'v1';
        view.drawOverlay();
        say();
        return true;
      }
      return false;
    },
  });

  ctx.onQueryChange((q) => {
    ctx.clearNotices();
    load(q);
    syncFields();
    (algoSel.querySelector('select') as HTMLSelectElement).value = p.algo;
    (viewSel.querySelector('select') as HTMLSelectElement).value = p.view;
    render();
  });
  render();
}
