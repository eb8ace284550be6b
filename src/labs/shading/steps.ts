// #/shading's step-through on the kit's control set: one frame as its stages. Step 1:
// every face as a wireframe, the rear ones (found by the chosen test) in red under the others;
// then the visible triangles in drawing order (step i draws the first i chunks, a chunk being as
// many triangles as keep the walk within MAX_STAGES steps), the z-buffer as a grey image beside
// the colour, and for the last triangle drawn (or the face under the pointer) its normal, L, the
// three back-face tests' values and its intensity (7.7). The core is src/shading/stages.ts. The
// link's `stage` is the index (0: the rear faces; -1: not walking): with the rest of the link (the
// body, the eye, …) it gives the same chunks, so the same triangles.
import { renderScene, type SceneBody } from '../../shading/render.ts';
import { prefixScene, drawOrder, chunkSize, drawRearStage, depthImage, faceInfo, pickFace } from '../../shading/stages.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { formatNumber } from '../../math/common.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h } from '../../ui/dom.ts';
import { stepThrough, towardsResult, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLinkKit } from '../../app/step-link.ts';
import { BACKGROUND, WIRE, sceneOptions, type ShadingPicture } from './picture.ts';
import { MAX_STAGES, type Params } from './params.ts';
import './steps.css';

export interface ShadingStepsKit extends StepLinkKit<'stage'> {
  readonly p: Params;
  draw(fn: () => void): void;
  slot(name: 'views' | 'walk'): HTMLElement;
}

const num = (v: number) => formatNumber(v, 4);
const vec = (v: ArrayLike<number>) => `(${num(v[0])}, ${num(v[1])}, ${num(v[2])})`;

/** The frame being walked, as the last drawing left it; shared by the walk's parts. */
interface Walk {
  scene: SceneBody | null;
  key: string;
  visible: Uint8Array;
  order: Uint32Array;
  nVis: number;
  /** The frame's visibility, copied and put in order at the first step (not at every frame of an orbit). */
  pending: Uint8Array | null;
  chunk: number;
  T: Float64Array;
  H: number;
  vp: Viewport | null;
  /** Triangles drawn at the current stage, and the face whose numbers are shown (outlined). */
  drawnNow: number;
  shownFace: number;
}
type Viewport = Extract<ShadingPicture['lastStats'], { ok: true }>['viewport'];

/** The parts of the walk's panel it writes to. */
interface Parts {
  picture: ShadingPicture;
  depth: ReturnType<typeof depthFigure>;
  now: HTMLElement;
  info: HTMLElement;
}

/** `settled()`: false while a link's body is still on its way (the link's stage then waits for it). */
export function shadingSteps(kit: ShadingStepsKit, picture: ShadingPicture, settled = () => true): { el: HTMLElement; st: StepThrough } {
  const p = kit.p;
  const w: Walk = {
    scene: null,
    key: '',
    visible: new Uint8Array(0),
    order: new Uint32Array(0),
    nVis: 0,
    pending: null,
    chunk: 1,
    T: new Float64Array(16),
    H: 1,
    vp: picture.lastStats?.ok ? picture.lastStats.viewport : null,
    drawnNow: 0,
    shownFace: -1,
  };
  const parts: Parts = {
    picture,
    depth: depthFigure(p.size),
    now: h('p', { id: 'shading-step-now', class: 'shading-step-now' }),
    info: h('div', { id: 'shading-step-face', class: 'shading-step-face mono' }),
  };
  kit.slot('views').append(parts.depth.figure);
  let inDraw = false; // the page's drawing leaves the walk: the whole frame is on the image already
  const st = stepThrough(
    kit,
    towardsResult('whole frame', {
      id: 'shading-step',
      label: 'step through the frame',
      unit: 'stage',
      titles: { next: 'next stage (rear faces first, then the triangles in order)' },
      count: () => (w.scene && w.vp ? 1 + Math.ceil(w.nVis / w.chunk) : 0),
      show: (i) => {
        link.moved(i);
        return { sentence: showStage(w, parts, p, i, !inDraw) };
      },
    }),
  );
  const link = stepLink(kit, 'stage', () => st.playing); // the link's `stage`: a shared link reopens the walk there
  const el = h(
    'section',
    { class: 'panel shading-steps', id: 'shading-steps', 'aria-label': 'Step through the frame' },
    h('h2', { text: 'Step through', style: 'font-size:15px;margin:0 0 4px' }),
    st.el,
    parts.now,
    parts.info,
  );
  kit.signal.addEventListener('abort', () => el.remove());
  kit.slot('walk').append(el);
  hoverFaces(w, parts, p, () => st.index, kit.signal);
  picture.ours.addOverlay((o, view) => st.index >= 1 && outlineFace(o, view, w));

  kit.draw(() => {
    const last = picture.lastStats;
    if (!picture.sceneBody || !last?.ok) return;
    const wanted = settled() ? link.take() : null; // a link's stage (at the start, Back / Forward), clamped to the frame's last
    const fresh = takeFrame(w, picture, p, parts.depth);
    if (wanted !== null && wanted >= 0) st.set(wanted);
    else if (fresh || wanted === -1) {
      inDraw = true;
      st.reset(); // a new frame (or a link without a stage): leave the walk
      inDraw = false;
    } else if (st.index >= 0) showStage(w, parts, p, st.index, true); // the page drew the whole frame over the stage
  });
  return { el, st };
}

