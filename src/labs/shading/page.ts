// Lab 7, #/shading: a body placed into [−1, 1] (7.2), seen through T and P of lab 5, its rear
// faces removed by one of the three tests (all three counted), drawn as a wireframe or shaded —
// constant, Gouraud, Phong — by our rasterizer with a z-buffer; beside it WebGL draws the same
// scene with gl-matrix lookAt + perspective, and a third panel shows where the two differ.
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { orientBody, type Orientation } from '../../geometry/orient.ts';
import { shadeBody } from '../../shading/render.ts';
import { h } from '../../ui/dom.ts';
import { definePage } from '../../app/page-kit.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { zoomInLink } from '../../app/zoom-link.ts';
import { schema } from './params.ts';
import { statsPanel } from './stats.ts';
import { ShadingPicture } from './picture.ts';
import { EyeNote } from './eye-note.ts';
import { bodySelect, noticeOnce, shadingDrawing, shadingLayout, shadingPointerAndKeys, shadingSource } from './page-parts.ts';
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
  const picture = new ShadingPicture(
    p.size,
    kit.signal,
    zoomInLink(kit, (): CanvasView => picture.ours),
  );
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
  const bodyInput = bodySelect(kit, (name) => source.choose(name));
  const resize = () => ((built.size = p.size), (built.gl = p.gl), picture.resize(p.size, p.gl));
  const setupGl = () => ((built.gl = p.gl), picture.setupGl(p.gl, p.size));
  const reorient = () => {
    built.orient = p.orient;
    if (rawBody) use(rawBody, rawLabel);
  };
  const hooks = { resize, gl: setupGl, orient: reorient, rgbOn: noticeOnce(message, RGB_ON) };
  const zone = h('div', { class: 'drop-zone' });
  const source = shadingSource(kit, { bodyInput, zone, message, maxFaces: MAX_SHADING_FACES, onBody: use });

  zone.append(picture.views(kit.slot('views')));
  shadingLayout(kit, { bodyInput, sourceEl: source.el, hooks, message, eyeNote, zone, stats });

  // --- the pointer and the keys on our view
  shadingPointerAndKeys(
    kit,
    picture,
    (isDrag) => ((fieldsDirty = true), changed(isDrag)),
    () => changed(),
  );

  // --- the drawing
  shadingDrawing(kit, {
    picture,
    changes,
    eyeNote,
    stats,
    body: () => ({ body, gen: bodyGen }),
    afterStats: () => {
      if (fieldsDirty) {
        fieldsDirty = false;
        kit.refresh();
      }
    },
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
