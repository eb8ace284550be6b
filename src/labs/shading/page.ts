// Lab 7, #/shading: a body placed into [−1, 1] (7.2), seen through T and P of lab 5, its rear
// faces removed by one of the three tests (all three counted), drawn as a wireframe or shaded —
// constant, Gouraud, Phong — by our rasterizer with a z-buffer; beside it WebGL draws the same
// scene with gl-matrix lookAt + perspective, and a third panel shows where the two differ.
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { diffFramebuffers, type DiffResult } from '../../raster/diff.ts';
import { shadeBody, renderScene, type SceneBody, type SceneOptions, type SceneStats, type ShadingMode } from '../../shading/render.ts';
import { readFramebuffer, setGlZoom } from '../../gl/glview.ts';
import { createMeshRenderer, type MeshRenderer } from '../../gl/mesh-renderer.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear, numberField, select, checkbox } from '../../ui/dom.ts';
import { readParams, writeParams } from '../../formats/params.ts';
import { bodySource } from '../../ui/body-source.ts';
import '../../ui/canvas-keys.css';
import type { PageContext } from '../types.ts';
import { schema, lightingOf, type Params } from './params.ts';
import { attachInteraction, keyAction } from './interaction.ts';
import { statsPanel } from './stats.ts';

export { schema };

export const BACKGROUND = rgba(28, 30, 38);
const WIRE = rgba(235, 235, 235);
/** While dragging, the WebGL comparison runs once the pointer has rested this long (ours runs every frame). */
const COMPARE_AFTER_MS = 150;
/**
 * Most triangles of a dropped body this page shades. `npx tsx bench/run.ts shading-limit`: the
 * bunny subdivided 3× (235 136 triangles) takes 190–270 ms a 400² Gouraud frame in Node on the
 * loaded 2-core machine, and the WebGL/SwiftShader comparison 74–120 ms already at 58 784: at
 * 300 000 orbiting still answers a few times a second; the wireframe pages accept 1.5 M.
 */
export const MAX_SHADING_FACES = 300_000;
/** Keys on our view for the mode (1–4). */
const MODE_KEYS: Record<string, ShadingMode> = { 1: 'wire', 2: 'flat', 3: 'gouraud', 4: 'phong' };
const MODE_LABEL: Record<string, string> = { wire: 'wireframe', flat: 'constant', gouraud: 'Gouraud', phong: 'Phong' };

const STYLE = `
.shading-page .views { display:flex; flex-wrap:wrap; gap:12px; align-items:flex-start; }
.shading-page .views figure { margin:0; }
.shading-page .views figcaption { font-size:13px; color:var(--muted); margin-bottom:4px; }
.shading-page canvas.fb { background:#1c1e26; touch-action:none; }
.shading-page .drop-zone { border:2px dashed transparent; border-radius:10px; }
.shading-page .drop-zone.drop-hover { border-color: var(--accent); background:#eef3fd; }
.shading-page .file-picker { display:inline-block; padding:4px 10px; border:1px solid var(--line); border-radius:6px; background:#f3f6fb; cursor:pointer; font-size:14px; }
.shading-page input[type=color] { width:3em; height:1.8em; padding:0; border:1px solid var(--line); }
.shading-page .stats td { padding:1px 12px 1px 0; font-variant-numeric: tabular-nums; }
`;

