// Lab 4, #/body: a body from an OBJ file (assignment 4.10). Choose a bundled body or drop an .obj;
// see its counts, orientation and convexity, the plane equation of every face (step 2), test a
// point V (4.12/4.13 for a convex body, ray casting otherwise) and see the body drawn with z = 0.
import type { Body } from '../../geometry/body.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { drawOrthographic, orthoViewport, type DropAxis } from '../../view/ortho.ts';
import type { Schema } from '../../formats/params.ts';
import { parseNumberList, formatNumberList } from '../../formats/numlist.ts';
import { MAX_OBJ_FACES } from '../../formats/obj-build.ts';
import { definePage } from '../../app/page-kit.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { canvasKeys } from '../../ui/canvas-keys.ts';
import { bodySource } from '../../ui/body-source.ts';
import { h, button } from '../../ui/dom.ts';
import { moveTestPoint, testStep } from './keys.ts';
import { renderFacts } from './facts.ts';
import { renderPlanes } from './planes.ts';
import { showVerdict, testPointFields } from './test-point.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { bodyCode } from './code.ts';
import { bodySteps } from './steps.ts';
import './body.css';

const SIZE = 420;

export const schema = {
  body: { type: 'enum', default: 'cube', options: [...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  /** The test point V; "centre" = the body's centre. */
  test: {
    type: 'custom',
    default: [] as number[],
    parse: (t: string) => (t === 'centre' || t === '' ? [] : parseNumberList(t, 3)),
    format: (v: number[]) => (v.length === 3 ? formatNumberList(v) : 'centre'),
  },
  drop: { type: 'enum', default: 'z', options: ['z', 'y', 'x'] },
  page: { type: 'number', default: 0, min: 0, int: true },
  /** Orient the faces of a body not consistently wound (src/geometry/orient.ts); off: the planes follow the file. */
  orient: { type: 'bool', default: false },
  /** The step-through's step, 0 = the first plane or the ray (-1: not walking); past the walk's last step it clamps. */
  step: { type: 'number', default: -1, min: -1, max: MAX_OBJ_FACES, int: true },
} satisfies Schema;

const ORIENT_TITLE =
  'a body whose faces are not consistently wound: turn faces to agree with their neighbours across shared edges, then outward by the signed volume; off, the planes are those of the file';

const page = definePage(schema, (kit) => {
  const p = kit.p;
  /** The body as read (and turned by the up axis); shown with its faces oriented when it is not consistently wound and "orient" is ticked. */
  let raw: Body | null = null;
  let shown: { raw: Body; orient: boolean; body: Body; orientation: Orientation | null } | null = null;
  const current = () => {
    if (!raw) return null;
    if (shown?.raw !== raw || shown.orient !== p.orient) {
      const o = !raw.consistent && p.orient ? orientBody(raw) : { body: raw, orientation: null };
      shown = { raw, orient: p.orient, ...o };
    }
    return shown;
  };
  const testPoint = (): number[] | null => {
    const b = current()?.body;
    return b ? (p.test.length === 3 ? p.test : [...b.centre]) : null;
  };

  const fb = new Framebuffer(SIZE, SIZE);
  const view = new CanvasView(fb, { label: 'the body drawn with z = 0', exportName: 'icg-body.png', zooms: [1, 2] });
  view.canvas.id = 'body-canvas';
  const status = h('p', { class: 'muted', id: 'body-status', text: 'loading…' });
  const message = h('div', { id: 'body-message' });
  const facts = h('div', { id: 'body-facts' });
  const verdict = h('p', { class: 'result verdict', id: 'body-verdict' });
  const tableBox = h('div', { id: 'planes' });
  const steps = bodySteps(kit, view); // 4.12 plane by plane, or the parity ray's crossings (steps.ts)

  const bodySel = h('select', { 'aria-label': 'body', id: 'body-select', onchange: () => source.choose(bodySel.value) });
  for (const n of BODY_NAMES) bodySel.append(h('option', { value: n, text: n }));
  const drop = kit.select('drop', 'draw with', [
    ['z', 'z = 0 (x, y)'],
    ['y', 'y = 0 (x, z)'],
    ['x', 'x = 0 (y, z)'],
  ]);
  const orient = kit.check('orient', 'orient faces consistently', { id: 'body-orient' });
  orient.el.title = ORIENT_TITLE;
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

  kit.root.append(
    h(
      'div',
      { class: 'body-page' },
      h('h1', { text: 'Lab 4: a body from an OBJ file, its planes, a point inside it' }),
      h('p', {
        class: 'lead',
        text: 'A body is read from a Wavefront .obj file in two passes (count, allocate, fill; assignment 4.10). Each triangle gives a plane Ax + By + Cz + D = 0 (step 2); a point V is inside a convex body when every VR_i < 0 (4.12). Drop an .obj file anywhere on the panel below; Tab to the drawing to move V with the keys listed under “About this lab”.',
      }),
      h(
        'section',
        { class: 'panel' },
        h('div', { class: 'row' }, h('label', { class: 'field' }, h('span', { text: 'body' }), bodySel), source.el, drop.el, orient.el),
        message,
      ),
      zone,
      h('section', { class: 'panel' }, h('h2', { text: 'Plane equations of the faces' }), tableBox),
    ),
  );
  zone.append(
    h('div', {}, view.element),
    h(
      'div',
      { class: 'grow' },
      h('section', { class: 'panel' }, status, facts),
      h(
        'section',
        { class: 'panel' },
        h('div', { class: 'body-step-head' }, h('h2', { text: 'Test point V' }), steps.el), // the controls beside the heading
        h('div', {}, ...fields.map((f) => f.el), centre),
        verdict,
        steps.now, // shown while stepping
      ),
    ),
  );

  // Keyboard on the drawing: arrows move V in the drawn plane, Page Up / Page Down along the
  // dropped axis (Shift: ten steps), Home puts V back at the centre. The line under the drawing
  // says the verdict a key led to, until V or the body changes otherwise.
  let keyed = false,
    said = false;
  const keyMove = (d: [number, number, number] | null) => {
    const b = current()?.body;
    if (!b) return false;
    p.test = d ? moveTestPoint(testPoint()!, d, p.drop as DropAxis, testStep(b.size)) : [];
    keyed = true;
    moved();
    return true;
  };
  const keys = canvasKeys(view, {
    signal: kit.signal,
    onArrow: (dx, dy) => keyMove([dx, dy, 0]),
    onKey: (e) => {
      if (e.key === 'PageUp' || e.key === 'PageDown') return keyMove([0, 0, (e.key === 'PageUp' ? 1 : -1) * (e.shiftKey ? 10 : 1)]);
      if (e.key === 'Home' || e.key === 'c') return keyMove(null);
      return false;
    },
  });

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
    const axis = p.drop as DropAxis;
    const hi = steps.update(s.body, v, axis, SIZE, !linked); // a link's step waits for the link's body
    p.page = renderPlanes(tableBox, s.body, v, p.page, (by) => ((p.page += by), kit.changed()), hi);
    drawOrthographic(fb, s.body, axis, orthoViewport(s.body, axis, SIZE, SIZE), v, r.verdict);
    view.present();
  });

  yourCode(kit, bodyCode(kit, { body: () => current()?.body ?? null, point: testPoint, open: source.open }));
  void source.sync();
});
export const mount = page.mount;
