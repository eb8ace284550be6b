// Lab 4, #/body: a body from an OBJ file (assignment 4.10). Choose a bundled body or drop an .obj;
// see its counts, orientation and convexity, the plane equation of every face (step 2), test a
// point V (4.12/4.13 for a convex body, ray casting otherwise) and see the body drawn: standing on
// its up axis, seen from an eye that a drag or the arrow keys turn, or with z = 0 (step 3), y = 0, x = 0.
import type { Body } from '../../geometry/body.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { drawOrthographic, orthoProjection, type DropAxis } from '../../view/ortho.ts';
import { definePage, type Kit } from '../../app/page-kit.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { canvasKeys, type CanvasKeys } from '../../ui/canvas-keys.ts';
import { bodySource } from '../../ui/body-source.ts';
import { h, button } from '../../ui/dom.ts';
import { moveTestPoint, testStep } from './keys.ts';
import { renderFacts } from './facts.ts';
import { renderPlanes } from './planes.ts';
import { showVerdict, testPointFields } from './test-point.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { bodyCode } from './code.ts';
import { bodySteps } from './steps.ts';
import { attachBodyOrbit, direction, keyTurn, type BodyView } from './view-control.ts';
import { schema } from './params.ts';
import './body.css';

const SIZE = 420;

const ORIENT_TITLE =
  'a body whose faces are not consistently wound: turn faces to agree with their neighbours across shared edges, then outward by the signed volume; off, the planes are those of the file';

const page = definePage(schema, (kit) => {
  const p = kit.p;
  /** The body as read (and turned by the up axis); shown with its faces oriented when it is not consistently wound and "orient" is ticked. */
  let raw: Body | null = null;
  const current = orientedBody({ raw: () => raw, orient: () => p.orient });
  const testPoint = (): number[] | null => {
    const b = current()?.body;
    return b ? (p.test.length === 3 ? p.test : [...b.centre]) : null;
  };

  const { fb, view, status, message, facts, verdict, tableBox } = pageParts();
  const steps = bodySteps(kit, view); // 4.12 plane by plane, or the parity ray's crossings (steps.ts)

  const { bodySel, drop, orient } = bodyControls(kit, (v) => source.choose(v));
  const fields = testPointFields(kit, testPoint);
  /** V moved by the fields' owner (centre, a key, a new body): the fields show it again. */
  const moved = () => (kit.changed(), kit.refresh());
  const centre = button('centre', () => ((p.test = []), moved()), { title: "put V at the body's centre", class: 'small' });

  const zone = h('div', { class: 'drop-zone row' });
  const source = bodySource(kit, {
    key: 'body',
    select: bodySel,
    dropTarget: zone,
    picker: { label: 'Open .obj…', accept: '.obj,text/plain', id: 'obj-file' },
    message,
    slot: 'body',
    onBody: (b, info) => {
      if (!b) return;
      raw = b;
      if (info.fresh) {
        p.test = [];
        p.page = 0;
        kit.changed();
      } else kit.redraw();
      kit.refresh(linked); // the fields show the new body's centre, also a focused one after a link
    },
  });
  let linked = false;
  kit.onLink(() => {
    linked = true; // a new body or up axis comes through onBody
    void source.sync().finally(() => (linked = false));
  });

  bodyLayout(kit.root, zone, {
    controls: [h('label', { class: 'field' }, h('span', { text: 'body' }), bodySel), source.el, drop.el, orient.el],
    message,
    tableBox,
    view: view.element,
    about: [status, facts],
    test: [
      h('div', { class: 'body-step-head' }, h('h2', { text: 'Test point V' }), steps.el),
      h('div', {}, ...fields.map((f) => f.el), centre),
      verdict,
      steps.now,
    ],
  });

  // Keyboard on the drawing: in the eye view the arrows turn it (as on #/projection), X / Y / Z move
  // V along that axis (Shift: back), Page Up / Page Down along z; in an axis drawing the arrows move
  // V in the drawn plane and Page Up / Page Down along the dropped axis (Shift: ten steps). Home puts
  // V back at the centre. The line under the drawing says the verdict a key led to, until V or the
  // body changes otherwise.
  let keyed = false,
    said = false;
  const keys = bodyKeys(kit, view, {
    body: () => current()?.body ?? null,
    testPoint: () => testPoint()!,
    moved: () => ((keyed = true), moved()),
  });
  attachBodyOrbit(view.canvas, { p, changed: (live) => (kit.refresh(), kit.changed({ live })), signal: kit.signal }); // the select follows an axis drawing turned into the eye view

  let factsOf: object | null = null;
  kit.draw(() => {
    const s = current();
    if (!s) return;
    if (factsOf !== s) renderFacts(status, facts, s.body, s.orientation);
    factsOf = s;
    const v = testPoint()!;
    const r = showVerdict(verdict, s.body, v);
    if (keyed || said) keys.announce(keyed ? r.text : '');
    said = keyed;
    keyed = false;
    const proj = orthoProjection(s.body, direction(p.drop as BodyView, p.eye), SIZE, SIZE);
    const hi = steps.update(s.body, v, proj, !linked); // a link's step waits for the link's body
    p.page = renderPlanes(tableBox, s.body, v, p.page, (by) => ((p.page += by), kit.changed()), hi);
    drawOrthographic(fb, s.body, proj, v, r.verdict);
    view.canvas.setAttribute('aria-label', drawingLabel(p));
    view.present();
  });

  yourCode(kit, bodyCode(kit, { body: () => current()?.body ?? null, point: testPoint, open: source.open }));
  void source.sync();
});
export const mount = page.mount;

