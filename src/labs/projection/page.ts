// Lab 5, #/projection: assignment 5.3. A scene (eye, gaze, polygon vertices, or a body) through
// T = T1…T5 (5.6) and P (5.10), drawn by our Bresenham lines and, beside it, by WebGL with
// gl-matrix lookAt + perspective matched to our H and viewport; the page prints the largest
// distance in pixels between the two projections. Drag to orbit the eye, wheel to move it.
import { parseScene, DEFAULT_SCENE, MAX_SCENE_COORD } from '../../formats/scene.ts';
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { BODY_NAMES, isBodyName } from '../../geometry/bodies.ts';
import { formatNumber } from '../../math/common.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select, checkbox, button } from '../../ui/dom.ts';
import { readParams, writeParams, type Schema, type Values } from '../../formats/params.ts';
import { parseNumberList, formatNumberList, numberListParam } from '../../formats/numlist.ts';
import { downloadText } from '../../ui/download.ts';
import { bodySource } from '../../ui/body-source.ts';
import { UP_AXES } from '../../geometry/up-axis.ts';
import { createGlLines } from '../../gl/lines.ts';
import { glMatrices, glPixel } from '../../view/gl-matrices.ts';
import { viewTransform, viewUp, perspective, matrixRows } from '../../view/transform.ts';
import { toEyeAt, projectPoint } from '../../view/project.ts';
import { makeViewport, toPixel } from '../../view/viewport.ts';
import { drawWireframe, drawSceneSegment } from '../../view/wireframe.ts';
import type { PageContext } from '../types.ts';
import { attachOrbitControl } from '../../ui/orbit-control.ts';
import { formatScene, pointsOf, MAX_SCENE_POINTS } from '../../formats/scene.ts';

/** The size of both views (ours and WebGL's), in pixels. */
export const VIEW_WIDTH = 400,
  VIEW_HEIGHT = 340;
const W = VIEW_WIDTH,
  HGT = VIEW_HEIGHT,
  MAX_ROWS = 30;
const DEFAULT = parseScene(DEFAULT_SCENE);
if (!DEFAULT.ok) throw new Error('the default scene does not parse');

export const schema = {
  // coordinates within ±1e6 (as the CLI and scene files): H, T and every projection stay finite
  eye: numberListParam(DEFAULT.eye, MAX_SCENE_COORD),
  gaze: numberListParam(DEFAULT.gaze, MAX_SCENE_COORD),
  show: { type: 'enum', default: 'polygon', options: ['polygon', ...BODY_NAMES, 'file'] },
  /** The body's up axis (src/geometry/up-axis.ts): z as the assignment, y as OBJ files (opened files start with y). */
  up: { type: 'enum', default: 'z', options: UP_AXES },
  poly: {
    type: 'custom',
    default: DEFAULT.points.flat(),
    parse: (t: string) => {
      const v = parseNumberList(t);
      return v && v.length >= 9 && v.length % 3 === 0 && v.length <= 3000 && v.every((x) => Math.abs(x) <= MAX_SCENE_COORD) ? v : null;
    },
    format: (v: number[]) => formatNumberList(v),
    explain: (t: string) => {
      const v = parseNumberList(t);
      if (!v) return 'cannot be read';
      if (v.length < 9 || v.length % 3 !== 0 || v.length > 3000)
        return `cannot be read (it needs 3 to 1000 vertices of 3 numbers, it has ${v.length} numbers)`;
      return 'has a number beyond ±1e6';
    },
  },
  norm: { type: 'bool', default: true },
  // 2 (as lab 7's default): from the assignment's eye (1 1 3) the normalised cube reaches 1.88
  // plane units from the centre, so the example of 5.3 is seen whole (1.5 cropped it)
  extent: { type: 'number', default: 2, min: 0.01, max: 1000 },
  gl: { type: 'bool', default: true },
} satisfies Schema;
type Params = Values<typeof schema>;

/** Shown instead of a number beyond any double: a vertex with z_o a hair above 0, level with the eye. */
const TOO_LARGE = 'too large (z_o ≈ 0)';
const BG = rgba(255, 255, 255),
  SHAPE = rgba(36, 88, 198);
const AXES = [rgba(200, 50, 50), rgba(30, 140, 60), rgba(140, 60, 200)];
const toGl = (c: number): [number, number, number, number] => [(c & 255) / 255, ((c >>> 8) & 255) / 255, ((c >>> 16) & 255) / 255, 1];

