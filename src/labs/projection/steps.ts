// Lab 5's step-through: T1 … T5 applied one at a time, then P. Index 0 (read "step 1 of
// 7") is the scene in world coordinates, 1…5 the scene after T1, T1 T2, …, T (src/view/step-scene.ts),
// 6 the points projected onto the plane z = H, drawn with the plane; the link's `step` is the index.
// While walking, our view shows the steps through one fixed observer camera (the eye's axes and the
// scene move, animated over 300 ms between steps); the matrix applied at the step is highlighted in
// the small table beside the views. The WebGL view keeps the eye's picture.
import { formatNumber } from '../../math/common.ts';
import { rgba } from '../../raster/color.ts';
import { h, clear } from '../../ui/dom.ts';
import { stepThrough, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLinkKit } from '../../app/step-link.ts';
import { stepScene, lerpPoints, observerFor, STEP_COUNT, type P3, type StepScene } from '../../view/step-scene.ts';
import { perspective, viewTransform } from '../../view/transform.ts';
import { makeViewport } from '../../view/viewport.ts';
import { drawSceneSegment } from '../../view/wireframe.ts';
import { VIEW_WIDTH, VIEW_HEIGHT, type Drawn, type ProjectionPicture } from './picture.ts';
import './steps.css';

const ANIMATION_MS = 300;
const BG = rgba(255, 255, 255),
  SHAPE = rgba(36, 88, 198),
  FRAME = rgba(200, 200, 200),
  PLANE = rgba(120, 120, 120),
  RAY = rgba(225, 215, 170),
  GAZE = rgba(225, 150, 0);
const AXES = [rgba(200, 50, 50), rgba(30, 140, 60), rgba(140, 60, 200)];
const EYE_AXES = [rgba(240, 110, 0), rgba(0, 150, 160), rgba(20, 20, 20)];
const MAX_RAYS = 40;

const NAMES = ['world', 'T1', 'T2', 'T3', 'T4', 'T5', 'P'];
const WHAT = [
  'the scene in world coordinates, the eye O with its axes x_e, y_e, z_e (z_e towards G)',
  'T1 (5.2), the translation by −O: the eye is at the origin',
  'T2 (5.3), the rotation about z by α: G lies in the xz plane',
  'T3 (5.4), the rotation about y by β: G lies on the z axis, at (0, 0, H)',
  'T4 (5.5), x ← y, y ← −x: the eye’s y axis is the y axis',
  'T5 (5.5), the mirror x ← −x: the scene is in eye coordinates, the eye’s axes are the axes',
  'P (5.10), x_p = x H / z, y_p = y H / z: every point is on the projection plane z = H',
];

export interface ProjectionSteps {
  st: StepThrough;
  /** The small table of T1 … T5 and P (beside the views, shown while walking). */
  mats: HTMLElement;
  /** The legend of the walk's picture (under the views, shown while walking). */
  legend: HTMLElement;
  /** After each drawing of the page: paints the current step over our view while walking. */
  drawn(d: Drawn, eye: readonly number[], gaze: readonly number[]): void;
}

export function projectionSteps(kit: StepLinkKit<'step'> & { redraw(): void }, picture: ProjectionPicture): ProjectionSteps {
  const mats = h('div', { id: 'proj-step-mats', class: 'proj-step-mats', hidden: true });
  const legend = h('p', {
    id: 'proj-step-legend',
    class: 'muted proj-step-legend',
    hidden: true,
    text: 'Walk view (a fixed observer): grey, the current coordinate axes; red, green, purple, the scene’s axes x, y, z; orange, teal, black, the eye’s x_e, y_e, z_e from O; yellow, O to G; at P the plane z = H and the rays.',
  });
  let last: Drawn | null = null;
  let scene: StepScene | null = null;
  let shown: P3[] | null = null; // what our view shows now (while walking)
  let anim = 0;
  const stop = () => {
    if (anim) cancelAnimationFrame(anim);
    anim = 0;
  };
  kit.signal.addEventListener('abort', stop);

  const st = stepThrough(kit, {
    id: 'proj-step',
    label: 'T1 … T5, P',
    titles: { prev: 'previous matrix', next: 'apply the next matrix', all: 'the eye’s picture (leave the walk)' },
    count: () => (last?.ok ? STEP_COUNT : 0),
    show: (i) => {
      stop();
      link.moved(i);
      if (i < 0 || !scene || !last?.ok) {
        shown = null;
        delete picture.view.canvas.dataset.step;
        mats.hidden = legend.hidden = true;
        kit.redraw();
        return { sentence: 'not stepping: the eye’s picture' };
      }
      const from = shown;
      const to = scene.points[i];
      mats.hidden = legend.hidden = false;
      table(i);
      if (!from || from.length !== to.length) paint(i, to);
      else {
        const t0 = performance.now();
        const frame = (t: number) => {
          const u = Math.min(1, (t - t0) / ANIMATION_MS);
          anim = u < 1 && !kit.signal.aborted ? requestAnimationFrame(frame) : 0;
          paint(i, u < 1 ? lerpPoints(from, to, u) : to);
        };
        anim = requestAnimationFrame(frame);
        paint(i, from);
      }
      shown = to;
      return { sentence: sentence(scene, i) };
    },
  });
  const link = stepLink(kit, 'step', () => st.playing); // the link's `step`: a shared link reopens the walk there

  /** Step i's picture with the points `pts` (the step's own, or on the way to them). */
  const paint = (i: number, pts: readonly P3[]) => last?.ok && scene && paintStep(picture, last, scene, i, pts);
  const table = (i: number) => last?.ok && matrixTable(mats, last, i);

  return {
    st,
    mats,
    legend,
    drawn(d, eye, gaze) {
      last = d;
      scene = d.ok ? stepScene(d.scene.verts, eye, gaze) : null;
      if (!scene) {
        if (st.index >= 0) st.reset();
        return;
      }
      const wanted = link.take(); // a link's step (at the start, Back / Forward)
      if (wanted !== null && wanted !== st.index) return st.set(wanted);
      const i = st.index;
      st.sync(i); // the buttons follow (there is a T now)
      if (i < 0) return;
      stop();
      shown = scene.points[i];
      table(i);
      paint(i, shown);
    },
  };
}

