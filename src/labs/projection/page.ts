// Lab 5, #/projection: assignment 5.3. A scene (eye, gaze, polygon vertices, or a body) through
// T = T1…T5 (5.6) and P (5.10), drawn by our Bresenham lines and, beside it, by WebGL with
// gl-matrix lookAt + perspective matched to our H and viewport; the page prints the largest
// distance in pixels between the two projections. Drag to orbit the eye, wheel to move it.
import { normalizeBody, type Body } from '../../geometry/body.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { MAX_SCENE_COORD } from '../../formats/scene.ts';
import { h, button } from '../../ui/dom.ts';
import { bodySource, type BodySource } from '../../ui/body-source.ts';
import { attachOrbitControl } from '../../ui/orbit-control.ts';
import { definePage, type Kit } from '../../app/page-kit.ts';
import { zoomInLink } from '../../app/zoom-link.ts';
import { schema } from './params.ts';
import { ProjectionPicture } from './picture.ts';
import { ProjectionReadout } from './readouts.ts';
import { isObjText, readSceneFile, saveScene } from './scene-file.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { projectionCode } from './code.ts';
import { projectionSteps, type ProjectionSteps } from './steps.ts';
import './projection.css';

export { schema } from './params.ts';
export { VIEW_WIDTH, VIEW_HEIGHT } from './picture.ts';
type K = Kit<typeof schema>;

const page = definePage(schema, (kit) => {
  const p = kit.p;
  const zoom = zoomInLink(kit, () => picture.view);
  const picture = new ProjectionPicture(p.gl, kit.signal, zoom);
  const readout = new ProjectionReadout();
  const message = h('div', { id: 'proj-message' });
  const say = kit.noticesIn(message);
  const steps = projectionSteps(kit, picture); // the T1 … T5, P walk (steps.ts)

  let raw: Body | null = null; // as loaded (turned by the up axis)
  let shown: { raw: Body | null; norm: boolean; body: Body | null } = { raw, norm: p.norm, body: null }; // as drawn (normalised when p.norm)
  const current = (): Body | null => {
    const r = p.show === 'polygon' ? null : raw;
    if (shown.raw !== r || shown.norm !== p.norm) shown = { raw: r, norm: p.norm, body: r && p.norm ? normalizeBody(r) : r };
    return shown.body;
  };

  const showSel = kit.select(
    'show',
    'draw',
    ['polygon', ...BODY_NAMES].map((s) => [s, s === 'polygon' ? 'the scene polygon' : s] as const),
    { id: 'show-select' },
  );
  showSel.input.addEventListener('change', () => source.choose(showSel.input.value), { signal: kit.signal });
  const zone = h('div', { class: 'drop-zone' });
  const source = bodySource(kit, {
    key: 'show',
    select: showSel.input,
    dropTarget: zone,
    picker: { label: 'Open scene or .obj…', accept: '.txt,.scene,.obj', id: 'scene-file' },
    message,
    slot: 'projection',
    onText: (name, text) => openText(name, text),
    onBody: (b) => ((raw = b), kit.redraw()),
  });
  kit.onLink(() => void source.sync()); // a new body or up axis comes through onBody

  /** A dropped or opened file: an OBJ for the body source, or a scene that replaces eye, gaze and polygon. */
  function openText(name: string, text: string) {
    say('scene', null);
    if (isObjText(name, text)) return source.open(name, text);
    const r = readSceneFile(p, name, text);
    say('scene', r.text, r.kind);
    if (r.kind === 'error') return;
    kit.refresh(true);
    kit.changed();
    void source.sync(); // a body the scene names comes through onBody
  }

  kit.root.append(h('div', { class: 'proj-page' }, zone));
  zone.append(...pagePanels(kit, { showSel: showSel.el, source, message, readout, picture, steps }));

  for (const canvas of picture.canvases)
    attachOrbitControl(canvas, {
      signal: kit.signal,
      get: () => ({ eye: p.eye, gaze: p.gaze }),
      set: (eye, dragging) => {
        p.eye = orbitRound(eye, p.gaze); // what the fields can show whole (and the link keeps)
        kit.refresh();
        kit.changed({ live: dragging });
      },
    });

  kit.draw(() => {
    if (p.show !== 'polygon' && !raw) return; // the body is on its way (onBody draws it)
    const body = current();
    const drawn = picture.draw(p, body);
    say('view', drawn.ok ? null : `Cannot build T: ${drawn.error}. Move the eye away from the gaze.`, 'error');
    readout.show(drawn, p.eye, p.gaze, body);
    steps.drawn(drawn, p.eye, p.gaze);
  });
  yourCode(kit, projectionCode(kit, current));
  void source.sync();
});
export const mount = page.mount;

/** The page's panels: the eye, the gaze and what is drawn; the views with the walk; T1 … T5, T and P; the projected vertices. */
function pagePanels(
  kit: K,
  o: {
    showSel: HTMLElement;
    source: BodySource;
    message: HTMLElement;
    readout: ProjectionReadout;
    picture: ProjectionPicture;
    steps: ProjectionSteps;
  },
): HTMLElement[] {
  const { showSel, source, message, readout, picture, steps } = o;
  const p = kit.p;
  return [
    h(
      'section',
      { class: 'panel' },
      h('div', { class: 'row' }, vecFields(kit, 'eye', 'O'), vecFields(kit, 'gaze', 'G')),
      h(
        'div',
        { class: 'row' },
        showSel,
        source.el,
        button('Save scene…', () => saveScene(p, source), {
          class: 'small',
          id: 'save-scene',
          title: 'download eye, gaze and the polygon (or the body) as a scene text file',
        }),
        kit.check('norm', 'normalise the body into [−1, 1] (7.2)').el,
        kit.number('extent', 'plane half-width', { id: 'extent', min: 0.01, max: 1000, width: '5em' }).el,
      ),
      message,
      readout.eyeWarning,
      readout.alphaNote,
    ),
    h(
      'section',
      { class: 'panel views' },
      steps.st.el,
      h(
        'div',
        { class: 'row' },
        picture.comparison.figures.ours,
        picture.comparison.figures.gl,
        picture.comparison.figures.diff,
        steps.mats,
      ),
      steps.legend,
      readout.compare,
    ),
    h('section', { class: 'panel' }, h('h2', { text: 'T1 … T5, T and P' }), readout.mats),
    h('section', { class: 'panel' }, h('h2', { text: 'Projected vertices' }), readout.table),
  ];
}

/**
 * An orbited eye to 9 significant digits of its distance from the gaze (8 decimals at the default
 * distance 3.3): short enough for its field ("1.08335(" was cut from 10 digits of each coordinate),
 * while H = |O − G| moves by under 1e-8 of itself, so the 8 digits it is shown with stay.
 */
function orbitRound(eye: readonly number[], gaze: readonly number[]): number[] {
  const r = Math.hypot(eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]);
  const d = r > 0 ? Math.max(0, Math.min(12, 8 - Math.floor(Math.log10(r)))) : 8;
  return eye.map((x) => Number(x.toFixed(d)) + 0);
}

/** The three fields of the eye (O) or the gaze (G), ids eyex … gazez: wide enough for an orbited eye (a sign and 9 digits). */
function vecFields(kit: K, key: 'eye' | 'gaze', name: string): HTMLElement {
  const range = { width: '9em', min: -MAX_SCENE_COORD, max: MAX_SCENE_COORD };
  return kit.vector(key, { id: (a) => `${key}${a}`, label: (a) => `${name}${a}`, ...range }).el;
}
