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

/** `settled()`: false while a link's body is still on its way (the link's stage then waits for it). */
export function shadingSteps(kit: ShadingStepsKit, picture: ShadingPicture, settled = () => true): { el: HTMLElement; st: StepThrough } {
  const p = kit.p;
  let scene: SceneBody | null = null,
    key = '',
    visible = new Uint8Array(0),
    order: Uint32Array = new Uint32Array(0),
    nVis = 0,
    /** The frame's visibility, copied and put in order at the first step (not at every frame of an orbit). */
    pending: Uint8Array | null = null,
    chunk = 1,
    T: Float64Array = new Float64Array(16),
    H = 1,
    vp = picture.lastStats?.ok ? picture.lastStats.viewport : null,
    drawnNow = 0,
    shownFace = -1,
    inDraw = false;
  let zfb = new Framebuffer(p.size, p.size);
  const zview = new CanvasView(zfb, { label: 'the z-buffer', exportName: 'icg-zbuffer.png', zooms: [1, 2] });
  zview.canvas.id = 'shading-depth-image';
  const zfig = h(
    'figure',
    { id: 'shading-depth-figure', hidden: true },
    h('figcaption', { text: 'z-buffer (white: nearest, black: no face)' }),
    zview.element,
  );
  kit.slot('views').append(zfig);
  const now = h('p', { id: 'shading-step-now', class: 'shading-step-now' });
  const info = h('div', { id: 'shading-step-face', class: 'shading-step-face mono' });
  const count = () => (scene && vp ? 1 + Math.ceil(nVis / chunk) : 0);
  const ensure = () => {
    if (!pending) return;
    visible = pending.slice();
    order = drawOrder(visible);
    pending = null;
  };
  const st = stepThrough(
    kit,
    towardsResult('whole frame', {
      id: 'shading-step',
      label: 'step through the frame',
      unit: 'stage',
      titles: { next: 'next stage (rear faces first, then the triangles in order)' },
      count,
      show: (i) => {
        link.moved(i);
        return { sentence: show(i) };
      },
    }),
  );
  const link = stepLink(kit, 'stage', () => st.playing); // the link's `stage`: a shared link reopens the walk there
  const el = h(
    'section',
    { class: 'panel shading-steps', id: 'shading-steps', 'aria-label': 'Step through the frame' },
    h('h2', { text: 'Step through', style: 'font-size:15px;margin:0 0 4px' }),
    st.el,
    now,
    info,
  );
  kit.signal.addEventListener('abort', () => el.remove());
  kit.slot('walk').append(el);

  const options = () => sceneOptions(p);
  const faceText = (f: number, hovered: boolean) => {
    if (shownFace !== f) {
      shownFace = f;
      picture.ours.drawOverlay(); // the face outlined
    }
    if (!scene || f < 0) return '';
    const o = options();
    const fi = faceInfo(scene, o, T, H, f);
    const yes = (b: boolean) => (b ? 'front' : 'REAR');
    const F = scene.faces;
    return [
      `${hovered ? 'under the pointer' : 'the last triangle drawn'}: face ${f + 1} (vertices ${F[3 * f] + 1} ${F[3 * f + 1] + 1} ${F[3 * f + 2] + 1})`,
      `N = ${vec(fi.normal)}   L = ${vec(fi.L)}   L·N = ${num(fi.LN)}`,
      `(7.1) cos α = ${num(fi.cos)} → ${yes(fi.visible.angle)};  (4.9) O·R = ${num(fi.plane)} → ${yes(fi.visible.plane)};  (7.2)/(7.3) 2·area = ${fi.area === null ? '— (behind the eye)' : num(fi.area)} → ${yes(fi.visible.projection)}`,
      `(7.7) I = I_a k_a + I_i k_d (L·N) = ${num(p.Ia)}·${num(p.ka)} + ${num(p.Ii)}·${num(p.kd)}·${num(Math.max(0, fi.LN))} = ${num(fi.intensity)}`,
    ].join('\n');
  };
  const show = (i: number): string => {
    zfig.hidden = i < 1;
    info.textContent = '';
    shownFace = -1;
    if (!scene || !vp || i < 0) {
      now.textContent = scene ? `Step walks this frame: the rear faces first, then the ${nVis} visible triangles in order.` : '';
      if (scene && !inDraw) {
        renderScene(picture.fb, scene, options()); // the whole frame again
        picture.ours.present();
      }
      drawnNow = 0;
      return 'the whole frame';
    }
    ensure();
    const o = options();
    const rear = visible.length - order.length;
    if (i === 0) {
      drawRearStage(picture.fb, scene, T, H, vp, visible, BACKGROUND, WIRE);
      picture.ours.present();
      drawnNow = 0;
      const s =
        p.backfaces === 'off'
          ? `Stage 1: all ${visible.length} faces; rear faces are not removed (back faces: off).`
          : `Stage 1: ${rear} of ${visible.length} faces are rear faces by the ${p.backfaces} test (red), removed before any work; ${order.length} remain (white).`;
      now.textContent = s;
      return s;
    }
    const j = Math.min(order.length, i * chunk);
    drawnNow = j;
    renderScene(picture.fb, prefixScene(scene, j ? order[j - 1] + 1 : 0), o);
    picture.ours.present();
    if (p.zbuffer) depthImage(picture.fb, zfb);
    else zfb.clear(rgba(0, 0, 0));
    zview.present();
    const s = `Stage ${i + 1}: triangles 1–${j} of ${order.length} drawn${chunk > 1 ? ` (${chunk} a step)` : ''}${j === order.length ? ': the whole frame' : ''}${p.zbuffer ? '' : ' (z-buffer off: later triangles paint over)'}.`;
    now.textContent = s;
    info.textContent = j ? faceText(order[j - 1], false) : '';
    return s;
  };

  // the face under the pointer, among those drawn so far
  const canvas = picture.ours.canvas;
  canvas.addEventListener(
    'pointermove',
    (e) => {
      if (st.index < 1 || !scene || !vp || !drawnNow) return;
      const q = picture.ours.toPixel(e);
      const f = pickFace(scene, T, H, vp, order.subarray(0, drawnNow), q.fx - 0.5, q.fy - 0.5);
      info.textContent = f >= 0 ? faceText(f, true) : faceText(order[drawnNow - 1], false);
    },
    { signal: kit.signal },
  );
  canvas.addEventListener('pointerleave', () => st.index >= 1 && drawnNow && (info.textContent = faceText(order[drawnNow - 1], false)), {
    signal: kit.signal,
  });

  // the face whose numbers are shown, outlined on our image
  picture.ours.addOverlay((o, view) => {
    if (st.index < 1 || shownFace < 0 || !scene || !vp) return;
    const v = scene.vertices,
      F = scene.faces;
    o.beginPath();
    for (let k = 0; k < 3; k++) {
      const i = F[3 * shownFace + k] * 3;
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
  });

  kit.draw(() => {
    const s = picture.sceneBody,
      last = picture.lastStats;
    if (!s || !last?.ok) return;
    const k = JSON.stringify(options()) + `|${p.size}`;
    const wanted = settled() ? link.take() : null; // a link's stage (at the start, Back / Forward), clamped to the frame's last
    const fresh = s !== scene || k !== key;
    if (fresh) {
      scene = s;
      key = k;
      pending = last.visible;
      nVis = last.drawn;
      chunk = chunkSize(nVis, MAX_STAGES - 1);
      T = Float64Array.from(last.T);
      H = last.H;
      vp = last.viewport;
      if (zfb.width !== p.size) {
        zfb = new Framebuffer(p.size, p.size);
        zview.setFramebuffer(zfb);
      }
    }
    if (wanted !== null && wanted >= 0) st.set(wanted);
    else if (fresh || wanted === -1) {
      inDraw = true;
      st.reset(); // a new frame (or a link without a stage): leave the walk
      inDraw = false;
    } else if (st.index >= 0) show(st.index); // the page drew the whole frame over the stage
  });
  return { el, st };
}
