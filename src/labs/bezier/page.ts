// Lab 6, #/bezier: a spatial Bezier curve edited by dragging its control points in a top view
// (x, y) and a side view (x, z), evaluated by three methods that must agree, and flown by the
// camera: the eye (or the gaze) moves along the curve while the body is drawn as a wireframe with
// the rear faces removed by the angle test (7.1).
import {
  BezierCurve,
  METHOD_LABELS,
  BEZIER_METHODS,
  tValues,
  maxMethodDifference,
  flatPoints,
  type BezierMethod,
} from '../../geometry/bezier.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { parsePointList } from '../../formats/scene.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, numberField, select, checkbox, button } from '../../ui/dom.ts';
import { attachFileDrop } from '../../ui/file-drop.ts';
import { canvasKeys } from '../../ui/canvas-keys.ts';
import { bodySource } from '../../ui/body-source.ts';
import { readParams, writeParams } from '../../formats/params.ts';
import type { PageContext } from '../types.ts';
import { EditorView, type EditorScene } from './editor-view.ts';
import { flightCamera, renderFlight, type Camera } from '../../view/flight.ts';
import { schema, fmt, MIN_POINTS, MAX_POINTS, MAX_COORD, type Params } from './params.ts';
import { pointsPanel } from './points-panel.ts';
import { editorKey, nudge } from './keys.ts';
import './bezier.css';

export { schema };

const CAM = 480;
const COLORS = { background: rgba(16, 21, 28), body: rgba(125, 224, 160), path: rgba(70, 92, 128) };
/** Plane units from the centre of the camera view to its edge (the body fits [−1, 1]). */
const HALF_EXTENT = 2.2;
/** While playing, the hash is written at most this often (ms). */
const SAVE_EVERY = 1000;

/** Appends children to an existing element and returns it (the sections are drop targets). */
function fillIn<E extends HTMLElement>(el: E, ...children: (Node | string)[]): E {
  el.append(...children);
  return el;
}