/** The z-buffer as a grey image beside the colour (shown from the second stage on). */
function depthFigure(size: number) {
  let fb = new Framebuffer(size, size);
  const view = new CanvasView(fb, { label: 'the z-buffer', exportName: 'icg-zbuffer.png', zooms: [1, 2] });
  view.canvas.id = 'shading-depth-image';
  const figure = h(
    'figure',
    { id: 'shading-depth-figure', hidden: true },
    h('figcaption', { text: 'z-buffer (white: nearest, black: no face)' }),
    view.element,
  );
  return {
    figure,
    /** Shows the depth of `colour`'s z-buffer, or black when the z-buffer is off. */
    show(colour: Framebuffer | null) {
      if (colour) depthImage(colour, fb);
      else fb.clear(rgba(0, 0, 0));
      view.present();
    },
    resize(n: number) {
      if (fb.width === n) return;
      fb = new Framebuffer(n, n);
      view.setFramebuffer(fb);
    },
  };
}

/** A new drawing: the frame it left becomes the walk's (true when it differs from the one walked). */
function takeFrame(w: Walk, picture: ShadingPicture, p: Params, depth: Parts['depth']): boolean {
  const s = picture.sceneBody,
    last = picture.lastStats;
  if (!s || !last?.ok) return false;
  const k = JSON.stringify(sceneOptions(p)) + `|${p.size}`;
  if (s === w.scene && k === w.key) return false;
  w.scene = s;
  w.key = k;
  w.pending = last.visible;
  w.nVis = last.drawn;
  w.chunk = chunkSize(w.nVis, MAX_STAGES - 1);
  w.T = Float64Array.from(last.T);
  w.H = last.H;
  w.vp = last.viewport;
  depth.resize(p.size);
  return true;
}

/** Stage i on our image (-1: the whole frame, drawn again when `redraw`); returns its sentence. */
function showStage(w: Walk, parts: Parts, p: Params, i: number, redraw: boolean): string {
  const { picture, now, info } = parts;
  parts.depth.figure.hidden = i < 1;
  info.textContent = '';
  w.shownFace = -1;
  const scene = w.scene;
  if (!scene || !w.vp || i < 0) {
    now.textContent = scene ? `Step walks this frame: the rear faces first, then the ${w.nVis} visible triangles in order.` : '';
    if (scene && redraw) {
      renderScene(picture.fb, scene, sceneOptions(p)); // the whole frame again
      picture.ours.present();
    }
    w.drawnNow = 0;
    return 'the whole frame';
  }
  if (w.pending) {
    w.visible = w.pending.slice();
    w.order = drawOrder(w.visible);
    w.pending = null;
  }
  const { visible, order } = w;
  if (i === 0) {
    drawRearStage(picture.fb, scene, w.T, w.H, w.vp, visible, BACKGROUND, WIRE);
    picture.ours.present();
    w.drawnNow = 0;
    now.textContent =
      p.backfaces === 'off'
        ? `Stage 1: all ${visible.length} faces; rear faces are not removed (back faces: off).`
        : `Stage 1: ${visible.length - order.length} of ${visible.length} faces are rear faces by the ${p.backfaces} test (red), removed before any work; ${order.length} remain (white).`;
    return now.textContent;
  }
  const j = Math.min(order.length, i * w.chunk);
  w.drawnNow = j;
  renderScene(picture.fb, prefixScene(scene, j ? order[j - 1] + 1 : 0), sceneOptions(p));
  picture.ours.present();
  parts.depth.show(p.zbuffer ? picture.fb : null);
  now.textContent = `Stage ${i + 1}: triangles 1–${j} of ${order.length} drawn${w.chunk > 1 ? ` (${w.chunk} a step)` : ''}${j === order.length ? ': the whole frame' : ''}${p.zbuffer ? '' : ' (z-buffer off: later triangles paint over)'}.`;
  info.textContent = j ? faceText(w, parts, p, order[j - 1], false) : '';
  return now.textContent;
}

