// Lab 2, #/line: Bresenham's line (integer, every octant; or the float procedure of 2.6.1) beside
// WebGL gl.LINES drawn 20 pixels higher (step 3 of 2.5), or both at one place with the differing
// pixels marked and counted.
import { h } from '../../ui/dom.ts';
import { definePage, type Kit } from '../../app/page-kit.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { zoomInLink } from '../../app/zoom-link.ts';
import { createGlLine } from '../../gl/window.ts';
import { LinePicture, type Selection } from './picture.ts';
import { schema, WIDTH, HEIGHT, GL_OFFSET } from './params.ts';
import { LineReadout } from './readout.ts';
import { lineInput } from './pointer.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { lineCodeHooks } from './code.ts';
import { lineSteps } from './steps.ts';

type K = Kit<typeof schema>;

const page = definePage(schema, (kit) => {
  const p = kit.p;
  const readout = new LineReadout();
  const sel: Selection = { end: 'v2', keyboard: false };
  const picture: LinePicture = new LinePicture(
    createGlLine(WIDTH, HEIGHT),
    {
      ...zoomInLink(kit, (): CanvasView => view),
      label: 'line canvas: our line and the WebGL line',
      exportName: 'line.png',
      // a zoom change keeps our line (and WebGL's copy 20 pixels higher) on screen
      keepInView: () => [
        Math.min(p.x1, p.x2),
        Math.min(p.y1, p.y2),
        Math.max(p.x1, p.x2),
        Math.min(HEIGHT - 1, Math.max(p.y1, p.y2) + (p.view === 'offset' ? GL_OFFSET : 0)),
      ],
    },
    kit.signal,
    () => readout.show(p, picture.px, picture.cmp),
  );
  const view = picture.view;
  view.canvas.style.cursor = 'crosshair';
  view.addOverlay((o, v) => picture.overlay(o, v, p, sel));

  kit.root.append(
    controls(kit, readout),
    kit.slot('walk'), // the step-through, above the canvas (steps.ts)
    h(
      'div',
      { class: 'row' },
      picture.comparison.figures.ours,
      h(
        'section',
        { class: 'panel grow', style: 'max-width:430px' },
        readout.count,
        readout.warning,
        readout.diff,
        h('details', {}, h('summary', { text: 'our pixels in drawing order' }), readout.pixels),
      ),
    ),
    picture.comparison.others,
  );

  yourCode(kit, lineCodeHooks(kit));
  lineSteps(kit, view);

  lineInput(view, sel, {
    p,
    signal: kit.signal,
    moved: () => (kit.refresh(), kit.changed({ live: true })),
    changed: () => (kit.refresh(), kit.changed()),
    say: kit.say,
  });
  kit.draw(() => {
    const px = picture.draw(p);
    view.setZoom(p.zoom);
    view.setGrid(p.grid);
    view.present();
    readout.show(p, px, picture.cmp);
  });
});
export const mount = page.mount;
export { schema }; // the router reads it: the page's defaults for Earlier work, its parameter names for tests

/** The end-point fields (refused values named under them), the algorithm and the view. */
function controls(kit: K, readout: LineReadout): HTMLElement {
  // Limit: the end points lie on the 400 × 250 canvas (a line of at most 400 pixels, drawn at once).
  const limit = h('p', { id: 'line-limit', class: 'result bad', role: 'status', style: 'font-size:13px;margin:4px 0;display:none' });
  const bad = new Map<string, string>();
  const field = (k: 'x1' | 'y1' | 'x2' | 'y2') =>
    kit.number(k, k, {
      id: `line-${k}`,
      int: true,
      min: 0,
      max: k[0] === 'x' ? WIDTH - 1 : HEIGHT - 1,
      width: '4.5em',
      onInvalid: (why) => {
        if (why) bad.set(k, why);
        else bad.delete(k);
        limit.textContent =
          [...bad].map(([f, w]) => `${f}: ${w}`).join('; ') +
          (bad.size ? ` (the canvas is ${WIDTH} × ${HEIGHT} pixels); the line keeps its last valid end points.` : '');
        limit.style.display = bad.size ? '' : 'none';
      },
    }).el;
  const algo = kit.select(
    'algo',
    'algorithm',
    [
      ['integer', 'Bresenham, integers only (2.7)'],
      ['float', 'floating point, 0–45° only (2.6.1)'],
    ],
    { id: 'line-algo' },
  );
  const view = kit.select(
    'view',
    'view',
    [
      ['offset', 'WebGL 20 px higher (2.5, step 3)'],
      ['overlay', 'overlay: same place, differences marked'],
    ],
    { id: 'line-view' },
  );
  const ends = h(
    'div',
    {},
    h('span', { class: 'muted', text: 'V1 ' }),
    field('x1'),
    field('y1'),
    h('span', { class: 'muted', text: '  V2 ' }),
    field('x2'),
    field('y2'),
  );
  return h('section', { class: 'panel' }, ends, limit, h('div', {}, algo.el, view.el), readout.legend);
}