/** What step i does, and where G is after it. */
function sentence(scene: StepScene, i: number): string {
  const g = scene.points[i][scene.eyeStart + 4];
  return `Step ${i + 1} of ${STEP_COUNT}, ${NAMES[i]}: ${WHAT[i]}. G at (${g.map((x) => formatNumber(x, 4)).join(', ')}).`;
}

type OkDrawn = Extract<Drawn, { ok: true }>;

/** Step i's picture with the points `pts` (the step's own, or on the way to them). */
function paintStep(picture: ProjectionPicture, last: OkDrawn, scene: StepScene, i: number, pts: readonly P3[]): void {
  picture.view.canvas.dataset.step = String(i);
  const fb = picture.fb;
  fb.clear(BG);
  const obs = observerFor(scene);
  const v = viewTransform(obs.eye, obs.gaze);
  if (!v.ok) return picture.view.present();
  const vp = makeViewport(VIEW_WIDTH, VIEW_HEIGHT, obs.extent);
  const line = (a: readonly number[], b: readonly number[], c: number) =>
    drawSceneSegment(fb, v.T, v.H, vp, a[0], a[1], a[2], b[0], b[1], b[2], c);
  const R = 1.3 * scene.axisLength;
  for (let a = 0; a < 3; a++) line([0, 0, 0], [R * +(a === 0), R * +(a === 1), R * +(a === 2)], FRAME);
  const o = scene.eyeStart;
  if (i === 6) {
    const { halfX, halfY } = last.vp,
      H = scene.H;
    const c = [
      [-halfX, -halfY, H],
      [halfX, -halfY, H],
      [halfX, halfY, H],
      [-halfX, halfY, H],
    ];
    for (let k = 0; k < 4; k++) line(c[k], c[(k + 1) % 4], PLANE);
    const n = o - 4; // the shape's points (after the scene's four axis points)
    const every = Math.max(1, Math.ceil(n / MAX_RAYS));
    for (let k = 4; k < o; k += every) line(pts[o], pts[k], RAY);
  }
  const segs = last.scene.segs;
  for (let k = 0; k < segs.length; k += 2) line(pts[segs[k]], pts[segs[k + 1]], k < 6 ? AXES[k / 2] : SHAPE);
  line(pts[o], pts[o + 4], GAZE);
  for (let a = 0; a < 3; a++) line(pts[o], pts[o + 1 + a], EYE_AXES[a]);
  picture.view.present();
}

/** The small table of T1 … T5 and P, the matrix of step i marked (those before it applied). */
function matrixTable(mats: HTMLElement, last: OkDrawn, i: number): void {
  clear(mats);
  const m = last.view;
  const list: [string, Float64Array][] = [
    ['T1', m.T1],
    ['T2', m.T2],
    ['T3', m.T3],
    ['T4', m.T4],
    ['T5', m.T5],
    ['P', perspective(m.H)],
  ];
  list.forEach(([name, M], k) => {
    const cls = k + 1 === i ? 'current' : k + 1 < i ? 'applied' : '';
    const body = h('tbody');
    for (let r = 0; r < 4; r++) body.append(h('tr', {}, ...[0, 1, 2, 3].map((c) => h('td', { text: formatNumber(M[r * 4 + c], 3) }))));
    mats.append(
      h(
        'figure',
        { class: `proj-step-mat ${cls}`, 'data-name': name, 'aria-current': k + 1 === i ? 'step' : undefined },
        h('figcaption', { text: name }),
        h('table', { class: 'm' }, body),
      ),
    );
  });
}