/** Face f's normal, L, the three back-face tests and its intensity (7.7); it becomes the outlined face. */
function faceText(w: Walk, parts: Parts, p: Params, f: number, hovered: boolean): string {
  if (w.shownFace !== f) {
    w.shownFace = f;
    parts.picture.ours.drawOverlay(); // the face outlined
  }
  const scene = w.scene;
  if (!scene || f < 0) return '';
  const fi = faceInfo(scene, sceneOptions(p), w.T, w.H, f);
  const yes = (b: boolean) => (b ? 'front' : 'REAR');
  const F = scene.faces;
  return [
    `${hovered ? 'under the pointer' : 'the last triangle drawn'}: face ${f + 1} (vertices ${F[3 * f] + 1} ${F[3 * f + 1] + 1} ${F[3 * f + 2] + 1})`,
    `N = ${vec(fi.normal)}   L = ${vec(fi.L)}   L·N = ${num(fi.LN)}`,
    `(7.1) cos α = ${num(fi.cos)} → ${yes(fi.visible.angle)};  (4.9) O·R = ${num(fi.plane)} → ${yes(fi.visible.plane)};  (7.2)/(7.3) 2·area = ${fi.area === null ? '— (behind the eye)' : num(fi.area)} → ${yes(fi.visible.projection)}`,
    `(7.7) I = I_a k_a + I_i k_d (L·N) = ${num(p.Ia)}·${num(p.ka)} + ${num(p.Ii)}·${num(p.kd)}·${num(Math.max(0, fi.LN))} = ${num(fi.intensity)}`,
  ].join('\n');
}

/** The face under the pointer, among those drawn so far, gets its numbers shown; off the image, the last one drawn again. */
function hoverFaces(w: Walk, parts: Parts, p: Params, stage: () => number, signal: AbortSignal): void {
  const ours = parts.picture.ours;
  const last = () => faceText(w, parts, p, w.order[w.drawnNow - 1], false);
  ours.canvas.addEventListener(
    'pointermove',
    (e) => {
      if (stage() < 1 || !w.scene || !w.vp || !w.drawnNow) return;
      const q = ours.toPixel(e);
      const f = pickFace(w.scene, w.T, w.H, w.vp, w.order.subarray(0, w.drawnNow), q.fx - 0.5, q.fy - 0.5);
      parts.info.textContent = f >= 0 ? faceText(w, parts, p, f, true) : last();
    },
    { signal },
  );
  ours.canvas.addEventListener('pointerleave', () => stage() >= 1 && w.drawnNow && (parts.info.textContent = last()), { signal });
}

/** The face whose numbers are shown, outlined on our image. */
function outlineFace(o: CanvasRenderingContext2D, view: CanvasView, w: Walk): void {
  const { scene, vp, T, H, shownFace: f } = w;
  if (f < 0 || !scene || !vp) return;
  const v = scene.vertices,
    F = scene.faces;
  o.beginPath();
  for (let k = 0; k < 3; k++) {
    const i = F[3 * f + k] * 3;
    const [x, y, z] = [v[i], v[i + 1], v[i + 2]];
    const zo = x * T[2] + y * T[6] + z * T[10] + T[14];
    if (!(zo > 0)) return;
    const px = vp.width / 2 - 0.5 + (((x * T[0] + y * T[4] + z * T[8] + T[12]) * H) / zo) * vp.scale;
    const py = vp.height / 2 - 0.5 + (((x * T[1] + y * T[5] + z * T[9] + T[13]) * H) / zo) * vp.scale;
    const [cx, cy] = view.toCss(px + 0.5, py + 0.5);
    if (k) o.lineTo(cx, cy);
    else o.moveTo(cx, cy);
  }
  o.closePath();
  o.strokeStyle = '#ff4fd8';
  o.lineWidth = 2;
  o.stroke();
}