export async function mount(root: HTMLElement, ctx: PageContext): Promise<void> {
  const { values, problems } = readParams(schema, ctx.query);
  const p: Params = values;
  for (const pr of problems) ctx.notice(`The link has a bad parameter: ${pr}.`);
  const signal = ctx.signal;

  const curve = new BezierCurve(p.pts);
  let params = tValues(p.step);
  let samples = new Float64Array(0);
  let pointsFlat: Float64Array = new Float64Array(0);
  let bodyEdges: Float64Array | null = null;
  let selected: number | null = null;
  let body: Body | null = null;
  let bodyLabel = '';
  const cam: Camera = { eye: new Float64Array(3), gaze: new Float64Array(3) };

  const save = () => ctx.setQuery(writeParams(schema, { ...p, t: Math.round(p.t * 1e4) / 1e4 }));

  // --- layout -------------------------------------------------------------------------------
  const cb = {
    onSelect: (i: number | null) => select_(i),
    onDrag: (i: number, u: number, v: number, axes: [number, number]) => {
      p.pts[i][axes[0]] = u;
      p.pts[i][axes[1]] = v;
      curveChanged();
    },
    onDragEnd: () => save(),
  };
  const top = new EditorView(
    [0, 1],
    [-8, 8, -8, 8],
    480,
    480,
    'top view of the curve (x right, y up): click to add a point, drag to move one',
    {
      ...cb,
      onDrag: (i, u, v) => cb.onDrag(i, u, v, [0, 1]),
      onAdd: (u, v) => addPoint([u, v, p.pts.length ? p.pts[p.pts.length - 1][2] : 0]),
    },
    signal,
  );
  const side = new EditorView(
    [0, 2],
    [-8, 8, -3, 5],
    480,
    240,
    'side view of the curve (x right, z up): drag a point to change its height',
    {
      ...cb,
      onDrag: (i, u, v) => cb.onDrag(i, u, v, [0, 2]),
    },
    signal,
  );
  top.view.canvas.id = 'top-view';
  side.view.canvas.id = 'side-view';

  const camFb = new Framebuffer(CAM, CAM);
  const camView = new CanvasView(camFb, {
    label: 'the camera view: the body seen from the eye',
    toolbar: true,
    exportName: 'icg-bezier-camera.png',
    zooms: [1, 2],
  });
  camView.canvas.id = 'camera-view';
  const camStatus = h('p', { class: 'mono small-status', id: 'camera-status' });
  const bodyMessage = h('div', { id: 'bezier-body-message' });
  const diffOut = h('output', { id: 'max-diff', class: 'mono' });
  const degreeOut = h('span', { id: 'degree', class: 'muted' });

  const playBtn = button('Play', () => setPlaying(!p.play), { id: 'play', class: 'primary' });
  const scrub = h('input', { type: 'range', min: '0', max: '1', step: '0.001', id: 't', 'aria-label': 't' });
  const tOut = h('output', { class: 'mono', id: 't-value' });
  scrub.addEventListener(
    'input',
    () => {
      p.t = Number(scrub.value);
      lastTime = null;
      requestRender();
      save();
    },
    { signal },
  );
  const speed = numberField(
    'speed (t per second)',
    p.speed,
    (v) => {
      p.speed = v;
      save();
    },
    { min: 0.005, max: 1, id: 'speed' },
  );
  const fixedFields = (key: 'gaze' | 'eye', label: string) =>
    h(
      'div',
      { class: 'fixed-point' },
      h('span', { class: 'muted', text: label }),
      ...[0, 1, 2].map(
        (c) =>
          numberField(
            'xyz'[c],
            p[key][c],
            (v) => {
              p[key][c] = v;
              save();
              requestRender();
            },
            { id: `${key}${c}`, width: '4.5em', min: -MAX_COORD, max: MAX_COORD },
          ).el,
      ),
    );

  const bodySelect = select(
    'body',
    BODY_NAMES.map((n) => [n, n] as [string, string]),
    p.body,
    (v) => source.choose(v),
  );
  const panel = pointsPanel({
    getPoints: () => p.pts,
    setPoints: (pts) => {
      p.pts = pts;
      selected = null;
      curveChanged();
      save();
    },
    setCoord: (i, c, v) => {
      p.pts[i][c] = v;
      curveChanged();
      save();
    },
    remove: (i) => removePoint(i),
    notice: (t, k) => ctx.notice(t, k),
    parse: parsePointList,
    signal,
  });

  const flightSection = h('section', { class: 'panel', id: 'flight' });
  const editorSection = h('section', { class: 'panel', id: 'editor' });
  const source = bodySource({
    p,
    key: 'body',
    save,
    select: bodySelect.querySelector('select')!,
    dropTarget: flightSection,
    picker: { label: 'Open an OBJ body…', accept: '.obj' },
    message: bodyMessage,
    slot: 'bezier',
    fallback: 'cube',
    signal,
    onBody: (b, info) => {
      if (b)
        setBody(
          normalizeBody(b),
          info.file ? `${info.name} (${info.restored ? 'your last file, kept in this browser' : 'opened'})` : info.name,
        );
    },
  });
  // A point-list file dropped on the editor is the new control polygon, as in the points panel.
  attachFileDrop(editorSection, (name, text) => panel.applyText(text, `“${name}”`), {
    maxBytes: 4 * 1024 * 1024,
    onError: (m) => ctx.notice(m, 'error'),
    signal,
  });
  root.append(
    h('h1', { text: 'Lab 6: Bezier curves and a camera flight' }),
    h('p', {
      class: 'lead',
      text: 'Click in the top view to add a control point, drag a point to move it (its height in the side view), Delete or Backspace removes the selected one; with the keyboard, Tab to a view and use the keys listed under “About this lab”. The curve is sampled for t = 0, step, …, 1 by the chosen method; the camera flies along it.',
    }),
    h(
      'div',
      { class: 'bezier-row' },
      fillIn(
        editorSection,
        h('h2', { text: 'Control polygon and curve' }),
        h('div', { class: 'view-label', text: 'top view (x, y), looking down the z axis' }),
        top.element,
        h('div', { class: 'view-label', text: 'side view (x, z), looking along the y axis' }),
        side.element,
        h(
          'div',
          {},
          select(
            'method',
            BEZIER_METHODS.map((m) => [m, METHOD_LABELS[m]] as [string, string]),
            p.method,
            (v) => {
              p.method = v as BezierMethod;
              curveChanged();
              save();
            },
          ),
          numberField(
            'step of t',
            p.step,
            (v) => {
              p.step = v;
              params = tValues(v);
              curveChanged();
              save();
            },
            { min: 0.001, max: 1, id: 'step' },
          ).el,
        ),
        h('p', {}, 'largest difference between the three methods: ', diffOut, ' ', degreeOut),
      ),
      fillIn(
        flightSection,
        h('h2', { text: 'Camera flight' }),
        camView.element,
        bodyMessage,
        camStatus,
        h('div', { class: 'transport' }, playBtn, h('label', { class: 'field' }, h('span', { text: 't' }), scrub), tOut),
        h(
          'div',
          {},
          speed.el,
          checkbox('loop', p.loop, (v) => {
            p.loop = v;
            save();
          }),
          select(
            'moves along the curve',
            [
              ['eye', 'the eye'],
              ['gaze', 'the gaze'],
            ],
            p.moving,
            (v) => {
              p.moving = v as 'eye' | 'gaze';
              save();
              requestRender();
            },
          ),
          checkbox('show the path', p.path, (v) => {
            p.path = v;
            save();
            requestRender();
          }),
        ),
        fixedFields('gaze', 'gaze while the eye moves'),
        fixedFields('eye', 'eye while the gaze moves'),
        h('div', { class: 'body-row' }, bodySelect, source.el, h('span', { class: 'muted', text: 'or drop an .obj here' })),
      ),
    ),
    panel.element,
  );
  // --- editing ------------------------------------------------------------------------------
  function select_(i: number | null) {
    selected = i;
    panel.setSelected(i);
    drawEditors();
  }
  function addPoint(pt: number[]) {
    if (p.pts.length >= MAX_POINTS) return ctx.notice(`At most ${MAX_POINTS} control points.`, 'warn');
    p.pts.push(pt);
    selected = p.pts.length - 1;
    panel.setSelected(selected);
    curveChanged();
    save();
  }
  function removePoint(i: number) {
    if (p.pts.length <= MIN_POINTS) {
      ctx.notice(`A Bezier curve needs at least ${MIN_POINTS} control points; add one before removing this one.`, 'warn');
      return;
    }
    p.pts.splice(i, 1);
    selected = null;
    panel.setSelected(null);
    curveChanged();
    save();
  }
  window.addEventListener(
    'keydown',
    (e) => {
      const t = e.target as HTMLElement | null;
      if (selected === null) return;
      if (e.key !== 'Delete' && e.key !== 'Backspace') return;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
      e.preventDefault();
      removePoint(selected);
    },
    { signal },
  );

  // Keyboard on the views (src/labs/bezier/keys.ts): arrows nudge the selected point in the
  // focused view's plane (Shift: by 1, else 0.1) or, with none selected, move the keyboard cursor
  // of the top view; [ ] select the previous / next point, Escape none; Enter (or Insert, A) adds a
  // point at the cursor; Space plays / pauses; Home / End put t at 0 / 1. The cursor is drawn only
  // while the top view has keyboard focus, so mouse users and screenshots see the same picture.
  let cursor: [number, number] = [0, 0];
  const keyTargets: { ev: EditorView | null; canvas: HTMLCanvasElement; keys?: { active: boolean; announce(t: string): void } }[] = [];
  for (const ev of [top, side]) {
    const entry: (typeof keyTargets)[number] = { ev, canvas: ev.view.canvas };
    entry.keys = canvasKeys(ev.view, {
      signal,
      onArrow: (dx, dy) => {
        if (selected !== null) {
          p.pts[selected] = nudge(p.pts[selected], ev.axes, dx / 10, dy / 10);
          if (ev === top) cursor = [p.pts[selected][0], p.pts[selected][1]]; // the cursor follows the point
          curveChanged();
          save();
          entry.keys?.announce(`point ${selected}: ${p.pts[selected].map(fmt).join(', ')}`);
        } else if (ev === top) {
          cursor = [
            clampTo(Math.round((cursor[0] + dx / 10) * 100) / 100, top.range[0], top.range[1]),
            clampTo(Math.round((cursor[1] + dy / 10) * 100) / 100, top.range[2], top.range[3]),
          ];
          drawEditors();
          entry.keys?.announce(`cursor x = ${cursor[0]}, y = ${cursor[1]}`);
        }
      },
      onKey: (e) => pageKey(e, ev === top ? 'top' : 'side', (text) => entry.keys?.announce(text)),
      onActiveChange: () => drawEditors(),
    });
    keyTargets.push(entry);
  }
  camView.canvas.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      if (pageKey(e, 'camera', () => {})) e.preventDefault();
    },
    { signal },
  );
  const clampTo = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));

  function pageKey(e: KeyboardEvent, where: 'top' | 'side' | 'camera', say: (t: string) => void): boolean {
    const a = editorKey(e.key, selected, p.pts.length);
    if (!a) return false;
    switch (a.kind) {
      case 'select':
        select_(a.index);
        say(a.index === null ? 'no point selected' : `point ${a.index} selected: ${p.pts[a.index].map(fmt).join(', ')}`);
        if (a.index !== null && where === 'top') cursor = [p.pts[a.index][0], p.pts[a.index][1]];
        return true;
      case 'add':
        if (where !== 'top') return false;
        addPoint([cursor[0], cursor[1], p.pts.length ? p.pts[p.pts.length - 1][2] : 0]);
        say(`point ${p.pts.length - 1} added at x = ${cursor[0]}, y = ${cursor[1]}`);
        return true;
      case 'play':
        setPlaying(!p.play);
        say(p.play ? 'playing' : `paused at t = ${p.t.toFixed(3)}`);
        return true;
      case 't':
        p.t = a.t;
        lastTime = null;
        save();
        requestRender();
        say(`t = ${a.t}`);
        return true;
    }
  }

  function curveChanged() {
    curve.setPoints(p.pts);
    pointsFlat = flatPoints(p.pts);
    if (samples.length !== params.length * 3) samples = new Float64Array(params.length * 3);
    curve.sample(params, p.method as BezierMethod, samples);
    const d = maxMethodDifference(curve, params);
    diffOut.textContent = d === 0 ? '0' : d.toExponential(1);
    degreeOut.textContent = `(${p.pts.length} control points, degree ${p.pts.length - 1}, ${params.length} values of t)`;
    panel.refresh(selected);
    requestRender();
  }

  // --- body ---------------------------------------------------------------------------------
  function setBody(b: Body, label: string) {
    body = b;
    bodyLabel = label;
    const E = b.edges,
      v = b.vertices;
    bodyEdges = new Float64Array(E.length * 3);
    for (let k = 0; k < E.length; k++) bodyEdges.set(v.subarray(E[k] * 3, E[k] * 3 + 3), k * 3);
    requestRender();
  }

  // --- drawing and the animation ------------------------------------------------------------
  const scene: EditorScene = { points: pointsFlat, curve: samples, selected: null, eye: null, gaze: null, moving: 'eye', bodyEdges: null };
  function drawEditors() {
    const kbTop = keyTargets[0]?.keys?.active ?? false;
    scene.cursor = kbTop && selected === null ? cursor : null;
    scene.points = pointsFlat;
    scene.curve = samples;
    scene.selected = selected;
    scene.eye = cam.eye;
    scene.gaze = cam.gaze;
    scene.moving = p.moving as 'eye' | 'gaze';
    scene.bodyEdges = bodyEdges;
    top.draw(scene);
    side.draw(scene);
  }
  let frames = 0;
  let lastStatus = -Infinity;
  const times: number[] = [];
  function drawCamera() {
    flightCamera(curve, p.t, p.method as BezierMethod, p.moving as 'eye' | 'gaze', p.moving === 'eye' ? p.gaze : p.eye, cam);
    scrub.value = String(p.t);
    tOut.textContent = `t = ${p.t.toFixed(3)}`;
    if (!body) return;
    const t0 = performance.now();
    const r = renderFlight(camFb, body, cam, HALF_EXTENT, COLORS, p.path ? samples : null);
    camView.present();
    const ms = performance.now() - t0;
    times.push(ms);
    if (times.length > 60) times.shift();
    frames++;
    camView.canvas.dataset.frames = String(frames);
    camView.canvas.dataset.ms = (times.reduce((a, b) => a + b, 0) / times.length).toFixed(3);
    // While flying, the status text (and its inside test, ray casting for the bunny) is
    // refreshed ten times a second: re-laying out text every frame costs more than the drawing.
    if (p.play && t0 - lastStatus < 100) return;
    lastStatus = t0;
    const e = cam.eye;
    const where = `eye (${fmt(e[0])}, ${fmt(e[1])}, ${fmt(e[2])})`;
    if (!r.ok) {
      camStatus.textContent = `${where}: ${r.error}.`;
      return;
    }
    const inside = pointInBody(body, e).verdict !== 'outside';
    camStatus.textContent =
      `${bodyLabel} · ${where} · H = ${fmt(r.H)} · faces drawn ${r.visible} of ${r.faces} (${r.faces - r.visible} rear faces removed by the angle test)` +
      (inside ? ' · the eye is inside the body!' : '');
    camStatus.classList.toggle('bad', inside);
  }
  let pending = 0;
  function requestRender() {
    if (p.play || pending) return; // the animation loop draws every frame anyway
    pending = requestAnimationFrame(() => {
      pending = 0;
      renderAll();
    });
  }
  function renderAll() {
    drawCamera();
    drawEditors();
  }

  let raf = 0;
  let lastTime: number | null = null;
  let lastSave = 0;
  const tickTimes: number[] = []; // whole animation frames (camera, editors, hash), for the benchmark
  function tick(now: number) {
    raf = 0;
    if (!p.play) return;
    if (lastTime !== null) {
      p.t += (p.speed * (now - lastTime)) / 1000;
      if (p.t >= 1) {
        if (p.loop) p.t -= Math.floor(p.t);
        else {
          p.t = 1;
          p.play = false;
          playBtn.textContent = 'Play';
          save();
        }
      }
    }
    lastTime = now;
    const t0 = performance.now();
    drawCamera();
    // The curve and handles only change on edits; while flying just the eye marker moves.
    if (top.isDragging || side.isDragging) drawEditors();
    else {
      top.view.drawOverlay();
      side.view.drawOverlay();
    }
    tickTimes.push(performance.now() - t0);
    if (tickTimes.length > 60) tickTimes.shift();
    camView.canvas.dataset.tickMs = (tickTimes.reduce((a, b) => a + b, 0) / tickTimes.length).toFixed(3);
    if (now - lastSave > SAVE_EVERY) {
      lastSave = now;
      save();
    }
    if (p.play) raf = requestAnimationFrame(tick);
  }
  function setPlaying(on: boolean) {
    if (on && !p.loop && p.t >= 1) p.t = 0; // play again from the start
    if (!on) p.t = Math.round(p.t * 1e4) / 1e4; // what the link stores, so a reload shows this frame
    p.play = on;
    playBtn.textContent = on ? 'Pause' : 'Play';
    playBtn.setAttribute('aria-pressed', on ? 'true' : 'false');
    lastTime = null;
    save();
    if (on) {
      if (pending) {
        cancelAnimationFrame(pending);
        pending = 0;
      }
      if (!raf) raf = requestAnimationFrame(tick);
    } else renderAll(); // at once: the throttled status catches up with the frame shown
  }
  ctx.onCleanup(() => {
    cancelAnimationFrame(raf);
    cancelAnimationFrame(pending);
    p.play = false;
  });

  curveChanged();
  setPlaying(p.play);
  await source.sync();
}
