// Lab 7, #/shading: a body placed into [−1, 1] (7.2), seen through T and P of lab 5, its rear
// faces removed by one of the three tests (all three counted), drawn as a wireframe or shaded —
// constant, Gouraud, Phong — by our rasterizer with a z-buffer; beside it WebGL draws the same
// scene with gl-matrix lookAt + perspective, and a third panel shows where the two differ.
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { shadeBody } from '../../shading/render.ts';
import { h } from '../../ui/dom.ts';
import { bodySource } from '../../ui/body-source.ts';
import { definePage } from '../../app/page-kit.ts';
import { schema } from './params.ts';
import { attachInteraction } from './interaction.ts';
import { statsPanel } from './stats.ts';
import { ShadingPicture, sceneOptions } from './picture.ts';
import { EyeNote, round3 } from './eye-note.ts';
import { attachKeys } from './keys.ts';
import { colourInput, modeSelects, numberFields, sizeSelect, toggles, vecFields } from './controls.ts';
import { Changes } from './changes.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { shadingCode } from './code.ts';
import { shadingSteps } from './steps.ts';
import './shading.css';

export { schema };
export { BACKGROUND } from './picture.ts';

/**
 * Most triangles of a dropped body this page shades. `npx tsx bench/run.ts shading-limit`: the
 * bunny subdivided 3× (235 136 triangles) takes 190–270 ms a 400² Gouraud frame in Node on the
 * loaded 2-core machine, and the WebGL/SwiftShader comparison 74–120 ms already at 58 784: at
 * 300 000 orbiting still answers a few times a second; the wireframe pages accept 1.5 M.
 */
export const MAX_SHADING_FACES = 300_000;

const RGB_ON =
  'RGB is now on: the body colour scales k_a and k_d per channel, the light colour I_i (without RGB the assignment’s single intensity is drawn grey).';