/** The body shown: the one read, its faces oriented when it is not consistently wound and `orient` says so (kept until either changes). */
function orientedBody({ raw, orient }: { raw: () => Body | null; orient: () => boolean }) {
  let shown: { raw: Body; orient: boolean; body: Body; orientation: Orientation | null } | null = null;
  return () => {
    const r = raw(),
      o = orient();
    if (!r) return null;
    if (shown?.raw !== r || shown.orient !== o)
      shown = { raw: r, orient: o, ...(!r.consistent && o ? orientBody(r) : { body: r, orientation: null }) };
    return shown;
  };
}

/** The drawing, and the elements the page writes into: the status, notices, facts, verdict and plane table. */
function pageParts() {
  const fb = new Framebuffer(SIZE, SIZE);
  const view = new CanvasView(fb, { label: 'the body drawn', exportName: 'icg-body.png', zooms: [1, 2] });
  view.canvas.id = 'body-canvas';
  return {
    fb,
    view,
    status: h('p', { class: 'muted', id: 'body-status', text: 'loading…' }),
    message: h('div', { id: 'body-message' }),
    facts: h('div', { id: 'body-facts' }),
    verdict: h('p', { class: 'result verdict', id: 'body-verdict' }),
    tableBox: h('div', { id: 'planes' }),
  };
}

/** The body select (`choose` gets a pick), the drawing's select and the orient box. */
function bodyControls(kit: Kit<typeof schema>, choose: (value: string) => void) {
  const bodySel = h('select', { 'aria-label': 'body', id: 'body-select', onchange: () => choose(bodySel.value) });
  for (const n of BODY_NAMES) bodySel.append(h('option', { value: n, text: n }));
  const drop = kit.select(
    'drop',
    'draw',
    [
      ['eye', 'standing, from the eye (drag to turn)'],
      ['z', 'with z = 0 (x, y)'],
      ['y', 'with y = 0 (x, z)'],
      ['x', 'with x = 0 (y, z)'],
    ],
    { id: 'body-drop' },
  );
  const orient = kit.check('orient', 'orient faces consistently', { id: 'body-orient' });
  orient.el.title = ORIENT_TITLE;
  return { bodySel, drop, orient };
}

/** The drawing's accessible name: from the eye, or the axis dropped. */
function drawingLabel(p: Kit<typeof schema>['p']): string {
  return p.drop === 'eye' ? `the body standing, seen from (${p.eye.join(', ')})` : `the body drawn with ${p.drop} = 0`;
}

/** The page: the body's controls, the drawing beside what it is and the test point V (with the walk), the plane table. */
function bodyLayout(
  root: HTMLElement,
  zone: HTMLElement,
  o: { controls: HTMLElement[]; message: HTMLElement; tableBox: HTMLElement; view: HTMLElement; about: HTMLElement[]; test: HTMLElement[] },
): void {
  root.append(
    h(
      'div',
      { class: 'body-page' },
      h('section', { class: 'panel' }, h('div', { class: 'row' }, ...o.controls), o.message),
      zone,
      h('section', { class: 'panel' }, h('h2', { text: 'Plane equations of the faces' }), o.tableBox),
    ),
  );
  // the walk's controls beside the test point's heading; steps.now is shown while stepping
  zone.append(
    h('div', {}, o.view),
    h('div', { class: 'grow' }, h('section', { class: 'panel' }, ...o.about), h('section', { class: 'panel' }, ...o.test)),
  );
}

/** The drawing's keys (see the comment at their call): V moved by the keys, the eye turned by the arrows in the eye view. */
function bodyKeys(kit: Kit<typeof schema>, view: CanvasView, o: { body(): Body | null; testPoint(): number[]; moved(): void }): CanvasKeys {
  const p = kit.p;
  const keyMove = (d: [number, number, number] | null) => {
    const b = o.body();
    if (!b) return false;
    p.test = d ? moveTestPoint(o.testPoint(), d, p.drop as DropAxis, testStep(b.size)) : [];
    o.moved();
    return true;
  };
  /** V one step along the axis i (0 1 2 = x y z) by `by` steps, whichever drawing is shown. */
  const axisMove = (i: number, by: number) => {
    const b = o.body();
    if (!b) return false;
    const d: [number, number, number] = [0, 0, 0];
    d[i] = by;
    p.test = moveTestPoint(o.testPoint(), d, 'z', testStep(b.size)); // along 'z' the key's axes are x, y, z themselves
    o.moved();
    return true;
  };
  const keys: CanvasKeys = canvasKeys(view, {
    signal: kit.signal,
    say: kit.say,
    onArrow: (dx, dy) => {
      if (p.drop !== 'eye') return void keyMove([dx, dy, 0]);
      const e = keyTurn(p.eye, dx, dy);
      if (!e) return;
      p.eye = e;
      kit.changed();
      keys.announce(`eye direction ${e.join(', ')}`);
    },
    onKey: (e) => {
      const page = e.key === 'PageUp' ? 1 : e.key === 'PageDown' ? -1 : 0;
      if (page) return p.drop === 'eye' ? axisMove(2, page * (e.shiftKey ? 10 : 1)) : keyMove([0, 0, page * (e.shiftKey ? 10 : 1)]);
      const axis = 'xyz'.indexOf(e.key.toLowerCase());
      if (axis >= 0 && e.key.length === 1) return axisMove(axis, e.shiftKey ? -1 : 1);
      if (e.key === 'Home' || e.key === 'c') return keyMove(null);
      return false;
    },
  });
  return keys;
}
export { schema }; // the router reads it: the page's defaults for Earlier work, its parameter names for tests
