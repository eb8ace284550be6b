// Lab 4, #/body: a body from an OBJ file (assignment 4.10). Choose a bundled body or drop an .obj;
// see its counts, orientation and convexity, the plane equation of every face (step 2), test a
// point V (4.12/4.13 for a convex body, ray casting otherwise) and see the body drawn with z = 0.
import { type Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { formatNumber } from '../../math/common.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select, button, checkbox } from '../../ui/dom.ts';
import { readParams, writeParams, type Schema, type Values } from '../../formats/params.ts';
import { parseNumberList, formatNumberList } from '../../formats/numlist.ts';
import { canvasKeys } from '../../ui/canvas-keys.ts';
import { bodySource } from '../../ui/body-source.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { moveTestPoint, testStep } from './keys.ts';
import type { PageContext } from '../types.ts';
import { drawOrthographic, orthoViewport, type DropAxis } from '../../view/ortho.ts';

const PAGE_ROWS = 25;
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
} satisfies Schema;
type Params = Values<typeof schema>;

const STYLE = `
.body-page .file-picker { display:inline-block; padding:4px 10px; border:1px solid var(--line); border-radius:6px; background:#f3f6fb; cursor:pointer; font-size:14px; }
.body-page .drop-zone { border:2px dashed transparent; border-radius:10px; }
.body-page .drop-zone.drop-hover { border-color: var(--accent); background:#eef3fd; }
.body-page table.planes td, .body-page table.planes th { padding:2px 8px; text-align:right; font-variant-numeric: tabular-nums; }
.body-page td.pos { color: var(--bad); } .body-page td.neg { color: var(--ok); } .body-page td.zero { color: var(--warn); font-weight:700; }
.body-page .facts td { padding: 1px 10px 1px 0; }
.body-page .verdict { font-size: 17px; }
`;