const page = definePage(schema, (kit) => {
  const p = kit.p;
  const picture = new ShadingPicture(p.size, kit.signal);
  const message = h('div', { id: 'shading-message' });
  const eyeNote = new EyeNote();
  const stats = statsPanel();
  let body: Body | null = null;
  let bodyGen = 0; // counts the bodies shown (the eye check runs again for a new one)
  /** What the picture was last built for: a link that changes them rebuilds it. */
  const built = { size: p.size, gl: p.gl, orient: p.orient };

  const changes = new Changes(kit);
  const changed = (isDrag = false) => changes.changed(isDrag);
  let fieldsDirty = false; // the fields follow a drag with the numbers (see the drawing)
  kit.onCleanup(() => picture.dispose());

  // --- controls
  const bodyInput = h('select', { 'aria-label': 'body', id: 'shading-body' });
  for (const b of BODY_NAMES) bodyInput.append(h('option', { value: b, text: b }));
  bodyInput.value = p.body === 'file' ? 'bunny' : p.body;
  bodyInput.addEventListener('change', () => source.choose(bodyInput.value), { signal: kit.signal });
  const resize = () => ((built.size = p.size), (built.gl = p.gl), picture.resize(p.size, p.gl));
  const setupGl = () => ((built.gl = p.gl), picture.setupGl(p.gl, p.size));
  const reorient = () => {
    built.orient = p.orient;
    if (rawBody) use(rawBody, rawLabel);
  };
  let rgbNote: HTMLElement | null = null;
  const hooks = {
    resize,
    gl: setupGl,
    orient: reorient,
    rgbOn: () => {
      rgbNote?.remove();
      rgbNote = message.appendChild(h('div', { class: 'notice info', text: RGB_ON }));
    },
  };
  const zone = h('div', { class: 'drop-zone' });
  const source = bodySource(kit, {
    key: 'body',
    saveOnly: true,
    select: bodyInput,
    dropTarget: zone,
    picker: { label: 'Open .obj…', accept: '.obj,text/plain', id: 'shading-file' },
    message,
    slot: 'shading',
    fallback: 'bunny',
    maxFaces: { count: MAX_SHADING_FACES, verb: 'shades', note: ' (#/body and #/projection draw larger files as wireframes)' },
    onBody: (b, info) => b && use(b, info.name),
  });

  zone.append(picture.views(kit.slot('views')));
  kit.root.append(
    h(
      'div',
      { class: 'shading-page' },
      h(
        'section',
        { class: 'panel' },
        h(
          'div',
          { class: 'row' },
          h('label', { class: 'field' }, h('span', { text: 'body' }), bodyInput),
          source.el,
          ...modeSelects(kit).map((w) => w.el),
          sizeSelect(kit, resize).el,
        ),
        h('div', { class: 'row' }, ...toggles(kit, hooks)),
        h('div', {}, ...vecFields(kit, 'eye'), ...vecFields(kit, 'gaze')),
        h(
          'div',
          {},
          ...vecFields(kit, 'light'),
          colourInput(kit, 'colour', 'body colour', hooks.rgbOn),
          colourInput(kit, 'lightColour', 'light colour', hooks.rgbOn),
        ),
        h('div', {}, ...numberFields(kit)),
        message,
        eyeNote.element,
      ),
      zone,
      stats.element,
      kit.slot('walk'),
    ),
  );

  // --- the pointer and the keys on our view
  const interaction = attachInteraction(
    picture.ours,
    () => p,
    (what, isDrag) => {
      if (what !== 'extent') p[what] = p[what].map(round3);
      fieldsDirty = true;
      changed(isDrag);
    },
    kit.signal,
  );
  picture.addOverlay(p, () => interaction);
  attachKeys(
    picture.ours,
    picture.diffView,
    p,
    () => {
      kit.refresh();
      changed();
    },
    kit.signal,
    kit.say,
  );

  // --- the drawing
  let compared = 0,
    frames = 0,
    frameMs = 0,
    lastStatsAt = 0;
  kit.draw(() => {
    if (!picture.hasScene) return;
    const t0 = performance.now();
    const r = picture.render(sceneOptions(p), !changes.dragging);
    frames++;
    eyeNote.check(r.st.ok ? null : r.st.error, p.eye, body, bodyGen);
    if (!r.st.ok) return stats.update(r.st, r.ms, null, null);
    if (r.compared) stats.element.dataset.compared = String(++compared); // for tests: a fresh comparison is on screen
    // the numbers follow at most 5 times a second while dragging (a relayout per frame costs frames)
    const now = performance.now();
    if (!changes.dragging || now - lastStatsAt > 200) {
      stats.update(r.st, r.ms, p.gl ? picture.lastDiff : null, r.glError);
      lastStatsAt = now;
      if (fieldsDirty) {
        fieldsDirty = false;
        kit.refresh();
      }
    }
    const whole = performance.now() - t0;
    frameMs = frameMs ? frameMs * 0.9 + whole * 0.1 : whole;
    stats.element.dataset.frames = String(frames); // for the browser benchmark
    stats.element.dataset.ms = frameMs.toFixed(2); // running mean of the whole frame (ours + comparison when due)
  });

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
    picture.setBody(shadeBody(body));
    stats.setBody(label, body, orientation, rawBody.consistent);
    changed();
  }

  let linked = false; // a link's body is on its way: the link's stage waits for it
  kit.onLink(() => {
    if (p.size !== built.size) resize();
    else if (p.gl !== built.gl) setupGl();
    linked = true;
    void source.sync().finally(() => (linked = false)); // a new body or up axis comes through onBody
    if (p.orient !== built.orient) reorient();
    else changed();
  });

  yourCode(kit, shadingCode(kit, { body: () => body }));
  shadingSteps(kit, picture, () => !linked); // the frame's stages (steps.ts), after the drawing: it draws over it
  setupGl();
  void source.sync();
});
export const mount = page.mount;