const STYLE = `
.proj-page .file-picker { display:inline-block; padding:4px 10px; border:1px solid var(--line); border-radius:6px; background:#f3f6fb; cursor:pointer; font-size:14px; }
.proj-page .drop-zone.drop-hover { outline: 2px dashed var(--accent); background:#eef3fd; }
.proj-page .views canvas { cursor: grab; touch-action: none; } .proj-page .views canvas:active { cursor: grabbing; }
.proj-page canvas.gl { border: 1px solid var(--line); }
.proj-page .fb-stack:has(canvas.fb:focus-visible) { outline: 3px solid #6ea0ff; outline-offset: 1px; }
.proj-page canvas.fb:focus-visible { outline: none; }
.proj-page .mats { display:flex; flex-wrap:wrap; gap: 10px 18px; }
.proj-page table.m td { padding: 1px 6px; text-align:right; font-variant-numeric: tabular-nums; font-size: 13px; }
.proj-page table.m { border-left: 2px solid #999; border-right: 2px solid #999; }
.proj-page table.pv td, .proj-page table.pv th { padding: 1px 8px; text-align:right; font-variant-numeric: tabular-nums; font-size: 13px; }
`;

export function mount(root: HTMLElement, ctx: PageContext): void {
  const { values, problems } = readParams(schema, ctx.query);
  const p = values as Params;
  for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  const save = () => ctx.setQuery(writeParams(schema, p));

  let rawBody: Body | null = null; // as loaded (turned by the up axis)
  let body: Body | null = null; // as drawn (normalised when p.norm)
  let geometryKey = '';

  const fb = new Framebuffer(W, HGT);
  const view = new CanvasView(fb, { label: 'our projection (Bresenham lines)', exportName: 'icg-projection.png', zooms: [1, 2] });
  view.canvas.id = 'proj-canvas';
  const glr = p.gl ? createGlLines(W, HGT) : ({ ok: false, error: 'The WebGL view is switched off.' } as const);
  const lines = glr.ok ? glr.value : null;
  const glBox = h('div', { class: 'gl-box' });
  if (!glr.ok) glBox.append(h('p', { class: 'muted', text: glr.error }));
  else {
    glr.value.view.canvas.id = 'gl-canvas';
    glBox.append(glr.value.view.canvas);
    ctx.onCleanup(() => glr.value.dispose());
  }

  const message = h('div', { id: 'proj-message' });
  const eyeWarn = h('div', { id: 'eye-warning' });
  const alphaNote = h('div', { id: 'alpha-note' });
  const compare = h('p', { class: 'result', id: 'gl-distance' });
  const mats = h('div', { class: 'mats', id: 'matrices' });
  const table = h('div', { id: 'projected' });

  const vecFields = (key: 'eye' | 'gaze') =>
    [0, 1, 2].map((i) =>
      numberField(
        `${key === 'eye' ? 'O' : 'G'}${'xyz'[i]}`,
        p[key][i],
        (v) => {
          p[key][i] = v;
          save();
          schedule();
        },
        { id: `${key}${'xyz'[i]}`, width: '5.5em', min: -MAX_SCENE_COORD, max: MAX_SCENE_COORD },
      ),
    );
  const eyeF = vecFields('eye'),
    gazeF = vecFields('gaze');
  const showSel = select(
    'draw',
    ['polygon', ...BODY_NAMES].map((s) => [s, s === 'polygon' ? 'the scene polygon' : s] as [string, string]),
    p.show,
    (v) => source.choose(v),
  );
  const showSelect = showSel.querySelector('select')!;
  showSelect.id = 'show-select';
  const zone = h('div', { class: 'drop-zone' });
  const source = bodySource({
    p,
    key: 'show',
    save,
    select: showSelect,
    dropTarget: zone,
    picker: { label: 'Open scene or .obj…', accept: '.txt,.scene,.obj', id: 'scene-file' },
    message,
    slot: 'projection',
    fallback: 'cube',
    signal: ctx.signal,
    onText: (name, text) => openFile(name, text),
    onBody: (b) => {
      rawBody = b;
      prepareBody();
    },
  });
  const saveSceneBtn = button('Save scene…', () => saveScene(), {
    class: 'small',
    id: 'save-scene',
    title: 'download eye, gaze and the polygon (or the body) as a scene text file',
  });
  const extentF = numberField(
    'plane half-width',
    p.extent,
    (v) => {
      p.extent = v;
      save();
      schedule();
    },
    { id: 'extent', min: 0.01, max: 1000, width: '5em' },
  );

  root.append(
    h('style', { text: STYLE }),
    h(
      'div',
      { class: 'proj-page' },
      h('h1', { text: 'Lab 5: view transformation and perspective projection' }),
      h('p', {
        class: 'lead',
        text: 'The eye O looks at the gaze G. T = T1 T2 T3 T4 T5 (5.6) takes the scene into the eye system, P (5.10) projects it onto the plane at H = |O − G|, x_p = x_o H / z_o, y_p = y_o H / z_o (5.9). Left: our Bresenham lines; right: WebGL with gl-matrix lookAt and perspective. Drag a view to orbit the eye around G, use the wheel to move it closer or farther; or Tab to a view and use the keys listed under “About this lab”. A scene file or an .obj can be dropped on this page.',
      }),
      zone,
    ),
  );
  zone.append(
    h(
      'section',
      { class: 'panel' },
      h('div', { class: 'row' }, h('div', {}, ...eyeF.map((f) => f.el)), h('div', {}, ...gazeF.map((f) => f.el))),
      h(
        'div',
        { class: 'row' },
        showSel,
        source.el,
        saveSceneBtn,
        checkbox('normalise the body into [−1, 1] (7.2)', p.norm, (v) => {
          p.norm = v;
          save();
          prepareBody();
        }),
        extentF.el,
      ),
      message,
      eyeWarn,
      alphaNote,
    ),
    h('section', { class: 'panel views' }, h('div', { class: 'row' }, view.element, glBox), compare),
    h('section', { class: 'panel' }, h('h2', { text: 'T1 … T5, T and P' }), mats),
    h('section', { class: 'panel' }, h('h2', { text: 'Projected vertices' }), table),
  );

  function showMessage(text: string, kind: 'error' | 'warn' | 'info' = 'error') {
    clear(message);
    if (text) message.append(h('div', { class: `notice ${kind}`, text }));
  }

  function openFile(name: string, text: string) {
    const looksObj = /^\s*(v|f)\s/m.test(text) && /^\s*f\s/m.test(text);
    if (/\.obj$/i.test(name) || (looksObj && !/^\s*eye\s/m.test(text))) {
      source.open(name, text);
      return;
    }
    const s = parseScene(text);
    if (!s.ok) {
      showMessage(`${name}: line ${s.line}: ${s.error}. Nothing was changed.`);
      return;
    }
    if (s.body !== undefined && !isBodyName(s.body)) {
      showMessage(`${name}: unknown body "${s.body.slice(0, 20)}": use one of ${BODY_NAMES.join(', ')}.`);
      return;
    }
    p.eye = [...s.eye];
    p.gaze = [...s.gaze];
    if (s.points.length > MAX_SCENE_POINTS) {
      showMessage(
        `${name}: the polygon has ${s.points.length} vertices; this page accepts at most ${MAX_SCENE_POINTS}. Nothing was changed.`,
      );
      return;
    }
    if (s.points.length >= 3) p.poly = s.points.flat();
    else if (s.points.length > 0) {
      showMessage(`${name}: a polygon needs at least 3 vertices, the file has ${s.points.length}.`);
      return;
    }
    p.show = s.body ?? 'polygon';
    p.up = 'z'; // a scene names a bundled body, which keeps its orientation
    save();
    syncFields();
    showMessage(`${name} loaded.`, 'info');
    void source.sync(); // a body the scene names comes through onBody
    prepareBody(); // the new eye, gaze and polygon
  }

  /** The scene as a text file: eye, gaze and the polygon, or `body NAME` for a bundled body. */
  function saveScene() {
    const bundled = isBodyName(p.show) ? p.show : undefined;
    const note =
      p.show === 'file'
        ? `the page showed the dropped body ${source.fileName}; a scene file names only bundled bodies, so the polygon is saved`
        : undefined;
    downloadText('icg-scene.txt', formatScene(p.eye, p.gaze, pointsOf(p.poly), bundled, note));
  }

  function syncFields() {
    eyeF.forEach((f, i) => f.set(p.eye[i]));
    gazeF.forEach((f, i) => f.set(p.gaze[i]));
    extentF.set(p.extent);
  }

  function prepareBody() {
    body = rawBody && p.show !== 'polygon' ? (p.norm ? normalizeBody(rawBody) : rawBody) : null;
    geometryKey = '';
    schedule();
  }

  let frame = 0;
  function schedule() {
    if (frame) return;
    frame = requestAnimationFrame(() => {
      frame = 0;
      render();
    });
  }
  ctx.onCleanup(() => cancelAnimationFrame(frame));

  /** Scene vertices and segments of what is drawn, axes first (4 vertices, 3 segments). */
  function geometry(): { verts: Float64Array; segs: Uint32Array } {
    const axes = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
    if (body) {
      const verts = new Float64Array(12 + body.vertices.length);
      verts.set(axes);
      verts.set(body.vertices, 12);
      const segs = new Uint32Array(6 + body.edges.length);
      segs.set([0, 1, 0, 2, 0, 3]);
      for (let i = 0; i < body.edges.length; i++) segs[6 + i] = body.edges[i] + 4;
      return { verts, segs };
    }
    const n = p.poly.length / 3;
    const verts = Float64Array.from([...axes, ...p.poly]);
    const segs = new Uint32Array(6 + 2 * n);
    segs.set([0, 1, 0, 2, 0, 3]);
    for (let i = 0; i < n; i++) {
      segs[6 + 2 * i] = 4 + i;
      segs[7 + 2 * i] = 4 + ((i + 1) % n);
    }
    return { verts, segs };
  }

  function render() {
    const v = viewTransform(p.eye, p.gaze);
    fb.clear(BG);
    lines?.clear([1, 1, 1]);
    clear(mats);
    clear(table);
    clear(eyeWarn);
    clear(alphaNote);
    if (!v.ok) {
      view.present();
      compare.textContent = '—';
      showMessage(`Cannot build T: ${v.error}. Move the eye away from the gaze.`);
      return;
    }
    if (message.querySelector('.notice.error')?.textContent?.startsWith('Cannot build T')) showMessage('');
    const { T, H } = v;
    if (v.vertical) {
      const above = p.eye[2] > p.gaze[2];
      const up = viewUp(T)
        .map((c) => formatNumber(c, 5))
        .join(' ');
      alphaNote.append(
        h('div', {
          class: 'notice info',
          text: `The eye is straight ${above ? 'above' : 'below'} the gaze (x_g1 = y_g1 = 0), so 5.3 gives no α (sin α and cos α are 0/0): this page takes α = 0 (T2 = I, β = ${above ? '180' : '0'}°), and scene ${above ? '+x' : '−x'} is up on the screen. WebGL's lookAt gets that up vector, (${up}), since (0 0 1) is parallel to the view.`,
        }),
      );
    }
    const vp = makeViewport(W, HGT, p.extent);
    const { verts, segs } = geometry();
    for (let a = 0; a < 3; a++) drawSceneSegment(fb, T, H, vp, 0, 0, 0, a === 0 ? 1 : 0, a === 1 ? 1 : 0, a === 2 ? 1 : 0, AXES[a]);
    if (body) drawWireframe(fb, body, T, H, vp, SHAPE);
    else
      for (let i = 6; i < segs.length; i += 2) {
        const a = segs[i] * 3,
          b = segs[i + 1] * 3;
        drawSceneSegment(fb, T, H, vp, verts[a], verts[a + 1], verts[a + 2], verts[b], verts[b + 1], verts[b + 2], SHAPE);
      }
    view.present();

    const glm = glMatrices(p.eye, p.gaze, H, vp);
    if (lines) {
      const key = body ? `body:${body.name}:${p.norm}:${body.vertexCount}` : `poly:${p.poly.join(',')}`;
      if (key !== geometryKey) {
        lines.setGeometry(verts, segs);
        geometryKey = key;
      }
      for (let a = 0; a < 3; a++) lines.draw(glm, toGl(AXES[a]), a * 2, 2);
      lines.draw(glm, toGl(SHAPE), 6, segs.length - 6);
    }

    // ours against WebGL's placement of every vertex (in front of the eye)
    const e = [0, 0, 0],
      ours = [0, 0];
    let worst = 0,
      compared = 0,
      behind = 0;
    const rows: HTMLElement[] = [];
    const n = verts.length / 3;
    for (let i = 4; i < n; i++) {
      toEyeAt(e, T, p.eye, verts[i * 3], verts[i * 3 + 1], verts[i * 3 + 2]);
      const pp = projectPoint(e, H);
      const gp = glPixel(glm, vp, verts[i * 3], verts[i * 3 + 1], verts[i * 3 + 2]);
      let dist = NaN;
      if (pp) toPixel(vp, pp[0], pp[1], ours);
      if (pp && gp && e[2] >= H * 0.01) dist = Math.hypot(ours[0] - gp[0], ours[1] - gp[1]);
      // a vertex a hair in front of the eye can land beyond any double on the plane: not compared
      if (Number.isFinite(dist)) {
        worst = Math.max(worst, dist);
        compared++;
      } else dist = NaN;
      if (!pp) behind++;
      if (rows.length < MAX_ROWS) {
        const f = (x: number) => (Number.isFinite(x) ? formatNumber(x, 5) : TOO_LARGE);
        const px = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : TOO_LARGE);
        rows.push(
          h(
            'tr',
            {},
            h('td', { text: String(i - 3) }),
            h('td', { text: `${f(verts[i * 3])}, ${f(verts[i * 3 + 1])}, ${f(verts[i * 3 + 2])}` }),
            h('td', { text: `${f(e[0])}, ${f(e[1])}, ${f(e[2])}` }),
            h('td', { text: pp ? `${f(pp[0])}, ${f(pp[1])}` : 'behind the eye' }),
            h('td', { text: pp ? `${px(ours[0])}, ${px(ours[1])}` : '—' }),
            h('td', { text: gp ? `${px(gp[0])}, ${px(gp[1])}` : '—' }),
            h('td', { text: Number.isNaN(dist) ? '—' : dist > 0 && dist < 1e-3 ? dist.toExponential(1) : dist.toFixed(4) }),
          ),
        );
      }
    }
    compare.textContent = compared
      ? `Largest distance between our projected vertices and WebGL's: ${worst > 0 && worst < 1e-3 ? worst.toExponential(1) : worst.toFixed(4)} px over ${compared} vertices${worst < 0.5 ? ' (under half a pixel)' : ''}${behind ? `; ${behind} behind the eye` : ''}.`
      : 'No vertex is in front of the eye.';
    compare.dataset.worst = String(worst);
    compare.classList.toggle('bad', worst >= 0.5);

    table.append(
      h('p', {
        class: 'muted',
        text: `Scene → eye system (x_o, y_o, z_o) = [x y z 1] T → plane (x_p, y_p) by 5.9 → pixels by the shared viewport (y up, integer = pixel centre; ${formatNumber(vp.scale, 5)} px per plane unit). ${n - 4 > MAX_ROWS ? `First ${MAX_ROWS} of ${n - 4} vertices.` : ''}`,
      }),
      h(
        'table',
        { class: 'data pv' },
        h(
          'tr',
          {},
          ...['#', 'scene x, y, z', 'eye x_o, y_o, z_o', 'plane x_p, y_p', 'our pixel', 'WebGL pixel', 'distance'].map((t) =>
            h('th', { text: t }),
          ),
        ),
        ...rows,
      ),
    );

    const mt = (name: string, m: ArrayLike<number>) =>
      h(
        'div',
        { 'data-matrix': name },
        h('div', { class: 'mono', text: `${name} =` }),
        h('table', { class: 'm' }, ...matrixRows(m).map((r) => h('tr', {}, ...r.map((x) => h('td', { text: formatNumber(x, 5) }))))),
      );
    mats.append(
      mt('T1', v.T1),
      mt('T2', v.T2),
      mt('T3', v.T3),
      mt('T4', v.T4),
      mt('T5', v.T5),
      mt('T', T),
      mt('P', perspective(H)),
      h('div', { class: 'mono', id: 'H-value', text: `H = |O − G| = ${formatNumber(H, 8)}` }),
    );

    if (body) {
      const r = pointInBody(body, p.eye);
      if (r.verdict !== 'outside')
        eyeWarn.append(
          h('div', {
            class: 'notice warn',
            text: `The eye is ${r.verdict === 'inside' ? 'inside' : 'on the surface of'} the body (5.3: "the eye must not be specified inside of the object"). What is behind the eye is clipped at the near plane.`,
          }),
        );
    }
  }

  const orbitTargets = [view.canvas, ...(lines ? [lines.view.canvas] : [])];
  for (const t of orbitTargets)
    attachOrbitControl(t, {
      signal: ctx.signal,
      get: () => ({ eye: p.eye, gaze: p.gaze }),
      set: (eye) => {
        p.eye = eye;
        save();
        syncFields();
        schedule();
      },
    });

  ctx.onQueryChange((q) => {
    const next = readParams(schema, q).values as Params;
    const normChanged = next.norm !== p.norm;
    Object.assign(p, next);
    syncFields();
    source.sync(); // a new body or up axis comes through onBody
    if (normChanged) prepareBody();
    else {
      geometryKey = '';
      schedule();
    }
  });
  source.sync();
}