export function mount(root: HTMLElement, ctx: PageContext): void {
  const { values, problems } = readParams(schema, ctx.query);
  const p = values as Params;
  for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  const save = () => ctx.setQuery(writeParams(schema, p));

  let body: Body | null = null;
  let scene: SceneBody | null = null;
  let bodyGen = 0; // counts the bodies shown (the eye check runs again for a new one)
  let fb = new Framebuffer(p.size, p.size, { depth: true });
  let glFb = new Framebuffer(p.size, p.size);
  let diffFb = new Framebuffer(p.size, p.size);
  const ours = new CanvasView(fb, { label: 'our rasterizer', exportName: 'icg-shading.png', zooms: [1, 2] });
  ours.canvas.id = 'shading-ours';
  const diffView = new CanvasView(diffFb, {
    label: 'difference between ours and WebGL',
    exportName: 'icg-shading-diff.png',
    zooms: [1, 2],
  });
  diffView.canvas.id = 'shading-diff';
  const glBox = h('div', { id: 'shading-gl-box' });
  let mesh: MeshRenderer | null = null;
  const message = h('div', { id: 'shading-message' });
  const eyeNote = h('div', { id: 'shading-eye-note' });
  const stats = statsPanel();

  // --- controls
  const bodySelect = select('body', [...BODY_NAMES], p.body === 'file' ? 'bunny' : p.body, (v) => source.choose(v));
  bodySelect.querySelector('select')!.id = 'shading-body';
  const modeSelect = select('mode', Object.entries(MODE_LABEL), p.mode, (v) => {
    p.mode = v as ShadingMode;
    changed();
  });
  modeSelect.querySelector('select')!.id = 'shading-mode';
  const bfSelect = select(
    'rear faces removed by',
    [
      ['angle', 'angle (7.1)'],
      ['plane', 'eye side of plane (4.9)'],
      ['projection', 'projected orientation (7.3)'],
      ['off', 'nothing (all drawn)'],
    ],
    p.backfaces,
    (v) => {
      p.backfaces = v as Params['backfaces'];
      changed();
    },
  );
  bfSelect.querySelector('select')!.id = 'shading-backfaces';
  const sizes = [256, 400, 512, 768, 1024];
  if (!sizes.includes(p.size)) sizes.push(p.size);
  const sizeSelect = select(
    'size',
    sizes.sort((a, b) => a - b).map((n) => [String(n), `${n}×${n}`] as [string, string]),
    String(p.size),
    (v) => {
      p.size = Number(v);
      resize();
      changed();
    },
  );
  sizeSelect.querySelector('select')!.id = 'shading-size';
  const toggles = [
    checkbox('z-buffer', p.zbuffer, (v) => {
      p.zbuffer = v;
      changed();
    }),
    checkbox('perspective-correct', p.persp, (v) => {
      p.persp = v;
      changed();
    }),
    checkbox('minimax rectangle', p.minimax, (v) => {
      p.minimax = v;
      changed();
    }),
    checkbox('specular (7.9)', p.specular, (v) => {
      p.specular = v;
      changed();
    }),
    checkbox('distance (7.10)', p.distance, (v) => {
      p.distance = v;
      changed();
    }),
    checkbox('RGB', p.rgb, (v) => {
      p.rgb = v;
      changed();
    }),
    checkbox('WebGL comparison', p.gl, (v) => {
      p.gl = v;
      setupGl();
      changed();
    }),
    checkbox('orient faces', p.orient, (v) => {
      p.orient = v;
      save();
      if (rawBody) use(rawBody, rawLabel);
    }),
  ];
  const ids = ['zbuffer', 'persp', 'minimax', 'specular', 'distance', 'rgb', 'gl', 'orient'];
  toggles.forEach((t, i) => (t.querySelector('input')!.id = `shading-${ids[i]}`));
  toggles[5].title =
    'the body and light colours scale k_a, k_d and I_i per channel; without RGB the one intensity of the assignment (I_r) is drawn grey';
  toggles[7].title =
    'a body whose faces are not consistently wound: turn faces to agree with their neighbours across shared edges, then outward (for display; untick for the file as it is)';
  const vecFields = (key: 'eye' | 'gaze' | 'light') =>
    [0, 1, 2].map((i) =>
      numberField(
        `${key} ${'xyz'[i]}`,
        p[key][i],
        (v) => {
          p[key][i] = v;
          changed();
        },
        { id: `shading-${key}-${'xyz'[i]}`, width: '4.5em' },
      ),
    );
  const eyeF = vecFields('eye'),
    gazeF = vecFields('gaze'),
    lightF = vecFields('light');
  const num = (key: 'Ia' | 'ka' | 'Ii' | 'kd' | 'ks' | 'n' | 'k' | 'extent', min: number, max: number) =>
    numberField(
      key === 'extent' ? 'extent' : key,
      p[key],
      (v) => {
        p[key] = v;
        changed();
      },
      { min, max, id: `shading-${key}`, width: '4em' },
    );
  const numF = [
    num('Ia', 0, 255),
    num('ka', 0, 1),
    num('Ii', 0, 1000),
    num('kd', 0, 1),
    num('ks', 0, 1),
    num('n', 0.1, 1000),
    num('k', 0, 100),
    num('extent', 0.05, 50),
  ];
  const colourInput = (key: 'colour' | 'lightColour', label: string) => {
    const c = h('input', { type: 'color', value: p[key], id: `shading-${key}`, 'aria-label': label });
    c.addEventListener('input', () => {
      p[key] = c.value;
      // the colours only act with RGB (without it the assignment's single intensity is drawn grey): picking one turns it on
      if (!p.rgb) {
        p.rgb = true;
        (toggles[5].querySelector('input') as HTMLInputElement).checked = true;
        showMessage(
          'RGB is now on: the body colour scales k_a and k_d per channel, the light colour I_i (without RGB the assignment’s single intensity is drawn grey).',
          'info',
        );
      }
      changed();
    });
    return h('label', { class: 'field' }, h('span', { text: label }), c);
  };
  const zone = h('div', { class: 'drop-zone' });
  const source = bodySource({
    p,
    key: 'body',
    save,
    select: bodySelect.querySelector('select')!,
    dropTarget: zone,
    picker: { label: 'Open .obj…', accept: '.obj,text/plain', id: 'shading-file' },
    message,
    slot: 'shading',
    fallback: 'bunny',
    signal: ctx.signal,
    maxFaces: { count: MAX_SHADING_FACES, verb: 'shades', note: ' (#/body and #/projection draw larger files as wireframes)' },
    onBody: (b, info) => b && use(b, info.name),
  });

  const glFigure = h('figure', {}, h('figcaption', { text: 'WebGL: gl-matrix lookAt + perspective, GLSL shading' }), glBox);
  zone.append(
    h(
      'div',
      { class: 'views' },
      h('figure', {}, h('figcaption', { text: 'ours: software rasterizer, z-buffer' }), ours.element),
      glFigure,
      h('figure', { id: 'shading-diff-figure' }, h('figcaption', { text: 'difference (magenta: > 2/255)' }), diffView.element),
    ),
  );
  root.append(
    h('style', { text: STYLE }),
    h(
      'div',
      { class: 'shading-page' },
      h('h1', { text: 'Lab 7: back faces, constant, Gouraud and Phong shading' }),
      h('p', {
        class: 'lead',
        text: 'The body is placed into [−1, 1] (7.2) and seen from the eye through T and P of lab 5. Rear faces are removed before any work; the rest is shaded with Phong’s illumination model (7.7, optionally 7.9 and 7.10) and drawn with a z-buffer. Drag the image to orbit; drag the yellow light marker to swing the light around the body (at the centre of the image it shines from the eye, on the dashed circle from the side, out at the corners from behind: the marker is then hollow); use the wheel to zoom; drop an .obj file on the images. Keyboard: Tab to our image; the keys are listed under “About this lab”.',
      }),
      h(
        'section',
        { class: 'panel' },
        h('div', { class: 'row' }, bodySelect, source.el, modeSelect, bfSelect, sizeSelect),
        h('div', { class: 'row' }, ...toggles),
        h('div', {}, ...eyeF.map((f) => f.el), ...gazeF.map((f) => f.el)),
        h('div', {}, ...lightF.map((f) => f.el), colourInput('colour', 'body colour'), colourInput('lightColour', 'light colour')),
        h('div', {}, ...numF.map((f) => f.el)),
        message,
        eyeNote,
      ),
      zone,
      stats.element,
    ),
  );

  function showMessage(text: string, kind: 'error' | 'warn' | 'info' = 'error') {
    clear(message);
    if (text) message.append(h('div', { class: `notice ${kind}`, text }));
  }

  // the zoom of our view sets the other two panels' (CSS size only)
  ours.element.querySelector('select.zoom')?.addEventListener(
    'change',
    () => {
      if (mesh) setGlZoom(mesh.view, ours.zoom);
      diffView.setZoom(ours.zoom);
    },
    { signal: ctx.signal },
  );

  // --- WebGL side
  function setupGl() {
    mesh?.dispose();
    mesh = null;
    clear(glBox);
    glFigure.hidden = !p.gl;
    diffView.element.parentElement!.hidden = !p.gl;
    if (!p.gl) return;
    const r = createMeshRenderer(p.size, p.size);
    if (!r.ok) {
      glBox.append(h('p', { class: 'notice warn', text: r.error }));
      return;
    }
    mesh = r.value;
    mesh.view.canvas.id = 'shading-gl-canvas';
    setGlZoom(mesh.view, ours.zoom);
    glBox.append(mesh.view.canvas);
    if (scene) mesh.setBody(scene);
  }

  // --- the scene
  const interaction = attachInteraction(
    ours,
    () => p,
    (what, dragging) => {
      if (what !== 'extent') p[what] = p[what].map(round3);
      fieldsDirty = true; // the fields follow with the numbers (see frame)
      changed(dragging);
    },
    ctx.signal,
  );

  // --- the keyboard on our view (focusable): the pointer's gestures and the main switches
  ours.canvas.parentElement?.classList.add('kb-canvas'); // the focus ring goes on the stack (canvas-keys.css)
  diffView.canvas.parentElement?.classList.add('kb-canvas');
  ours.canvas.setAttribute(
    'aria-keyshortcuts',
    'ArrowLeft ArrowRight ArrowUp ArrowDown Shift+ArrowLeft Shift+ArrowRight Shift+ArrowUp Shift+ArrowDown + - 1 2 3 4 B Z',
  );
  const live = h('span', { class: 'visually-hidden', role: 'status', 'aria-live': 'polite', id: 'shading-key-said' });
  ours.element.append(live);
  let lastBackfaces: Params['backfaces'] = p.backfaces === 'off' ? 'angle' : p.backfaces;
  ours.canvas.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      let said = '';
      const k = keyAction(p, e.key, e.shiftKey);
      if (k) {
        if (k.what !== 'extent') p[k.what] = p[k.what].map(round3);
        said = k.said;
        fieldsDirty = true;
      } else if (MODE_KEYS[e.key]) {
        p.mode = MODE_KEYS[e.key];
        said = `mode ${MODE_LABEL[p.mode]}`;
      } else if (e.key === 'b' || e.key === 'B') {
        if (p.backfaces !== 'off') lastBackfaces = p.backfaces;
        p.backfaces = p.backfaces === 'off' ? lastBackfaces : 'off';
        said = p.backfaces === 'off' ? 'rear faces drawn' : `rear faces removed (${p.backfaces})`;
      } else if (e.key === 'z' || e.key === 'Z') {
        p.zbuffer = !p.zbuffer;
        said = `z-buffer ${p.zbuffer ? 'on' : 'off'}`;
      } else return;
      e.preventDefault();
      live.textContent = said;
      ours.coords.textContent = said;
      syncControls();
      changed();
    },
    { signal: ctx.signal },
  );

  /** The selects, switches and fields show p (after a key or a new link). */
  function syncControls() {
    (modeSelect.querySelector('select') as HTMLSelectElement).value = p.mode;
    (bfSelect.querySelector('select') as HTMLSelectElement).value = p.backfaces;
    const flags = [p.zbuffer, p.persp, p.minimax, p.specular, p.distance, p.rgb, p.gl, p.orient];
    toggles.forEach((t, i) => ((t.querySelector('input') as HTMLInputElement).checked = flags[i]));
    eyeF.forEach((f, i) => f.set(p.eye[i]));
    gazeF.forEach((f, i) => f.set(p.gaze[i]));
    lightF.forEach((f, i) => f.set(p.light[i]));
    const nums = [p.Ia, p.ka, p.Ii, p.kd, p.ks, p.n, p.k, round3(p.extent)];
    numF.forEach((f, i) => f.set(nums[i]));
    for (const key of ['colour', 'lightColour'] as const) {
      const c = root.querySelector<HTMLInputElement>(`#shading-${key}`);
      if (c) c.value = p[key];
    }
  }

  ours.addOverlay((o) => {
    const st = lastStats;
    if (p.minimax && st && st.ok && st.minimax) {
      const r = st.minimax;
      const [x0, y0] = ours.toCss(r.x0, r.y1 + 1),
        [x1, y1] = ours.toCss(r.x1 + 1, r.y0);
      o.save();
      o.setLineDash([5, 4]);
      o.strokeStyle = '#57d9ff';
      o.lineWidth = 1.5;
      o.strokeRect(x0, y0, x1 - x0, y1 - y0);
      o.restore();
    }
    const m = interaction.lightMarker();
    ours.canvas.dataset.light = m ? `${m[0].toFixed(1)},${m[1].toFixed(1)}` : '';
    // beyond the circle where the light is at the side (half-way to the corners) it is behind the body: a hollow marker
    const [cx, cy] = ours.toCss(fb.width / 2, fb.height / 2);
    const side = Math.hypot(cx, cy) / 2;
    const behind = !!m && Math.hypot(m[0] - cx, m[1] - cy) > side;
    ours.canvas.dataset.lightSide = m ? (behind ? 'behind' : 'front') : '';
    if (interaction.draggingLight()) {
      o.save();
      o.setLineDash([4, 5]);
      o.strokeStyle = 'rgba(255, 216, 61, 0.6)';
      o.lineWidth = 1;
      o.beginPath();
      o.arc(cx, cy, side, 0, 2 * Math.PI);
      o.stroke();
      o.restore();
    }
    if (m) {
      o.beginPath();
      o.arc(m[0], m[1], 7, 0, 2 * Math.PI);
      if (!behind) {
        o.fillStyle = '#ffd83d';
        o.fill();
      }
      o.strokeStyle = behind ? '#ffd83d' : '#6b5200';
      o.lineWidth = behind ? 2.5 : 1.5;
      o.stroke();
    }
  });

  function options(): SceneOptions {
    const L = lightingOf(p);
    return {
      eye: p.eye,
      gaze: p.gaze,
      mode: p.mode as ShadingMode,
      lighting: L,
      backFaces: p.backfaces as SceneOptions['backFaces'],
      zBuffer: p.zbuffer,
      perspectiveCorrect: p.persp,
      halfExtent: p.extent,
      background: BACKGROUND,
      wireColor: WIRE,
    };
  }

  let lastStats: SceneStats | null = null;
  let lastDiff: DiffResult | null = null;
  let compared = 0,
    frames = 0;
  let raf = 0,
    wantCompare = false,
    saveTimer = 0;
  let compareTimer = 0;
  function changed(isDrag = false) {
    dragging = isDrag;
    if (!dragging) save();
    else {
      clearTimeout(saveTimer);
      saveTimer = window.setTimeout(save, 300);
    }
    // while dragging only our image follows (every frame); WebGL and the difference catch up when
    // the pointer rests for a moment or is released — SwiftShader's frame and the read-back would
    // otherwise cost more than a frame
    clearTimeout(compareTimer);
    if (!dragging) wantCompare = true;
    else
      compareTimer = window.setTimeout(() => {
        wantCompare = true;
        dragging = false;
        if (!raf) raf = requestAnimationFrame(frame);
      }, COMPARE_AFTER_MS);
    if (!raf) raf = requestAnimationFrame(frame);
  }
  ctx.onCleanup(() => {
    cancelAnimationFrame(raf);
    clearTimeout(saveTimer);
    clearTimeout(compareTimer);
    mesh?.dispose();
  });

  function frame() {
    raf = 0;
    if (!scene) return;
    const o = options();
    const t0 = performance.now();
    const st = renderScene(fb, scene, o);
    const ms = performance.now() - t0;
    lastStats = st;
    frames++;
    ours.present();
    eyeCheck(st.ok ? null : st.error);
    if (!st.ok) {
      stats.update(st, ms, null, null);
      return;
    }
    let glError: string | null = null;
    if (wantCompare && mesh) {
      wantCompare = false;
      const r = mesh.render(o, st.visible);
      if (!r.ok) {
        glError = r.error;
        lastDiff = null;
      } else {
        readFramebuffer(mesh.view, glFb);
        lastDiff = diffFramebuffers(fb, glFb, { tolerance: 2, out: diffFb, listLimit: 0 });
      }
      diffView.present();
      stats.element.dataset.compared = String(++compared); // for tests: a fresh comparison is on screen
    }
    // the numbers follow at most 5 times a second while dragging (a relayout per frame costs frames)
    const now = performance.now();
    if (!dragging || now - lastStatsAt > 200) {
      stats.update(st, ms, p.gl ? lastDiff : null, glError);
      lastStatsAt = now;
      if (fieldsDirty) {
        fieldsDirty = false;
        eyeF.forEach((f, i) => f.set(p.eye[i]));
        lightF.forEach((f, i) => f.set(p.light[i]));
        numF[7].set(round3(p.extent));
      }
    }
    const whole = performance.now() - t0;
    frameMs = frameMs ? frameMs * 0.9 + whole * 0.1 : whole;
    stats.element.dataset.frames = String(frames); // for the browser benchmark
    stats.element.dataset.ms = frameMs.toFixed(2); // running mean of the whole frame (ours + comparison when due)
  }
  let frameMs = 0,
    lastStatsAt = 0,
    dragging = false,
    fieldsDirty = false;

  /** Says when the view is undefined or the eye is inside the body (checked each frame; cheap). */
  let lastEyeNote = '',
    lastEyeKey = '';
  function eyeCheck(viewError: string | null) {
    let text = viewError ? `The view cannot be built: ${viewError}.` : '';
    const key = `${p.eye.join(',')}|${bodyGen}`;
    if (!text && key === lastEyeKey) return; // the eye has not moved
    lastEyeKey = text ? '' : key;
    // outside the bounding box is outside the body: the ray casting (ms for the bunny) only inside it
    const inBox = body && p.eye.every((c, i) => c >= body!.min[i] && c <= body!.max[i]);
    if (!text && body && inBox) {
      const r = pointInBody(body, p.eye);
      if (r.verdict !== 'outside')
        text = `The eye (${p.eye.map(round3).join(', ')}) is ${r.verdict === 'inside' ? 'inside the body' : 'on its surface'}: the eye must not be inside the body (5.3), what you see is its inside.`;
    }
    if (text === lastEyeNote) return;
    lastEyeNote = text;
    clear(eyeNote);
    if (text) eyeNote.append(h('div', { class: 'notice warn', text }));
  }

  /** The body as read (before orientation) and its label, to show it again when "orient faces" changes. */
  let rawBody: Body | null = null,
    rawLabel = '';
  function use(b: Body, label: string) {
    bodyGen++;
    rawBody = b;
    rawLabel = label;
    let orientation: Orientation | null = null;
    if (!b.consistent && p.orient) ({ body: b, orientation } = orientBody(b)); // for display only: the file is not changed
    body = normalizeBody(b); // section 7.2
    scene = shadeBody(body);
    mesh?.setBody(scene);
    stats.setBody(label, body, orientation, rawBody.consistent);
    changed();
  }

  function resize() {
    fb = new Framebuffer(p.size, p.size, { depth: true });
    glFb = new Framebuffer(p.size, p.size);
    diffFb = new Framebuffer(p.size, p.size);
    ours.setFramebuffer(fb);
    diffView.setFramebuffer(diffFb);
    setupGl();
  }

  ctx.onQueryChange((q) => {
    const next = readParams(schema, q).values as Params;
    const sizeChanged = next.size !== p.size;
    const glChanged = next.gl !== p.gl;
    const orientChanged = next.orient !== p.orient;
    Object.assign(p, next);
    syncControls();
    if (glChanged && !sizeChanged) setupGl();
    if (sizeChanged) {
      resize();
      (sizeSelect.querySelector('select') as HTMLSelectElement).value = String(p.size);
    }
    void source.sync(); // a new body or up axis comes through onBody
    if (orientChanged && rawBody) use(rawBody, rawLabel);
    else changed();
  });

  setupGl();
  void source.sync();
}

const round3 = (x: number): number => Math.round(x * 1000) / 1000 + 0;
