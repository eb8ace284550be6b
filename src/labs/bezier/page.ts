// Lab 6, #/bezier: a spatial Bezier curve edited by dragging its control points in a top view
// (x, y) and a side view (x, z), evaluated by three methods that must agree, and flown by the
// camera: the eye (or the gaze) moves along the curve while the body is drawn as a wireframe with
// the rear faces removed by the angle test (7.1). The parts: the curve (src/geometry/curve-model.ts), editing
// it (editing.ts, editors.ts, editor-keys.ts, points-panel.ts) and the flight (flight.ts,
// flight-panel.ts); this file lays them out and draws them in one frame.
import { METHOD_LABELS, BEZIER_METHODS } from '../../geometry/bezier.ts';
import { h } from '../../ui/dom.ts';
import { attachFileDrop } from '../../ui/file-drop.ts';
import { definePage } from '../../app/page-kit.ts';
import { schema, type BezierKit } from './params.ts';
import { CurveModel } from '../../geometry/curve-model.ts';
import { Editing } from './editing.ts';
import { editors, type Editors } from './editors.ts';
import { editorKeys } from './editor-keys.ts';
import { pointsPanel, type PointsPanel } from './points-panel.ts';
import { Flight } from './flight.ts';
import { flightPanel, type FlightPanel } from './flight-panel.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { bezierCode } from './code.ts';
import { bezierSteps } from './steps.ts';
import './bezier.css';

export { schema };

const page = definePage(schema, async (kit) => {
  const model = new CurveModel(kit.p);
  const ed = new Editing(kit, model);
  const flight = new Flight(kit, model);
  let keys: { cursor(): [number, number] | null } | null = null;
  const views = editors(kit, model, ed, { cam: flight.cam, bodyEdges: () => flight.edges, cursor: () => keys?.cursor() ?? null });
  keys = editorKeys(kit, ed, views, flight.view.canvas, flight);
  const points = pointsPanel(kit, ed);
  const flying = flightPanel(kit, flight, () => ed.touch());
  const editor = editorSection(kit, views, points);
  const steps = bezierSteps(kit, [views.top, views.side]); // de Casteljau at t and the weights' plot (steps.ts)
  editor.element.append(steps.element);

  kit.root.append(h('div', { class: 'bezier-row' }, editor.element, flying.element), points.element);
  const draw = frame(kit, model, ed, views, points, flight, flying, editor.readouts);
  kit.draw(() => {
    draw();
    steps.draw();
  });
  kit.onLink(() => {
    ed.linked();
    flight.linked();
    void flying.source.sync();
  });
  yourCode(kit, bezierCode(kit, [ed, flight]));
  if (kit.p.play) flight.setPlaying(true);
  await flying.source.sync();
});
export const mount = page.mount;

/** The "Control polygon and curve" section: the two views, the method and step, and the readouts. */
function editorSection(kit: BezierKit, views: Editors, points: PointsPanel) {
  const diffOut = h('output', { id: 'max-diff', class: 'mono' });
  const degreeOut = h('span', { id: 'degree', class: 'muted' });
  const element = h(
    'section',
    { class: 'panel', id: 'editor' },
    h('h2', { text: 'Control polygon and curve' }),
    h('div', { class: 'view-label', text: 'top view (x, y), looking down the z axis' }),
    views.top.element,
    h('div', { class: 'view-label', text: 'side view (x, z), looking along the y axis' }),
    views.side.element,
    h(
      'div',
      {},
      kit.select(
        'method',
        'method',
        BEZIER_METHODS.map((m) => [m, METHOD_LABELS[m]] as const),
      ).el,
      kit.number('step', 'step of t', { min: 0.001, max: 1, id: 'step' }).el,
    ),
    h('p', {}, 'largest difference between the three methods: ', diffOut, ' ', degreeOut),
  );
  // A point-list file dropped on the editor is the new control polygon, as in the points panel.
  attachFileDrop(element, (name, text) => points.applyText(text, `“${name}”`), {
    maxBytes: 4 * 1024 * 1024,
    onError: (m) => kit.notice('points', m, 'error'),
    signal: kit.signal,
  });
  const readouts = (model: CurveModel) => {
    const d = model.difference;
    const n = kit.p.pts.length;
    diffOut.textContent = d === 0 ? '0' : d.toExponential(1);
    degreeOut.textContent = `(${n} control points, degree ${n - 1}, ${model.params.length} values of t)`;
  };
  return { element, readouts };
}

/**
 * One frame of the page: the curve (when it changed), the panel and readouts, the flight, and the
 * editors — while flying over an unchanged curve only their markers move.
 */
function frame(
  kit: BezierKit,
  model: CurveModel,
  ed: Editing,
  views: Editors,
  points: PointsPanel,
  flight: Flight,
  flying: FlightPanel,
  readouts: (m: CurveModel) => void,
): () => void {
  let seen = -1;
  return () => {
    const t0 = performance.now();
    const recomputed = model.update();
    const changed = recomputed || ed.revision !== seen;
    seen = ed.revision;
    if (recomputed) readouts(model);
    if (changed) points.refresh();
    flight.draw();
    flying.showT();
    if (changed || !kit.p.play || views.isDragging) views.draw();
    else views.drawOverlay();
    if (kit.p.play) flight.frameTime(performance.now() - t0);
  };
}