export function mount(root: HTMLElement, ctx: PageContext): void {
  const { values, problems } = readParams(schema, ctx.query);
  const p = values as Params;
  for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  const save = () => ctx.setQuery(writeParams(schema, p));

  let body: Body | null = null;
  let raw: Body | null = null; // as read; `body` is it with its faces oriented when asked
  let orientation: Orientation | null = null;

  const fb = new Framebuffer(SIZE, SIZE);
  const view = new CanvasView(fb, { label: 'the body drawn with z = 0', exportName: 'icg-body.png', zooms: [1, 2] });
  view.canvas.id = 'body-canvas';
  const status = h('p', { class: 'muted', id: 'body-status', text: 'loading…' });
  const message = h('div', { id: 'body-message' });
  const facts = h('div', { id: 'body-facts' });
  const verdict = h('p', { class: 'result verdict', id: 'body-verdict' });
  const tableBox = h('div', { id: 'planes' });

  const bodySelect = select('body', BODY_NAMES, p.body, (v) => source.choose(v));
  const bodySel = bodySelect.querySelector('select')!;
  bodySel.id = 'body-select';
  const dropSelect = select(
    'draw with',
    [
      ['z', 'z = 0 (x, y)'],
      ['y', 'y = 0 (x, z)'],
      ['x', 'x = 0 (y, z)'],
    ],
    p.drop,
    (v) => {
      p.drop = v as DropAxis;
      save();
      draw();
    },
  );
  const fields = [0, 1, 2].map((i) =>
    numberField(
      ['x', 'y', 'z'][i],
      0,
      (v) => {
        if (!body) return;
        if (p.test.length !== 3) p.test = [...body.centre];
        p.test[i] = v;
        save();
        renderTest();
        draw();
      },
      { id: `v${'xyz'[i]}`, width: '6em' },
    ),
  );
  const orientBox = checkbox('orient faces consistently', p.orient, (v) => {
    p.orient = v;
    save();
    if (raw) setBody(raw);
  });
  const orientInput = orientBox.querySelector('input')!;
  orientInput.id = 'body-orient';
  orientBox.title =
    'a body whose faces are not consistently wound: turn faces to agree with their neighbours across shared edges, then outward by the signed volume; off, the planes are those of the file';
  const centreButton = button(
    'centre',
    () => {
      p.test = [];
      save();
      showTest();
      renderTest();
      draw();
    },
    { title: "put V at the body's centre", class: 'small' },
  );

  const zone = h('div', { class: 'drop-zone row' });
  const source = bodySource({
    p,
    key: 'body',
    save,
    select: bodySel,
    dropTarget: zone,
    picker: { label: 'Open .obj…', accept: '.obj,text/plain', id: 'obj-file' },
    message,
    slot: 'body',
    fallback: 'cube',
    signal: ctx.signal,
    onBody: (b, info) => {
      if (!b) return;
      if (info.fresh) {
        p.test = [];
        p.page = 0;
        save();
      }
      setBody(b);
    },
  });

  root.append(
    h('style', { text: STYLE }),
    h(
      'div',
      { class: 'body-page' },
      h('h1', { text: 'Lab 4: a body from an OBJ file, its planes, a point inside it' }),
      h('p', {
        class: 'lead',
        text: 'A body is read from a Wavefront .obj file in two passes (count, allocate, fill; assignment 4.10). Each triangle gives a plane Ax + By + Cz + D = 0 (step 2); a point V is inside a convex body when every VR_i < 0 (4.12). Drop an .obj file anywhere on the panel below; Tab to the drawing to move V with the keys listed under “About this lab”.',
      }),
      h('section', { class: 'panel' }, h('div', { class: 'row' }, bodySelect, source.el, dropSelect, orientBox), message),
      zone,
    ),
  );
  zone.append(
    h('div', {}, view.element),
    h(
      'div',
      { class: 'grow' },
      h('section', { class: 'panel' }, status, facts),
      h('section', { class: 'panel' }, h('h2', { text: 'Test point V' }), h('div', {}, ...fields.map((f) => f.el), centreButton), verdict),
    ),
  );
  root.querySelector('.body-page')!.append(h('section', { class: 'panel' }, h('h2', { text: 'Plane equations of the faces' }), tableBox));

  /** The body as read; shown with its faces oriented when it is not consistently wound and "orient" is ticked. */
  function setBody(b: Body, show = true) {
    raw = b;
    ({ body, orientation } = !b.consistent && p.orient ? orientBody(b) : { body: b, orientation: null });
    if (show) shown();
  }

  function shown() {
    if (!body) return;
    renderFacts();
    showTest();
    renderTest();
    draw();
  }

  const testPoint = (): number[] => (body && p.test.length !== 3 ? [...body.centre] : p.test);

  function showTest() {
    const v = testPoint();
    fields.forEach((f, i) => f.set(Number(formatNumber(v[i], 8))));
  }

  function renderFacts() {
    const b = body!;
    status.textContent = `${b.name}: ${b.vertexCount} vertices, ${b.faceCount} faces (triangles), ${b.edges.length / 2} edges`;
    const v3 = (v: readonly number[]) => `(${v.map((x) => formatNumber(x, 5)).join(', ')})`;
    const yes = (x: boolean) => (x ? 'yes' : 'no');
    const o = orientation;
    const winding = o
      ? `not consistently wound in the file; ${o.flipped} ${o.flipped === 1 ? 'face was' : 'faces were'} turned to agree with their neighbours${o.closedComponents ? ', outward by the sign of the volume' : ''}${b.consistent ? '' : ' (some edges still disagree: an edge of more than two faces, or a twist like a Möbius strip)'}; the planes below are of the turned faces`
      : !b.consistent
        ? 'the faces are not consistently wound, so the normals cannot be oriented (tick "orient faces consistently" to turn them)'
        : b.flipped
          ? 'the faces were wound clockwise seen from outside (normals inward); they were reversed, so the normals now point outward'
          : 'counter-clockwise seen from outside: the normals point outward';
    clear(facts);
    facts.append(
      h(
        'table',
        { class: 'facts' },
        ...(
          [
            ['min', v3(b.min)],
            ['max', v3(b.max)],
            ['centre', v3(b.centre)],
            ['size', v3(b.size)],
            ['closed', yes(b.closed) + (b.closed ? '' : ' (some edges belong to one face only: the surface has holes)')],
            ['winding', winding],
            ['convex', yes(b.convex) + (b.convex ? ': the test 4.12/4.13 applies' : ': points are tested by ray casting (section 4.8)')],
            ['signed volume', formatNumber(b.volume, 6)],
          ] as [string, string][]
        ).map(([k, v]) => h('tr', { 'data-key': k }, h('td', { class: 'muted', text: k }), h('td', { text: v }))),
      ),
    );
  }

  function renderTest() {
    const b = body!;
    const v = testPoint();
    const r = pointInBody(b, v);
    const how = r.method === 'convex' ? 'test 4.12/4.13 on the plane equations' : 'ray casting, parity of the crossings (4.8)';
    verdict.textContent = `V = (${v.map((x) => formatNumber(x, 6)).join(', ')}) is ${r.verdict === 'surface' ? 'ON THE SURFACE of' : r.verdict.toUpperCase()} the body — ${how}`;
    verdict.dataset.verdict = r.verdict;
    verdict.classList.toggle('bad', r.verdict === 'outside');
    renderTable();
  }

  function renderTable() {
    const b = body!;
    const v = testPoint();
    const pages = Math.max(1, Math.ceil(b.faceCount / PAGE_ROWS));
    if (p.page >= pages) p.page = pages - 1;
    const first = p.page * PAGE_ROWS;
    const t = h(
      'table',
      { class: 'data planes' },
      h('tr', {}, ...['face', 'vertices', 'A', 'B', 'C', 'D', 'VR_i at V'].map((x) => h('th', { text: x }))),
    );
    for (let f = first; f < Math.min(b.faceCount, first + PAGE_ROWS); f++) {
      const [A, B, C, D] = b.planes.subarray(f * 4, f * 4 + 4);
      const vr = A * v[0] + B * v[1] + C * v[2] + D;
      const tol = 1e-9 * Math.max(1, ...b.size) * Math.hypot(A, B, C);
      t.append(
        h(
          'tr',
          {},
          h('td', { text: String(f + 1) }),
          h('td', { text: `${b.faces[f * 3] + 1} ${b.faces[f * 3 + 1] + 1} ${b.faces[f * 3 + 2] + 1}` }),
          ...[A, B, C, D].map((x) => h('td', { text: formatNumber(x, 6) })),
          h('td', { class: vr > tol ? 'pos' : vr < -tol ? 'neg' : 'zero', text: formatNumber(vr, 6) }),
        ),
      );
    }
    const nav = h(
      'div',
      { class: 'row' },
      button(
        '◀ previous',
        () => {
          p.page--;
          save();
          renderTable();
        },
        { disabled: p.page === 0, class: 'small', id: 'planes-prev' },
      ),
      h('span', {
        class: 'muted',
        id: 'planes-page',
        text: `faces ${first + 1}–${Math.min(b.faceCount, first + PAGE_ROWS)} of ${b.faceCount} (page ${p.page + 1} of ${pages})`,
      }),
      button(
        'next ▶',
        () => {
          p.page++;
          save();
          renderTable();
        },
        { disabled: p.page >= pages - 1, class: 'small', id: 'planes-next' },
      ),
    );
    clear(tableBox);
    tableBox.append(
      h('p', {
        class: 'muted',
        text: 'Indices as in the file (from 1); A B C D by step 2 of 4.10, normals outward. VR_i = A x + B y + C z + D at V: negative (green) below the plane, positive (red) above.',
      }),
      nav,
      t,
    );
  }

  function draw() {
    if (!body) return;
    const axis = p.drop as DropAxis;
    const vp = orthoViewport(body, axis, SIZE, SIZE);
    const r = pointInBody(body, testPoint());
    drawOrthographic(fb, body, axis, vp, testPoint(), r.verdict);
    view.present();
  }

  ctx.onQueryChange((q) => {
    const next = readParams(schema, q).values as Params;
    const orientChanged = next.orient !== p.orient;
    Object.assign(p, next);
    orientInput.checked = p.orient;
    source.sync(); // a new body or up axis comes through onBody
    if (raw && orientChanged) setBody(raw);
    else if (body) shown();
  });

  // Keyboard on the drawing: arrows move V in the drawn plane, Page Up / Page Down along the
  // dropped axis (Shift: ten steps), Home puts V back at the centre.
  const keys = canvasKeys(view, {
    signal: ctx.signal,
    onArrow: (dx, dy) => keyMove([dx, dy, 0]),
    onKey: (e) => {
      if (!body) return false;
      if (e.key === 'PageUp' || e.key === 'PageDown') {
        keyMove([0, 0, (e.key === 'PageUp' ? 1 : -1) * (e.shiftKey ? 10 : 1)]);
        return true;
      }
      if (e.key === 'Home' || e.key === 'c') {
        p.test = [];
        save();
        showTest();
        renderTest();
        draw();
        say();
        return true;
      }
      return false;
    },
  });
  function keyMove(d: [number, number, number]) {
    if (!body) return;
    p.test = moveTestPoint(testPoint(), d, p.drop as DropAxis, testStep(body.size));
    save();
    showTest();
    renderTest();
    draw();
    say();
  }
  const say = () => keys.announce(verdict.textContent ?? '');

  source.sync();
}
