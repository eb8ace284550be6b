// Lab 3, #/polygon: a convex polygon by clicks or fields; its edge equations (3.1), orientation
// (3.2, reversed when counter-clockwise), the point test (3.3) and the scanline fill (3.4) with a
// step mode showing L and D, and the point test walked edge by edge (point-test-ui.ts), beside
// WebGL filling the same polygon as a triangle fan.
import { Framebuffer } from '../../raster/framebuffer.ts';
import { ComparisonView } from '../../ui/comparison.ts';
import { h } from '../../ui/dom.ts';
import { definePage } from '../../app/page-kit.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { zoomInLink } from '../../app/zoom-link.ts';
import { createGlFill, type GlFill } from '../../gl/window.ts';
import { schema, WIDTH, HEIGHT, MAX_VERTICES, type PolyKit } from './params.ts';
import { analysis, edits, stepInfo } from './model.ts';
import { comparisonOf, drawPicture, glCompare } from './picture.ts';
import { drawOverlay, type OverlayState } from './overlay.ts';
import { readouts } from './readouts.ts';
import { controls } from './controls.ts';
import { attachPointer } from './pointer.ts';
import { canvasCursorKeys, newCursor, pageKeys } from './keys.ts';
import { vertexFileControls } from './file-ui.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { polygonCode } from './code.ts';
import { pointTestWalk } from './steps.ts';
import './polygon.css';

export { schema, WIDTH, HEIGHT, MAX_VERTICES, EXAMPLE, parseVertexList } from './params.ts';

const FILL_RULE =
  'Fill rule: pixel (x, y) is painted when the point (x, y), its centre, is inside the polygon or on a left or bottom edge; a centre on a right or top edge is not. On a scanline that is L ≤ x < D. WebGL fills the same pixels (its rasterizer owns left and bottom edges in these y-up coordinates), and two polygons that share an edge paint each of its pixels exactly once.';

const page = definePage(schema, (kit) => {
  const p = kit.p;
  const display = new Framebuffer(WIDTH, HEIGHT),
    ours = new Framebuffer(WIDTH, HEIGHT);
  const cmpView = comparison(kit, display, ours, () => {
    const c = comparisonOf(cmpView.result); // compared once a drag rested
    shown.diff = c.pixels;
    view.drawOverlay();
    out.show(p, c);
  });
  const view = cmpView.ours;

  const edit = edits(kit);
  const out = readouts();
  const ui = controls(kit, edit, out.step);
  const hint = (text: string) => (ui.hint.textContent = text);
  const files = vertexFileControls({
    limits: { width: WIDTH, height: HEIGHT, maxVertices: MAX_VERTICES },
    get: () => ({ pts: p.pts, closed: p.closed, test: [p.tx, p.ty] }),
    set: (f) => {
      if (f.test) [p.tx, p.ty] = f.test;
      edit.setPolygon(f.pts, f.closed);
      kit.refresh(true); // the file wins over half-typed text
    },
    dropTarget: view.element,
    signal: kit.signal,
  });

  const cursor = newCursor(kit);
  attachPointer(kit, view, edit, cursor, hint);
  pageKeys(kit, edit, cursor);
  const keys = canvasCursorKeys(kit, view, edit, cursor, hint);
  const ptest = pointTestWalk(kit, view, () => ui.walk.st.pause()); // its overlay goes under the vertices
  const shown: OverlayState = { step: null, diff: [], cursor: null };
  view.addOverlay((o, v) => {
    shown.cursor = keys.active ? { x: cursor.x, y: cursor.y, carrying: cursor.grab >= 0 } : null;
    drawOverlay(o, v, p, shown);
  });

  kit.draw(() => {
    ui.hint.textContent = '';
    kit.refresh(); // the fields show what the mouse, the keys or a file did (a focused one keeps its text)
    ptest.resolve(); // one walk at a time
    const s = stepInfo(p);
    drawPicture(display, ours, p, analysis(p), s);
    shown.step = s;
    view.setZoom(p.zoom);
    view.setGrid(p.grid);
    const cmp = comparisonOf(cmpView.update());
    shown.diff = cmp.pixels;
    view.drawOverlay();
    out.show(p, cmp);
    ui.walk.show();
    ptest.show();
  });

  kit.root.classList.add('poly-page');
  kit.root.append(
    h('section', { class: 'panel' }, ...ui.el, ptest.el, files.el, files.message),
    h(
      'div',
      { class: 'row' },
      cmpView.figures.ours,
      h(
        'section',
        { class: 'panel grow', style: 'max-width:520px' },
        ...out.el,
        h('p', { class: 'muted', style: 'font-size:13px', text: FILL_RULE }),
      ),
    ),
    cmpView.others,
  );
  yourCode(kit, polygonCode(kit));
});
export const mount = page.mount;

/**
 * Ours (the canvas at the link's zoom and grid; a zoom change keeps the polygon on screen), WebGL's
 * triangle fan and the difference; `rested` is told of a comparison made once a drag rested.
 */
function comparison(kit: PolyKit, display: Framebuffer, ours: Framebuffer, rested: () => void): ComparisonView<GlFill> {
  const p = kit.p;
  const cmp: ComparisonView<GlFill> = new ComparisonView<GlFill>({
    display,
    renderer: createGlFill(WIDTH, HEIGHT),
    policy: { kind: 'coverage' },
    compare: (gl) => glCompare(display, ours, gl, p, analysis(p)),
    rested,
    listLimit: 200,
    captions: { ours: 'our scanline fill and outline', gl: 'triangle fan, read back' },
    ids: { ours: 'poly-canvas', gl: 'poly-gl-canvas', diff: 'poly-diff-canvas' },
    signal: kit.signal,
    view: {
      ...zoomInLink(kit, (): CanvasView => cmp.ours),
      label: 'polygon canvas',
      exportName: 'polygon.png',
      keepInView: () => {
        if (!p.pts.length) return null;
        const xs = p.pts.map((q) => q[0]),
          ys = p.pts.map((q) => q[1]);
        return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
      },
    },
  });
  cmp.ours.canvas.style.cursor = 'crosshair';
  return cmp;
}
